#!/usr/bin/python3
"""Regression suite: every deck in input/ runs a few steps under `mpirun -n 2` and its results are
compared with the references committed in tests/regression/references.json: the last diagnostics
row (every column, to the bit) and a SHA-256 digest of the whole particle state sorted by id
(tools/state_digest.py). Any change of behaviour shows as a failing test naming the deck and the
columns that changed, with old and new values.

    /usr/bin/python3 tests/regression/run_decks.py BUILD_DIR WORKDIR [DECK ...]
    /usr/bin/python3 tests/regression/run_decks.py BUILD_DIR WORKDIR --update   # regenerate

Regenerate only when a change of results is intended, and say why in the commit message.
"""
import csv
import glob
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
source = os.path.dirname(os.path.dirname(here))
REFERENCES = os.path.join(here, "references.json")
STEPS = 5
# Decks too big for a few seconds per run are shrunk; the reference records the overrides.
OVERRIDES = {
    "kinematic.yaml": ["scene.film_particles=4000", "scene.bulk_particles=4000"],
    "oscillating_bubble.yaml": ["scene.film_particles=4000"],
    "capillary_wave.yaml": ["scene.film_particles=4000"],
    "irregular_bubble.yaml": ["scene.spacing=0.02"],
}


def run_deck(build, work, deck):
    name = os.path.basename(deck)
    out = os.path.join(work, os.path.splitext(name)[0])
    sets = [f"run.max_steps={STEPS}", "output.frames=false", f"run.output_dir={out}"] + OVERRIDES.get(name, [])
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-n", "2",
           os.path.join(build, "tfsph"), deck] + [a for s in sets for a in ("-set", s)]
    env = dict(os.environ, OMPI_MCA_io="romio321")
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    if p.returncode != 0:
        return None, f"{name}: tfsph failed (exit {p.returncode}):\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}"
    with open(os.path.join(out, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))
    # The frame-0 row: every physics total at the start (wall time left out).
    last = {k: v for k, v in rows[-1].items() if k != "wall_s"} if rows else {}
    checkpoints = sorted(glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5")))
    digest = subprocess.run(["/usr/bin/python3", os.path.join(source, "tools", "state_digest.py"), checkpoints[-1]],
                            capture_output=True, text=True).stdout.split()[0]
    return {"overrides": sets, "steps": STEPS, "diagnostics": last, "state_sha256": digest}, None


def main(argv):
    build, work = argv[1], argv[2]
    update = "--update" in argv
    decks = [a for a in argv[3:] if a != "--update"] or sorted(glob.glob(os.path.join(source, "input", "*.yaml")))
    references = json.load(open(REFERENCES)) if os.path.exists(REFERENCES) else {}
    passed = failed = 0
    for deck in decks:
        name = os.path.basename(deck)
        result, error = run_deck(build, work, deck)
        if error:
            print("FAILED:", error)
            failed += 1
            continue
        if update:
            references[name] = result
            print(f"updated {name}: {result['state_sha256']}")
            passed += 1
            continue
        ref = references.get(name)
        if ref is None:
            print(f"FAILED: {name}: no reference; run with --update and commit tests/regression/references.json")
            failed += 1
            continue
        problems = []
        for key in sorted(set(ref["diagnostics"]) | set(result["diagnostics"])):
            old, new = ref["diagnostics"].get(key), result["diagnostics"].get(key)
            if old != new:
                problems.append(f"  {key}: reference {old}, now {new}")
        if ref["state_sha256"] != result["state_sha256"]:
            problems.append(f"  particle state digest: reference {ref['state_sha256'][:16]}…, now {result['state_sha256'][:16]}…")
        if problems:
            print(f"FAILED: {name} changed after {STEPS} steps:\n" + "\n".join(problems))
            failed += 1
        else:
            passed += 1
    if update:
        with open(REFERENCES, "w") as f:
            json.dump(references, f, indent=1, sort_keys=True)
            f.write("\n")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
