#!/usr/bin/python3
"""Print a digest of the particle state in a tfsph checkpoint, sorted by particle id.

Two checkpoints have equal digests exactly when every checkpointed field of every particle is
bitwise equal, whatever the number of ranks that wrote them and the order of their rows. Used
by the rank-independence and restart tests and by the regression suite.

    /usr/bin/python3 tools/state_digest.py out/run/checkpoints/checkpoint_000000100.h5
    /usr/bin/python3 tools/state_digest.py A.h5 B.h5      # exit 1 and show the first difference
"""
import hashlib
import sys

import h5py
import numpy as np


def species_state(path):
    state = {}
    with h5py.File(path, "r") as f:
        for species in sorted(k for k in f.keys() if k != "meta" and isinstance(f[k], h5py.Group)):
            group = f[species]
            ids = group["id"][...]
            order = np.argsort(ids, kind="stable")
            fields = {"id": ids[order]}
            for name in sorted(group.keys()):
                if name != "id":
                    fields[name] = group[name][...][order]
            state[species] = fields
        step = int(f.attrs["step"])
        time = float(f.attrs["time"])
    return state, step, time


def digest(state):
    h = hashlib.sha256()
    for species, fields in state.items():
        h.update(species.encode())
        for name, values in fields.items():
            h.update(name.encode())
            h.update(np.ascontiguousarray(values).tobytes())
    return h.hexdigest()


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__)
        return 2
    states = [species_state(p) for p in argv[1:]]
    for path, (state, step, time) in zip(argv[1:], states):
        counts = ", ".join(f"{s} {len(f['id'])}" for s, f in state.items())
        print(f"{digest(state)}  step {step}  time {time!r}  {counts}  {path}")
    if len(states) == 2:
        (a, _, _), (b, _, _) = states
        if digest(a) != digest(b):
            for species in sorted(set(a) | set(b)):
                if species not in a or species not in b:
                    print(f"species {species} only in one file")
                    continue
                for name in a[species]:
                    va, vb = a[species][name], b[species].get(name)
                    if vb is None or va.shape != vb.shape or not np.array_equal(va.view(np.uint8), vb.view(np.uint8)):
                        if vb is not None and va.shape == vb.shape:
                            rows = np.nonzero(np.any((va != vb).reshape(len(va), -1), axis=1))[0]
                            print(f"{species}/{name}: {len(rows)} rows differ, first id {a[species]['id'][rows[0]] if len(rows) else '?'}, "
                                  f"max |diff| {np.max(np.abs(va.astype(float) - vb.astype(float)))}")
                        else:
                            print(f"{species}/{name}: shapes differ")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
