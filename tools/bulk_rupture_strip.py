#!/usr/bin/env python3
"""Frame strip of a coupled film + bulk run (bubble rupture, docs/scenes.md), orthographic.

Film particles are drawn as discs in their interference colour (dataset `colour`), bulk
particles as small blue dots of fixed size (tools/render.py sizes a bulk disc by the spacing of
the sparse fragments, which hides the film), both depth-sorted along the view direction. A second
row (--section) shows the slab |y| < width through the puncture axis from the side, where shed
droplets are seen leaving the rim.

  /usr/bin/python3 tools/bulk_rupture_strip.py OUT --times 0.3,0.8,1.2,1.6 -o strip.png \
      [--view 1,0,0] [--up 0,0,1] [--section 0.04] [--structures]

--structures colours the bulk particles by the cluster they belong to (tools/rupture_structures.py,
linking 1.5 bulk spacings): filaments orange-red, sheets (long clusters that are not threads)
green, droplets light blue, single particles grey; the panel title then gives the counts.
"""
import argparse
import glob
import os

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        t = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
        # a frame after the whole film went to the bulk has no film group (or an empty one)
        if "film" in f and "position" in f["film"]:
            film = {k: f["film"][k][()] for k in ("position", "colour", "area")}
        else:
            film = {"position": np.zeros((0, 3)), "colour": np.zeros((0, 3)), "area": np.zeros(0)}
        bulk = f["bulk"]["position"][()] if "bulk" in f and "position" in f["bulk"] else np.zeros((0, 3))
        if len(bulk) and "id" in f["bulk"]:  # id order, as tools/rupture_structures.py counts them
            bulk = bulk[np.argsort(f["bulk"]["id"][()], kind="stable")]
    return t, film, bulk


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--times", required=True)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--view", default="1,0,0", help="direction from the scene towards the eye")
    ap.add_argument("--up", default="0,0,1")
    ap.add_argument("--section", type=float, default=0.0, help="half-width of the side-view slab [m]; 0: none")
    ap.add_argument("--extent", type=float, default=0.6, help="half-width of each panel [m]")
    ap.add_argument("--centre", default=None,
                    help="x,y,z [m] the panels are centred on (with --extent, a close-up of the hole); "
                         "default the first frame's film centroid")
    ap.add_argument("--structures", action="store_true", help="colour bulk particles by filament / droplet / single")
    ap.add_argument("--dot-scale", type=float, default=1.0,
                    help="multiplies the dot areas of film and bulk (smaller for finer runs: 0.5 at 4x, 0.3 at 16x the deck's particles)")
    args = ap.parse_args()

    def vector3(text, option):
        try:
            v = np.array([float(c) for c in text.split(",")])
        except ValueError:
            v = np.zeros(0)
        if v.shape != (3,) or not np.all(np.isfinite(v)):
            ap.error(f"{option} {text!r}: expected three numbers x,y,z")
        return v
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frames = sorted(glob.glob(os.path.join(args.out, "frames", "frame_*.h5")))
    times = [float(s) for s in args.times.split(",")]
    loaded = [load(p) for p in frames]
    picks = [min(loaded, key=lambda fr: abs(fr[0] - t)) for t in times]
    view = vector3(args.view, "--view")
    view /= np.linalg.norm(view)
    up = vector3(args.up, "--up")
    centre_option = None if args.centre is None else vector3(args.centre, "--centre")
    up -= up.dot(view) * view
    up /= np.linalg.norm(up)
    right = np.cross(up, view)
    rows = 2 if args.section > 0 else 1
    fig, axes = plt.subplots(rows, len(picks), figsize=(3.2 * len(picks), 3.3 * rows), squeeze=False,
                             facecolor=(0.12, 0.12, 0.14))
    kinds = {}
    if args.structures:
        import sys
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import rupture_structures as rs
        spacing = rs.deck_value(args.out, "scene.bulk.spacing", 0.0)
        palette = {"filament": [1.0, 0.45, 0.2], "sheet": [0.6, 0.9, 0.4], "droplet": [0.55, 0.72, 0.95],
                   "single": [0.6, 0.6, 0.6]}
        for t, _, bulk in picks:
            c = np.tile([0.55, 0.72, 0.95], (len(bulk), 1))
            counts = {}
            if len(bulk):
                labels, found = rs.classify(bulk, 1.5 * spacing, spacing)  # one clustering
                for lab, st in zip(np.unique(labels), found):
                    c[labels == lab] = palette[st["kind"]]
                    counts[st["kind"]] = counts.get(st["kind"], 0) + 1
            kinds[t] = (c, counts)
    first = picks[0][1]["position"] if len(picks[0][1]["position"]) else picks[0][2]
    centre = first.mean(axis=0) if centre_option is None else centre_option
    for col, (t, film, bulk) in enumerate(picks):
        for row in range(rows):
            ax = axes[row][col]
            ax.set_facecolor((0.12, 0.12, 0.14))
            if row == 0:
                e1, e2, depth_dir, sel_f, sel_b = right, up, view, slice(None), slice(None)
            else:
                # side view: look along −y at the slab |y − c_y| < section
                e1, e2, depth_dir = view, up, np.cross(view, up)
                sel_f = np.abs((film["position"] - centre) @ depth_dir) < args.section
                sel_b = np.abs((bulk - centre) @ depth_dir) < args.section
            xf = film["position"][sel_f] - centre
            cf = np.clip(film["colour"][sel_f], 0, 1)
            xb = bulk[sel_b] - centre
            # one depth-sorted list: film discs and bulk dots
            pts = np.vstack([xf, xb])
            kind = np.r_[np.zeros(len(xf)), np.ones(len(xb))]
            cb = kinds[t][0][sel_b] if args.structures else np.tile([0.55, 0.72, 0.95], (len(xb), 1))
            cols = np.vstack([cf, cb]) if len(pts) else np.zeros((0, 3))
            sizes = args.dot_scale * np.r_[np.full(len(xf), 30.0 if row == 0 else 8.0), np.full(len(xb), 10.0)]
            order = np.argsort(pts @ depth_dir) if len(pts) else []
            ax.scatter(pts[order] @ e1, pts[order] @ e2, s=sizes[order], c=cols[order], linewidths=0,
                       edgecolors="none")
            ax.set_xlim(-args.extent, args.extent)
            ax.set_ylim(-args.extent, args.extent)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            label = f"t = {t:.2f} s   film {len(film['position'])}, bulk {len(bulk)}" if row == 0 else \
                f"side, slab |y| < {100 * args.section:.0f} cm"
            if args.structures and row == (1 if rows == 2 else 0):
                n = kinds[t][1]
                label += f"\n{n.get('filament', 0)} filaments, {n.get('droplet', 0)} droplets, {n.get('sheet', 0)} sheets"
            ax.set_title(label, color="w", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110, facecolor=fig.get_facecolor())


if __name__ == "__main__":
    main()
