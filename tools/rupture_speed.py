#!/usr/bin/env python3
"""Retraction speed of a punctured bubble's hole edge (docs/validation/rupture.md).

Reads the frames of a bubble_rupture run (OUT/frames/frame_*.h5), and for each frame the hole's
radius: the bubble centre c is the film's centroid in frame 0, the puncture axis d points from c
to transitions.puncture.center (read from OUT/deck.resolved.yaml, or --axis), and the hole edge is
the k-th smallest polar angle θ of the film particles about d (k = --rank, default 3, so one or two
stray particles do not set it). The edge's arc distance from the puncture point is s = R θ, with R
the mean distance of the film particles from c in frame 0. A least-squares line through s(t) over
[--t0, --t1] gives the retraction speed, compared with Taylor–Culick v = √(2γ/(ρ·2h0)).
With --refit the centre c(t) and radius R(t) are those of a least-squares sphere through each
frame's film particles, θ is taken about c(t) along the same axis d, and the speed is
mean(R)·dθ/dt over the window (θ fitted by a line): the edge's speed relative to the film. The
opened bubble shrinks as a whole under its tension (R from 0.5 to 0.32 m by 1.6 s) while a
material point keeps its θ, so the frame-0 arc R0·θ overstates the edge speed more and more.

  /usr/bin/python3 tools/rupture_speed.py OUT [--t0 T] [--t1 T] [--plot out.png] [--csv out.csv]
"""
import argparse
import glob
import math
import os
import sys

import h5py
import numpy as np


def deck_value(text, section, key):
    """A scalar or vector from the resolved deck YAML (simple two-level lookup)."""
    import yaml  # noqa: PLC0415  (PyYAML ships with Debian's python3-yaml)
    data = yaml.safe_load(text)
    node = data
    for part in [p for p in section.split(".") if p] + [key]:
        node = node[part]
    return node


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="run output directory")
    ap.add_argument("--t0", type=float, default=None, help="fit start [s] (default: puncture time + 0.1 s)")
    ap.add_argument("--t1", type=float, default=None, help="fit end [s] (default: last frame)")
    ap.add_argument("--rank", type=int, default=3, help="k-th smallest angle is the edge")
    ap.add_argument("--plot", default=None)
    ap.add_argument("--csv", default=None)
    ap.add_argument("--label", default="")
    ap.add_argument("--refit", action="store_true", help="sphere fitted to each frame's film (see above)")
    args = ap.parse_args()

    with open(os.path.join(args.out, "deck.resolved.yaml")) as f:
        deck = f.read()
    centre_p = np.array(deck_value(deck, "transitions.puncture", "center"), float)
    t_p = float(deck_value(deck, "transitions.puncture", "time"))
    gamma = float(deck_value(deck, "film", "gamma0"))
    rho = float(deck_value(deck, "film", "density"))
    h0 = float(deck_value(deck, "film", "rest_half_thickness"))
    v_tc = math.sqrt(2.0 * gamma / (rho * 2.0 * h0))

    frames = sorted(glob.glob(os.path.join(args.out, "frames", "frame_*.h5")))
    if not frames:
        sys.exit(f"no frames in {args.out}/frames")
    times, arcs, counts, thetas, radii = [], [], [], [], []
    c = R = d = None
    for path in frames:
        with h5py.File(path, "r") as f:
            t = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
            x = np.asarray(f["film/position"], float).reshape(-1, 3)
        if c is None:
            c = x.mean(axis=0)
            R = float(np.linalg.norm(x - c, axis=1).mean())
            d = (centre_p - c) / np.linalg.norm(centre_p - c)
        cc, RR = c, R
        if args.refit:
            # |x|² = 2 c·x + (R² − |c|²), linear in (c, R² − |c|²)
            A = np.column_stack([2.0 * x, np.ones(len(x))])
            sol = np.linalg.lstsq(A, (x * x).sum(axis=1), rcond=None)[0]
            cc = sol[:3]
            RR = float(np.sqrt(sol[3] + cc @ cc))
        r = x - cc
        cos = np.clip(r @ d / np.linalg.norm(r, axis=1), -1.0, 1.0)
        theta = np.sort(np.arccos(cos))
        k = min(args.rank, len(theta)) - 1
        times.append(t)
        arcs.append(RR * theta[k])
        thetas.append(theta[k])
        radii.append(RR)
        counts.append(len(x))
    times, arcs = np.array(times), np.array(arcs)
    t0 = args.t0 if args.t0 is not None else t_p + 0.1
    t1 = args.t1 if args.t1 is not None else times[-1]
    sel = (times >= t0) & (times <= t1)
    if sel.sum() < 2:
        sys.exit(f"fewer than 2 frames in the fit window [{t0}, {t1}] s")
    slope, intercept = np.polyfit(times[sel], arcs[sel], 1)
    if args.refit:
        omega = np.polyfit(times[sel], np.array(thetas)[sel], 1)[0]
        slope = omega * float(np.mean(np.array(radii)[sel]))
        intercept = float(np.mean(arcs[sel] - slope * times[sel]))
    print(f"frames {len(frames)}, R = {R:.4g} m, puncture at t = {t_p} s")
    print(f"fit window [{t0:.3g}, {t1:.3g}] s over {sel.sum()} frames")
    print(f"retraction speed {slope:.4g} m/s; Taylor-Culick sqrt(2 gamma/(rho 2 h0)) = {v_tc:.4g} m/s; ratio {slope / v_tc:.3f}")
    if args.csv:
        np.savetxt(args.csv, np.column_stack([times, arcs]), delimiter=",", header="time_s,hole_arc_radius_m", comments="")
    if args.plot:
        import matplotlib  # noqa: PLC0415
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt  # noqa: PLC0415
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(times, arcs, "o", ms=3, label=f"hole edge {args.label}")
        ax.plot(times[sel], slope * times[sel] + intercept, "-", label=f"fit {slope:.3g} m/s")
        ax.plot(times[sel], arcs[sel][0] + v_tc * (times[sel] - times[sel][0]), "--", label=f"Taylor–Culick {v_tc:.3g} m/s")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("hole radius (arc) [m]")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
