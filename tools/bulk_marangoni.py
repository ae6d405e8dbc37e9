#!/usr/bin/env python3
"""Marangoni outflow around the landing spots of input/marangoni_droplets.yaml (docs/scenes.md).

For each frame: the film particles that came from the drops (ids >= 2^62) are grouped into the
four spots by their angle about the disk centre (the scene puts the drops at k·90°); each spot's
centre is their mean position and its spread the mean distance of its particles from that centre.
Film particles are binned by in-plane distance r from their nearest spot, and the mean radial
velocity u_r = u·r̂ (positive: away from the spot) and the mean tension γ taken per bin (the four
spots pooled). γ = 0 marks particles merged since the last γ evaluation and is left out of γ_min.

  /usr/bin/python3 tools/bulk_marangoni.py OUT [--control OUT0] [--plot out.png]

--control: a run of the same deck without Marangoni forces (-set film.gamma_a=0), shown dashed in
the plot, so the outflow the merged mass itself pushes out (height pressure) can be told apart.
"""
import argparse
import glob
import os

import h5py
import numpy as np

FIRST_BULK_ID = 1 << 62


def spot_labels(x, ids):
    drop = ids >= FIRST_BULK_ID
    k = np.round(np.arctan2(x[:, 1], x[:, 0]) / (np.pi / 2)).astype(int) % 4
    return drop, k


def analyse(out, edges):
    rows = []
    for path in sorted(glob.glob(os.path.join(out, "frames", "frame_*.h5"))):
        with h5py.File(path, "r") as f:
            t = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
            g = f["film"]
            x, u, gam, ids = g["position"][()], g["velocity"][()], g["gamma"][()], g["id"][()].astype(np.uint64)
        drop, k = spot_labels(x, ids)
        if not drop.any():
            continue
        centres, spreads = [], []
        for q in range(4):
            sel = drop & (k == q)
            if sel.any():
                c = x[sel].mean(axis=0)
                centres.append(c)
                spreads.append(np.hypot(*(x[sel, :2] - c[:2]).T).mean())
        dist = np.array([np.hypot(*(x[:, :2] - c[:2]).T) for c in centres])
        near = dist.argmin(axis=0)
        r = dist[near, np.arange(len(x))]
        d = x[:, :2] - np.array(centres)[near, :2]
        with np.errstate(invalid="ignore", divide="ignore"):
            ur = (u[:, 0] * d[:, 0] + u[:, 1] * d[:, 1]) / r
        b = np.digitize(r, edges) - 1
        ok = (b >= 0) & (b < len(edges) - 1) & (r > 0)
        n = np.bincount(b[ok], minlength=len(edges) - 1)[: len(edges) - 1]
        ur_mean = np.bincount(b[ok], weights=ur[ok], minlength=len(edges) - 1)[: len(edges) - 1] / np.maximum(n, 1)
        g_ok = ok & (gam > 0)
        ng = np.bincount(b[g_ok], minlength=len(edges) - 1)[: len(edges) - 1]
        g_mean = np.bincount(b[g_ok], weights=gam[g_ok], minlength=len(edges) - 1)[: len(edges) - 1] / np.maximum(ng, 1)
        rows.append(dict(t=t, merged=int(drop.sum()), gamma_min=gam[gam > 0].min(), spread=float(np.mean(spreads)),
                         ur=ur_mean, gamma=g_mean))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--control", default=None)
    ap.add_argument("--plot", default=None)
    ap.add_argument("--rmax", type=float, default=0.03, help="largest distance from a spot [m]")
    args = ap.parse_args()
    edges = np.linspace(0.0, args.rmax, 7)
    mids = 0.5 * (edges[1:] + edges[:-1])
    runs = {"marangoni": analyse(args.out, edges)}
    if args.control:
        runs["control"] = analyse(args.control, edges)
    for name, rows in runs.items():
        print(f"# {name}")
        print("t [s]  merged  spread [mm]  gamma_min [N/m]  gamma(0-5mm)  " +
              "  ".join(f"u_r({1e3 * m:.1f}mm)" for m in mids))
        for w in rows:
            print(f"{w['t']:5.2f}  {w['merged']:6d}  {1e3 * w['spread']:8.2f}     {w['gamma_min']:.3e}      {w['gamma'][0]:.3e}  " +
                  "  ".join(f"{v:+.4f}" for v in w["ur"]))
        for lo, hi in [(0.04, 0.095), (0.1, 0.25)]:
            sel = [w["ur"] for w in rows if lo <= w["t"] <= hi + 1e-9]
            if sel:
                print(f"# mean u_r over {lo}-{hi} s: " + "  ".join(f"{v:+.4f}" for v in np.mean(sel, axis=0)))
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(14, 4))
        for name, rows in runs.items():
            ls = "-" if name == "marangoni" else "--"
            t = [w["t"] for w in rows]
            a1.plot(t, [1e3 * w["spread"] for w in rows], ls, label=name)
            sel = [w["ur"] for w in rows if 0.1 <= w["t"] <= 0.25 + 1e-9]
            a2.plot(1e3 * mids, np.mean(sel, axis=0), "o" + ls, label=f"{name}, mean over 0.10–0.25 s")
            sel = [w["ur"] for w in rows if 0.04 <= w["t"] <= 0.095]
            a2.plot(1e3 * mids, np.mean(sel, axis=0), "s" + ls, alpha=0.5, label=f"{name}, mean over 0.04–0.09 s (merging)")
            if name == "marangoni":
                for ts in (0.1, 0.2, 0.4):
                    w = min(rows, key=lambda w: abs(w["t"] - ts))
                    a3.plot(1e3 * mids, w["gamma"], "o-", label=f"t = {w['t']:g} s")
        a1.set_xlabel("t [s]")
        a1.set_ylabel("spot spread [mm]")
        a1.set_title("drop particles: mean distance from spot centre")
        a2.axhline(0, color="k", lw=0.5)
        a2.set_xlabel("distance from the nearest spot centre [mm]")
        a2.set_ylabel("mean radial film velocity u_r [m/s]")
        a2.set_title("outflow (+) from the spots")
        a3.axhline(1e-4, color="k", lw=0.5)
        a3.set_xlabel("distance from the nearest spot centre [mm]")
        a3.set_ylabel("mean γ [N/m]")
        a3.set_title("tension dip at the spots (γ0 = 1e-4)")
        for a in (a1, a2, a3):
            a.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=90)


if __name__ == "__main__":
    main()
