#!/usr/bin/python3
"""Full-size mean-curvature validation (paper Appendix B, Fig. 16).

Runs the C++ driver `curvature_validation` (built from tests/film_geometry) on 10,000 uniformly
random points on the sphere, torus and trigonometric surface, for the three curvature schemes of
src/film/curvature.hpp and kernel radii 2.5-6, and writes

    docs/validation/curvature.csv   one row per (surface, scheme, kernel radius, variant)
    docs/validation/curvature.png   analytic vs numerical kappa per surface, like Fig. 16
    docs/validation/curvature.md    the tables and the findings

Usage: /usr/bin/python3 tools/validate_curvature.py [--build-dir build] [--n 10000] [--seed 1]
Takes about half a minute on one core.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SURFACES = ["sphere", "torus", "trig"]
TITLES = {"sphere": "sphere R = 1", "torus": "torus c = 0.8, a = 0.3", "trig": "trigonometric surface"}
TARGETS = {"sphere": 0.03, "torus": 0.10, "trig": 0.10}  # RMS error / max |kappa|
SCHEMES = ["fit", "normalised", "paper"]
RADII = [2, 2.5, 3, 4, 5, 6]
PLOT_RADIUS = 4
JITTER = 0.01  # out-of-surface noise, in spacings, for the robustness table


def run(exe, surface, n, seed, radius, scheme, extra=(), csv_path=None):
    cmd = [exe, "--surface", surface, "--n", str(n), "--seed", str(seed), "--kernel-radius", str(radius),
           "--scheme", scheme, *extra]
    if csv_path:
        cmd += ["--csv", csv_path]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()
    row = dict(item.split("=", 1) for item in out.split())
    row["variant"] = "_".join(a.lstrip("-") for a in extra) or "default"
    return row


def load_points(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data


def plot(points, path):
    """Rows: surfaces. Columns: analytic kappa, numerical kappa (fit), error, numerical vs analytic."""
    fig = plt.figure(figsize=(17, 12.5))
    for row, surface in enumerate(SURFACES):
        fit, paper = points[surface]["fit"], points[surface]["paper"]
        inside = fit["interior"] > 0
        lo, hi = np.percentile(fit["kappa_exact"], [0, 100])
        err = fit["kappa_numeric"] - fit["kappa_exact"]
        span = max(abs(lo), abs(hi))
        if hi - lo < 1e-9:  # the sphere: one value
            lo, hi = lo - 0.1 * span, hi + 0.1 * span
        panels = [(fit["kappa_exact"], "analytic $\\kappa_c$", "viridis", (lo, hi)),
                  (fit["kappa_numeric"], "numerical $\\kappa_c$ (fit, H = %g dx)" % PLOT_RADIUS, "viridis", (lo, hi)),
                  (err, "error (fit)", "coolwarm", (-0.1 * span, 0.1 * span))]
        for col, (values, title, cmap, limits) in enumerate(panels):
            ax = fig.add_subplot(3, 4, 4 * row + col + 1, projection="3d")
            xs, ys, zs = fit["x"], fit["z"], fit["y"]  # the torus axis and the height field's y up
            sc = ax.scatter(xs, ys, zs, c=values, cmap=cmap, vmin=limits[0], vmax=limits[1], s=1.5, linewidths=0)
            ax.set_title("%s: %s" % (TITLES[surface], title), fontsize=9)
            ax.set_box_aspect((np.ptp(xs), np.ptp(ys), max(np.ptp(zs), 0.3 * np.ptp(xs))))
            ax.set_axis_off()
            fig.colorbar(sc, ax=ax, shrink=0.6, pad=0.0)
        ax = fig.add_subplot(3, 4, 4 * row + 4)
        # The sphere's analytic curvature is one value, so plot against height there instead.
        abscissa = (lambda d: d["y"]) if surface == "sphere" else (lambda d: d["kappa_exact"])
        ax.plot(abscissa(paper)[inside], paper["kappa_numeric"][inside], ".", ms=1.5, alpha=0.35,
                color="tab:orange", label="eq. (21) as written")
        ax.plot(abscissa(fit)[inside], fit["kappa_numeric"][inside], ".", ms=1.5, alpha=0.5,
                color="tab:blue", label="quadric fit (default)")
        if surface == "sphere":
            ax.axhline(-1.0, color="k", lw=0.8)
            ax.set_xlabel("y [m]")
        else:
            ax.plot([lo, hi], [lo, hi], "k-", lw=0.8)
            ax.set_xlabel("analytic $\\kappa_c$ [1/m]")
        ax.set_ylabel("numerical $\\kappa_c$ [1/m]")
        ax.set_title("%s, interior points, H = %g dx" % (TITLES[surface], PLOT_RADIUS), fontsize=9)
        ax.legend(loc="upper left", fontsize=8, markerscale=6)
    fig.suptitle("Mean curvature on 10,000 uniformly random points (cf. paper Fig. 16)")
    fig.tight_layout()
    fig.savefig(path, dpi=85)


def table(rows, scheme, variant="default", key="rms_relative"):
    lines = ["| surface | " + " | ".join("H = %g dx" % r for r in RADII) + " |",
             "|---|" + "---|" * len(RADII)]
    for surface in SURFACES:
        cells = []
        for radius in RADII:
            match = [r for r in rows if r["surface"] == surface and r["scheme"] == scheme and
                     r["variant"] == variant and float(r["kernel_radius"]) == radius]
            value = float(match[0][key]) if match else float("nan")
            ok = value < TARGETS[surface]
            cells.append(("%.2f%%" % (100 * value)) + ("" if ok else " ✗"))
        lines.append("| %s | %s |" % (surface, " | ".join(cells)))
    return "\n".join(lines)


def jitter_table(rows):
    lines = ["| surface | scheme | " + " | ".join("H = %g dx" % r for r in RADII) + " |",
             "|---|---|" + "---|" * len(RADII)]
    for surface in SURFACES:
        for scheme in SCHEMES:
            cells = []
            for radius in RADII:
                value = float(pick(rows, surface, scheme, radius, "jitter_%s" % JITTER)["rms_relative"])
                cells.append(("%.2f%%" % (100 * value)) + ("" if value < TARGETS[surface] else " ✗"))
            lines.append("| %s | %s | %s |" % (surface, scheme, " | ".join(cells)))
    return "\n".join(lines)


def pick(rows, surface, scheme, radius, variant="default"):
    for r in rows:
        if (r["surface"], r["scheme"], r["variant"]) == (surface, scheme, variant) and \
                float(r["kernel_radius"]) == radius:
            return r
    raise KeyError((surface, scheme, radius, variant))


def pct(row, key="rms_relative"):
    return "%.2f%%" % (100 * float(row[key]))


def write_markdown(rows, path, n, seed):
    neighbours = {r: float(pick(rows, "sphere", "fit", r)["neighbors"]) for r in RADII}
    d = {}
    for s in SURFACES:
        for sc in SCHEMES:
            for r in RADII:
                d["%s_%s_%g" % (s, sc, r)] = pct(pick(rows, s, sc, r))
                d["%s_%s_%g_mean" % (s, sc, r)] = "%+.3f" % float(pick(rows, s, sc, r)["mean_error"])
    for s in SURFACES:
        for sc in ["normalised", "paper"]:
            d["%s_%s_metric" % (s, sc)] = pct(pick(rows, s, sc, 4, "metric"))
        for sc in SCHEMES:
            d["%s_%s_exact" % (s, sc)] = pct(pick(rows, s, sc, 4, "exact-normals"))
        for r in RADII:
            d["%s_fit_j%g" % (s, r)] = pct(pick(rows, s, "fit", r, "jitter_%s" % JITTER))
        d["%s_angle" % s] = "%.4f" % float(pick(rows, s, "fit", 4)["normal_rms_angle"])
        d["%s_h" % s] = "%.0f%%" % (100 * float(pick(rows, s, "fit", 4)["h_rms_relative"]))
    nb = " | ".join("%g: %.0f" % (r, neighbours[r]) for r in RADII)
    text = """# Mean-curvature validation (paper Appendix B, Fig. 16)

Generated by `tools/validate_curvature.py` (n = {n} uniformly random points per surface, seed {seed},
driver `tests/film_geometry/curvature_validation`). Raw numbers: `curvature.csv`; figure:
`curvature.png`. The reduced-size version (2,500 points) runs in ctest as
`test_film_geometry` (`Fig16Reduced`).

**Set-up.** Points uniform by area (so unevenly spaced) on the sphere R = 1, the torus
(c = 0.8, a = 0.3) and the height field y = 0.1(3 sin x + 2 cos z + 4 sin(2x + z)), x, z in [0, 2π].
Kernel support H = k·dx with dx = sqrt(A/n). V_j = h0·A/n. The pipeline is that of a simulation's
first step: PCA normals bootstrapped with every orientation accepted, signed by the surface's known
side, refitted with the neighbour rule n_i·n_j ≥ 0.2; numerical height eq. (11); curvature. The
error is κ_c(numerical) − κ_c(analytic) over points at least H from the open edges (all points on
closed surfaces); the tables give its RMS divided by max|κ_c| (1, 2.12 and 1.21). Targets: 3%
(sphere), 10% (torus, trig). ✗ marks a miss. Mean film neighbours per point, by k: {nb}.

## Default: quadric fit (`CurvatureScheme::kQuadraticFit`)

{table_fit}

## Eq. (21) divided by its kernel moment (`kNormalisedLaplacian`)

{table_norm}

## Eq. (21) as written (`kPaperLaplacian`)

{table_paper}

## Robustness: particles 1% of a spacing off the surface

Each point moved along its normal by U(−1, 1)·0.01·dx (`--jitter 0.01`); the error is still taken
against the smooth surface. Fit / normalised / paper:

{table_jitter}

Any curvature estimator differentiates the positions twice, so an out-of-surface displacement δ
changes κ by ~δ/H² = δ/(k dx)²: the noise part falls like k⁻² (fit on the sphere: {sphere_fit_j4}
at k = 4, {sphere_fit_j6} at k = 6) and, relative to 1/R, grows with the resolution R/dx for a
fixed δ/dx. All three schemes suffer; the fit least (4–5× less than eq. 21 at k = 4), the
normalised form most, since dividing by the noisy moment adds its noise. In a simulation
particles always carry some such noise (the capillary force itself smooths it), so this table,
not the noise-free one, is the one that argues for a larger kernel radius.

Mean errors [1/m] at k = 4 (fit / normalised / paper): sphere {sphere_fit_4_mean} / {sphere_normalised_4_mean} /
{sphere_paper_4_mean}, torus {torus_fit_4_mean} / {torus_normalised_4_mean} / {torus_paper_4_mean}, trig
{trig_fit_4_mean} / {trig_normalised_4_mean} / {trig_paper_4_mean}.

## Why eq. (21) as written misses the sphere target, and the fix

Eq. (21) as written meets no sphere target up to k = 6 ({sphere_paper_6} at k = 6, {sphere_paper_4}
at k = 4). Three causes, each measured:

1. **The area weights V_j/h_j are biased on random points.** For independent points the self term
   of eq. (11) adds V·W(0) to a neighbour sum that already averages h0, so h is high by
   dx²·W(0) = 17% at k = 4 (tested in `FilmHeight.RandomPointsAreBiasedByTheSelfTerm`), and its
   noise is large (RMS of h/h0 − 1: {sphere_h} at k = 4). Eq. (21) scales with Σ A_j, so it
   reads the curvature 10% too small on the sphere (mean error {sphere_paper_4_mean} at k = 4).
   Dividing eq. (21) by its own discrete moment ½ Σ_j A_j |∇W_ij| |r~_ij| (continuum value 1)
   makes it exact for a paraboloid under any sampling and removes the bias (mean
   {sphere_normalised_4_mean}), RMS {sphere_normalised_4} at k = 4.
2. **The PCA normal's tilt leaks into the Laplacian.** With the analytic normals the normalised
   form gives {sphere_normalised_exact} on the sphere at k = 4; with PCA normals (RMS tilt
   {sphere_angle} rad) {sphere_normalised_4}. A tilt δ adds δ·Σ_j A_j ξ_j 2|∇W|/|r~|, which vanishes
   only for a symmetric neighbourhood. Removing the tilt first with the kernel-corrected SPH gradient
   of z (the authors' "frame correction") did not help: the gradient of z picks up the quadratic part
   through the same irregular sampling (measured during development with an option since removed:
   3.7% on the sphere at k = 4 with analytic normals, against 0.15% without the correction).
3. **Anisotropic neighbourhoods weight the two principal curvatures unequally**, which matters on the
   torus and the trigonometric surface (κ1 ≠ κ2): the normalised form still gives {torus_normalised_4}
   / {trig_normalised_4} there at k = 4.

The fix (default) fits the local quadric z = g·ξ + ½ξᵀKξ to the film neighbours by weighted least
squares with the Spiky gradient weights A_j|∇W_ij| and returns 2κ_c = tr K. It uses the same
neighbours, kernel, area weights and tangent frame as eq. (21); for a neighbourhood with isotropic
second and fourth moments and no odd ones (a hexagonal lattice) it reduces exactly to a radial
Laplacian of the eq. (21) kind, tr K = 4 Σ_j w_j z_j r~_j² / Σ_j w_j r~_j⁴ (tested to 1e-12); it is
exact for any quadric under any sampling (tested), and the tilt g is solved for, not leaked, so the
PCA normal error drops out (analytic vs PCA normals at k = 4: sphere {sphere_fit_exact} vs
{sphere_fit_4}). The weights were chosen for robustness: weights A_j|∇W|/r~³ (which make the
isotropic limit equal to eq. (21) normalised) or eq. (21)'s A_j|∇W|/r~ gave 30% and 10% less
noise-free error but 3.9× and 1.2× more error from 1%-of-dx out-of-surface noise on the sphere at
k = 4 (measured during development: 22% and 7.1% against 5.7%). It is the "moving least
squares" view of the paper's own geometry source (Wang et al. 2020). It falls back to the normalised form where the fit is singular (fewer
than 5 neighbours, or neighbours on a line). Its remaining error is the O(H²) truncation of the
quadric, so it grows with k: the smallest radius meeting all targets is **k = 2.5** (≈ 20
neighbours); at k = 2 (≈ 13 neighbours) a few points have too one-sided a neighbourhood for a
5-parameter fit and the sphere misses its target ({sphere_fit_2}). The normalised form meets all
targets from k = 5 ({sphere_normalised_5} / {torus_normalised_5} / {trig_normalised_5}).

## The metric g of eq. (14)

Implemented as an option (`CurvatureOptions::metric`, Laplacian schemes): g_i = I + ∇z∇zᵀ with ∇z
the kernel-corrected gradient of the height function at i, and |∇_s W| = |g_i⁻¹ ∇W|. Since the
tangent plane is the PCA plane through i's neighbourhood, ∇z at i is only the residual tilt (~1e-2),
and g⁻¹ changes |∇W| by O(|∇z|²) ~ 1e-4. Measured at k = 4 (RMS/max|κ|, normalised scheme, without →
with metric): sphere {sphere_normalised_4} → {sphere_normalised_metric}, torus {torus_normalised_4} →
{torus_normalised_metric}, trig {trig_normalised_4} → {trig_normalised_metric}; paper scheme: sphere
{sphere_paper_4} → {sphere_paper_metric}, torus {torus_paper_4} → {torus_paper_metric}, trig {trig_paper_4} →
{trig_paper_metric}. **The identity metric is as accurate; tfsph uses g = I** (the option stays for this
comparison, and the quadric fit has no use for it: its gradient g absorbs the tilt).

## Kernel radius (decisions.md item 4)

For the curvature of particles lying exactly on the surface, the default scheme needs little
support: k = 2.5 meets every target with random points, and beyond k = 3 the error grows with k
(truncation of the quadric, ∝ k²). Eq. (21) as written would need k > 6 for the sphere. With
particles 1% of a spacing off the surface the noise part falls like k⁻² and the sphere target needs
k = 6 ({sphere_fit_j6}; {sphere_fit_j5} at k = 5, {sphere_fit_j4} at k = 4); the torus and the
trigonometric surface meet theirs from k = 2.5–3. So the radius trades truncation against noise, and
the right value depends on how much out-of-surface noise a running film carries, which the dynamic
validations (capillary wave, bubble at rest) must measure. As a starting point k = 4 (≈ 50
neighbours; {sphere_fit_4} / {torus_fit_4} / {trig_fit_4} here, {sphere_fit_j4} / {torus_fit_j4} /
{trig_fit_j4} with 1% noise) costs less than half the authors' 6 (≈ 113 neighbours, 2.3× the pair
work); k = 5–6 if the films prove noisy.

## Other film-geometry measurements (asserted in the unit tests)

* **Height, eq. (11), flat lattice** with V = h0 × cell area: h/h0 − 1 = cell area × Σ W − 1, the
  quintic's lattice-sum error (`FilmHeight.FlatLatticeGivesRestHeight`):

  | kernel radius | 3 | 4 | 6 |
  |---|---|---|---|
  | square lattice, spacing dx | 6.3e-5 | 5.6e-6 | 7.7e-7 |
  | hexagonal lattice, nearest-neighbour distance dx | 1.3e-4 | 2.3e-4 | 3.0e-6 |

  Not monotone in k (Poisson summation: the kernel's Fourier transform at the reciprocal lattice).
* **Height on random points** is biased by the self term, E[h]/h0 = 1 + dx²W(0) (1.17 at k = 4),
  and noisy (RMS 36% at k = 4, 27% at k = 5): random particles are a worst case; a relaxed film is
  near-lattice. Even (Fibonacci) sphere, n = 4000, k = 4: RMS 0.28%, max 1.6% at the poles.
* **PCA normals** (k = 4), RMS angle on the unit sphere: even (Fibonacci) 2.9e-3 / 1.15e-3 / 4.6e-4
  rad at n = 1000 / 4000 / 16000; random 2.5e-2 / 1.24e-2 / 6.1e-3 rad (∝ n^-1/2). Exact (1e-13)
  on planes for any sampling.
* **Fibonacci sphere** spacing: nearest-neighbour distance 0.87–1.00 × sqrt(4πR²/n), mean 0.97.
* **Mesh sampling** (`sample_mesh`, weighted sample elimination) of `input/meshes/irregular_bubble.obj`
  at spacing 0.06 m (3560 points): nearest-neighbour distance 0.75–1.19 spacings, mean 0.85; the
  pyramid-sum volume Σ (A/N)/3 n·(x − c) matches the mesh volume to 0.05%.
""".format(n=n, seed=seed, nb=nb, table_fit=table(rows, "fit"), table_norm=table(rows, "normalised"),
           table_paper=table(rows, "paper"), table_jitter=jitter_table(rows), **d)
    with open(path, "w") as out:
        out.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    parser.add_argument("--n", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out-dir", default=os.path.join(ROOT, "docs", "validation"))
    args = parser.parse_args()
    exe = os.path.join(args.build_dir, "tests", "film_geometry", "curvature_validation")
    if not os.access(exe, os.X_OK):
        sys.exit("validate_curvature: %s not found; build the target curvature_validation first" % exe)
    os.makedirs(args.out_dir, exist_ok=True)

    rows = []
    points = {s: {} for s in SURFACES}
    with tempfile.TemporaryDirectory() as tmp:
        for surface in SURFACES:
            for scheme in SCHEMES:
                for radius in RADII:
                    plot_it = radius == PLOT_RADIUS and scheme in ("fit", "paper")
                    path = os.path.join(tmp, "%s_%s.csv" % (surface, scheme)) if plot_it else None
                    rows.append(run(exe, surface, args.n, args.seed, radius, scheme, csv_path=path))
                    if plot_it:
                        points[surface][scheme] = load_points(path)
                rows.append(run(exe, surface, args.n, args.seed, 4, scheme, ("--exact-normals",)))
                for radius in RADII:
                    rows.append(run(exe, surface, args.n, args.seed, radius, scheme, ("--jitter", str(JITTER))))
                if scheme != "fit":
                    rows.append(run(exe, surface, args.n, args.seed, 4, scheme, ("--metric",)))
            print("validate_curvature: %s done" % surface, flush=True)

    fields = ["surface", "scheme", "variant", "kernel_radius", "jitter", "n", "seed", "spacing", "support", "interior",
              "neighbors", "mean_error", "rms_error", "max_error", "max_kappa", "rms_relative",
              "normal_rms_angle", "h_rms_relative"]
    with open(os.path.join(args.out_dir, "curvature.csv"), "w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    plot(points, os.path.join(args.out_dir, "curvature.png"))
    write_markdown(rows, os.path.join(args.out_dir, "curvature.md"), args.n, args.seed)
    failed = [s for s in SURFACES if float(pick(rows, s, "fit", PLOT_RADIUS)["rms_relative"]) >= TARGETS[s]]
    for s in SURFACES:
        print("  %-6s fit k=%g: RMS/max|kappa| = %s (target %.0f%%)"
              % (s, PLOT_RADIUS, pct(pick(rows, s, "fit", PLOT_RADIUS)), 100 * TARGETS[s]))
    print("validate_curvature: wrote curvature.csv, curvature.png, curvature.md in %s" % args.out_dir)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
