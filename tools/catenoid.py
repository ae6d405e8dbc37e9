#!/usr/bin/python3
"""Catenoid validation (paper Figs. 13, 17, Appendix B): the film between two pulled-apart rims
against the analytic catenoid, its mean curvature, and the pinch-off beyond the Laplace limit.

Usage:
  /usr/bin/python3 tools/catenoid.py RUN_DIR [--csv F] [--png F] [--check-error TOL --until-ratio Q]

For every frame: the rims' axial positions (mean of the rim particles of solid 0 and 1) give the
separation d and the mid-plane; R is the rims' mean radius. Below the Laplace limit
d/D = 0.66274 the analytic catenoid r(z) = a cosh(z/a) (a the larger root of R = a cosh(d/(2a)),
src/geometry/catenoid.cpp) gives each fluid particle the relative radial error
e_i = |r_i − r(z_i)| / R; the reported error is the mean of e_i over the fluid particles (an
L1 mean; the max is reported too). The mean curvature column is the mean of 2κ_c (the solver's
two_kappa_c, eq. 21) over fluid particles farther than one support radius H from both rims, times R
(dimensionless; 0 for a minimal surface), with the mean of |2κ_c| R alongside.
The neck radius is the smallest median radius of fluid particles in axial slices of width Δx; the
pinch-off time is the first frame with a neck below Δx. The film has split when the particles (fluid and rim) fall into more than one connected component,
two particles connected when closer than H; the split time is the first such frame. The volume of
each component (2 Σ V) is reported, with the film volume from the diagnostics.
--check-error TOL: exit 1 unless the mean error stays below TOL in every frame with d/D below
--until-ratio (the ctest test uses this).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tfsph_frames import Run  # noqa: E402

LAPLACE_LIMIT = 0.6627434193


def neck_radius_of(R, d):
    """Larger root a of R = a cosh(d/(2a)), or None beyond the Laplace limit (bisection in t = d/(2a))."""
    if d <= 0:
        return R
    ratio = 2.0 * R / d
    t_star = 1.19967864025773
    if np.cosh(t_star) / t_star > ratio:
        return None
    lo, hi = 0.0, t_star
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if np.cosh(mid) - ratio * mid > 0:
            lo = mid
        else:
            hi = mid
    return d / (lo + hi)


def components(x, radius):
    """Number of connected components and the labels, edges between points closer than radius."""
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    pairs = cKDTree(x).query_pairs(radius, output_type="ndarray")
    import scipy.sparse as sp
    n = len(x)
    graph = sp.coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    return connected_components(graph, directed=False)


def analyse(run):
    deck = run.deck
    axis = np.array(deck["scene"]["axis"], float)
    axis /= np.linalg.norm(axis)
    centre = np.array(deck["scene"]["center"], float)
    dx = float(deck["scene"]["spacing"])
    H = float(deck["film"]["kernel_radius"]) * dx
    rows = []
    for f in run.frames():
        x, b = f["position"], f["boundary"]
        rel = x - centre
        s = rel @ axis
        radial = rel - np.outer(s, axis)
        r = np.linalg.norm(radial, axis=1)
        z1, z2 = s[b == 1].mean(), s[b == 2].mean()
        d = z2 - z1
        mid = 0.5 * (z1 + z2)
        R = 0.5 * (r[b == 1].mean() + r[b == 2].mean())
        fluid = b == 0
        z = s[fluid] - mid
        rf = r[fluid]
        a = neck_radius_of(R, d)
        if a is not None:
            e = np.abs(rf - a * np.cosh(z / a)) / R
            err_mean, err_max = e.mean(), e.max()
        else:
            err_mean = err_max = np.nan
        inner = fluid & (np.abs(s - mid) < 0.5 * d - H)
        kc = f["two_kappa_c"][inner] * R if "two_kappa_c" in f else np.array([np.nan])
        # Neck: smallest median radius over axial slices of width dx.
        slices = np.floor((z + 0.5 * d) / dx).astype(int)
        neck = np.inf
        for k in np.unique(slices):
            sel = slices == k
            if sel.sum() >= 3:
                neck = min(neck, np.median(rf[sel]))
        central = fluid & (np.abs(s - mid) < 0.5 * d - 2.0 * H)
        n_comp, labels = components(x, H)
        volumes = sorted((2.0 * f["half_volume"][labels == c].sum() for c in range(n_comp)), reverse=True)
        rows.append(dict(time=f.time, separation=d, ratio=d / (2 * R), R=R,
                         neck_analytic=(a / R if a is not None else np.nan), neck=neck / R,
                         error_mean=err_mean, error_max=err_max,
                         curvature_mean=float(np.mean(kc)) if len(kc) else np.nan,
                         curvature_abs_mean=float(np.mean(np.abs(kc))) if len(kc) else np.nan,
                         components=n_comp, volumes=volumes, dx=dx,
                         central_volume=2.0 * f["half_volume"][central].sum(), central_particles=int(central.sum()), total_volume=2.0 * f["half_volume"].sum(),
                         particles=len(x)))
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run")
    p.add_argument("--csv", default="docs/validation/catenoid.csv")
    p.add_argument("--png", default="docs/validation/catenoid.png")
    p.add_argument("--check-error", type=float, default=None)
    p.add_argument("--until-ratio", type=float, default=LAPLACE_LIMIT)
    a = p.parse_args(argv)
    run = Run(a.run)
    rows = analyse(run)
    pinch = next((r for r in rows if r["neck"] * r["R"] < r["dx"]), None)
    split = next((r for r in rows if r["components"] > 1), None)
    limit = next((r for r in rows if r["ratio"] > LAPLACE_LIMIT), None)
    print(f"{'t [s]':>7} {'d/D':>7} {'a/R':>7} {'neck/R':>7} {'err mean':>9} {'err max':>8} "
          f"{'<2kc>R':>8} {'<|2kc|>R':>9} {'comps':>5} {'volume [m3]':>12}")
    for r in rows:
        print(f"{r['time']:7.3f} {r['ratio']:7.4f} {r['neck_analytic']:7.4f} {r['neck']:7.4f} "
              f"{r['error_mean']:9.4f} {r['error_max']:8.4f} {r['curvature_mean']:8.4f} "
              f"{r['curvature_abs_mean']:9.4f} {r['components']:5d} {r['total_volume']:12.5e}")
    if limit:
        print(f"Laplace limit d/D = {LAPLACE_LIMIT} passed at t = {limit['time']:.3f} s")
    if pinch:
        print(f"neck below one spacing (pinch-off) at t = {pinch['time']:.3f} s (d/D = {pinch['ratio']:.4f})")
        for r in rows:
            if pinch["time"] - 1e-9 <= r["time"] <= pinch["time"] + 0.1:
                print(f"  t = {r['time']:.3f} s: {r['central_particles']} fluid particles farther than 2H from both "
                      f"rims, volume {r['central_volume']:.3e} m³ of {r['total_volume']:.3e} m³")
    if split:
        print(f"film split at t = {split['time']:.3f} s (d/D = {split['ratio']:.4f}) into {split['components']} "
              f"components of volume {', '.join(f'{v:.3e}' for v in split['volumes'])} m³")
    else:
        print("no split seen")
    if a.csv:
        os.makedirs(os.path.dirname(a.csv) or ".", exist_ok=True)
        with open(a.csv, "w") as out:
            out.write("# catenoid: relative radial error mean_i |r_i - a cosh(z_i/a)|/R over fluid particles; "
                      "curvature = mean 2 kappa_c * R away from the rims; neck = min slice-median radius / R\n")
            out.write("time_s,d_over_D,neck_analytic_over_R,neck_over_R,error_mean,error_max,"
                      "two_kappa_c_R_mean,abs_two_kappa_c_R_mean,components,largest_component_volume_m3,"
                      "film_volume_m3,particles\n")
            for r in rows:
                out.write(f"{r['time']:.6g},{r['ratio']:.6g},{r['neck_analytic']:.6g},{r['neck']:.6g},"
                          f"{r['error_mean']:.6g},{r['error_max']:.6g},{r['curvature_mean']:.6g},"
                          f"{r['curvature_abs_mean']:.6g},{r['components']},{r['volumes'][0]:.6g},"
                          f"{r['total_volume']:.6g},{r['particles']}\n")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        t = np.array([r["time"] for r in rows])
        fig, axes = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True)
        axes[0].plot(t, [r["error_mean"] for r in rows], "C1", label="mean |r − r_cat|/R")
        axes[0].plot(t, [r["error_max"] for r in rows], "C1:", lw=1, label="max")
        axes[0].axhline(0.06, color="0.5", lw=0.8, ls="--", label="0.06 (paper)")
        axes[0].set_ylabel("positional error")
        axes[0].set_ylim(0, max(0.15, np.nanmax([r["error_mean"] for r in rows] + [0]) * 1.2))
        axes[0].legend(fontsize=8)
        axes[1].plot(t, [r["curvature_mean"] for r in rows], "C0", label="mean 2κ_c R")
        axes[1].plot(t, [r["curvature_abs_mean"] for r in rows], "C0:", label="mean |2κ_c| R")
        axes[1].axhline(0, color="0.5", lw=0.8)
        axes[1].set_ylabel("mean curvature × R")
        # Scaled to the frames below the Laplace limit: the collapse and the scattered particles after
        # the pinch-off reach |2κ_c| R ≈ 50 and would hide the approach to 0.
        before = [r["curvature_abs_mean"] for r in rows if r["ratio"] < LAPLACE_LIMIT and np.isfinite(r["curvature_abs_mean"])]
        top = 1.15 * max(before + [1.0])
        axes[1].set_ylim(-top, top)
        axes[1].legend(fontsize=8)
        axes[2].plot(t, [r["neck"] for r in rows], "C2", label="film neck / R")
        axes[2].plot(t, [r["neck_analytic"] for r in rows], "k--", lw=1, label="catenoid a / R")
        axes[2].set_ylabel("neck radius / R")
        axes[2].set_xlabel("time [s]")
        for ax in axes:
            if limit:
                ax.axvline(limit["time"], color="r", lw=0.8, ls=":")
            if pinch:
                ax.axvline(pinch["time"], color="k", lw=0.8, ls="-.")
        axes[2].legend(fontsize=8)
        axes[0].set_title("red dotted: Laplace limit; black dash-dot: pinch-off (neck < Δx)", fontsize=10)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
    if a.check_error is not None:
        checked = [r for r in rows if r["ratio"] < a.until_ratio and np.isfinite(r["error_mean"])]
        worst = max((r["error_mean"] for r in checked), default=np.inf)
        print(f"check: largest mean error {worst:.4f} over {len(checked)} frames with d/D < {a.until_ratio} "
              f"(tolerance {a.check_error})")
        return 0 if checked and worst < a.check_error else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
