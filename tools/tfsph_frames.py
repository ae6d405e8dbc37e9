"""Reading a tfsph run folder from Python: the resolved deck and the frame files (HDF5).

    run = Run("out/catenoid")          # or the frames folder, or a list of frame files
    run.deck["scene"]["radius"]       # deck.resolved.yaml as nested dicts (every default filled in)
    for frame in run.frames():        # in time order
        frame.time, frame["position"], frame["boundary"], frame["h"], ...

Frame layout: group /film with one dataset per output field (position (N,3), normal (N,3), h (N,),
boundary (N,), half_volume (N,), two_kappa_c (N,), ...), attribute `time` on the root
(io/frame_writer.cpp).
"""
import glob
import os

import h5py
import numpy as np
import yaml


class Frame:
    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            self.time = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
            self.step = int(np.asarray(f.attrs.get("step", -1)).reshape(-1)[0])
            group = f["film"] if "film" in f else f
            self._data = {k: np.asarray(group[k][()], dtype=float) for k in group
                          if isinstance(group[k], h5py.Dataset) and k != "connectivity"}

    def __getitem__(self, name):
        return self._data[name]

    def __contains__(self, name):
        return name in self._data


class Run:
    def __init__(self, where):
        if isinstance(where, (list, tuple)):
            self.paths = sorted(where)
            folder = os.path.dirname(os.path.dirname(os.path.abspath(self.paths[0])))
        else:
            folder = where
            if os.path.basename(os.path.normpath(where)) == "frames":
                folder = os.path.dirname(os.path.normpath(where))
            self.paths = sorted(glob.glob(os.path.join(folder, "frames", "frame_*.h5")))
        self.folder = folder
        deck_path = os.path.join(folder, "deck.resolved.yaml")
        self.deck = yaml.safe_load(open(deck_path)) if os.path.exists(deck_path) else {}
        if not self.paths:
            raise SystemExit(f"{where}: no frame files (expected {folder}/frames/frame_*.h5)")

    def frames(self):
        for p in self.paths:
            yield Frame(p)

    def diagnostics(self):
        path = os.path.join(self.folder, "diagnostics.csv")
        if not os.path.exists(path):
            return None
        return np.genfromtxt(path, delimiter=",", names=True)
