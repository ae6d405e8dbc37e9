#!/usr/bin/python3
"""End-to-end catenoid check at reduced size (input/catenoid.yaml with -set overrides).

Runs tfsph on 1 rank with Δx = 0.01 m (63 particles around a rim of R = 0.1 m, 567 particles)
from the cylinder at d/D = 0.33 while the rims separate at 0.015 m/s, through the Laplace limit
d/D = 0.66274 (t = 4.44 s) to t = 5.4 s, then checks with tools/catenoid.py:
  * the mean relative radial distance of the fluid particles to the analytic catenoid,
    mean_i |r_i − a cosh(z_i/a)|/R, stays below 0.06 (the paper's bound, Fig. 17) in every frame
    with d/D below the Laplace limit. Why 0.06 holds at this resolution too: the error is set by the
    dynamics, not by Δx. With the deck's pull and drag the full-size deck (Δx = 0.005 m) and this
    one give per-band maxima 0.042/0.025/0.016/0.034 and 0.044/0.028/0.017/0.034 (d/D 0.33–0.4,
    0.4–0.5, 0.5–0.6, 0.6–0.663; docs/validation/rims.md): the largest is the starting cylinder's
    0.044. The check fails for the causes measured there: undamped, the film oscillates about the
    catenoid and reaches 0.063 near the limit; pulled at twice the speed with a drag of 2–10 1/s
    it lags the soft neck mode by 0.066–0.11.
  * the film contracts onto the catenoid (mean error < 0.015 once; measured 0.002), and its mean
    curvature tends to 0: mean |2κ_c| R over the frames with 0.5 <= d/D < 0.6 below 0.3 (the
    cylinder has 1; measured 0.21 here, 0.16 at full size; the settled film at rest reaches 0.01).
  * the neck collapses beyond the limit: the neck radius falls below Δx (pinch-off) after the
    Laplace limit and before t = 5.4 s (measured 5.26 s here, 5.34 s at full size);
  * the film volume stays constant (no reseeding).
One rank: the physics is rank independent (tests/regression, the MPI tests), and at 2 ranks the
collective HDF5 writes of the 270 frames (every 0.02 s, needed to see the approach to the limit)
take longer than the 567-particle run itself. About 11 s on the 2-core machine (20 s under load).
"""
import os
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "app"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import run_tfsph  # noqa: E402
import catenoid  # noqa: E402
from tfsph_frames import Run  # noqa: E402

SOURCE = run_tfsph.SOURCE_DIR
TOLERANCE = 0.06
END = 5.4


def main():
    temporary = len(sys.argv) <= 1
    work = tempfile.mkdtemp(prefix="catenoid_run_") if temporary else sys.argv[1]
    ranks = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "run")
    shutil.rmtree(out, ignore_errors=True)  # frames of an earlier run must not enter the check
    code, stdout, stderr, seconds = run_tfsph.run(ranks, [
        os.path.join(SOURCE, "input", "catenoid.yaml"),
        "-set", "scene.spacing=0.01", "-set", f"run.end_time={END}", "-set", "run.frame_interval=0.02",
        "-set", f"run.output_dir={out}", "-set", "checkpoint.time_interval=0"], timeout=300)
    checks = run_tfsph.Checks()
    checks.check(code == 0, "tfsph runs the reduced catenoid", stdout[-2000:] + stderr[-2000:])
    if code == 0:
        rows = catenoid.analyse(Run(out))
        below = [r for r in rows if r["ratio"] < catenoid.LAPLACE_LIMIT]
        if not below:
            checks.check(False, "frames below the Laplace limit exist", f"{len(rows)} frames, none below d/D = "
                         f"{catenoid.LAPLACE_LIMIT}")
            checks.finish()
        for r in below:
            print(f"t = {r['time']:.2f} s  d/D = {r['ratio']:.4f}  error {r['error_mean']:.4f}  "
                  f"<|2kc|>R {r['curvature_abs_mean']:.3f}  neck/R {r['neck']:.3f}")
        worst = max(below, key=lambda r: r["error_mean"])
        checks.check(len(below) > 200 and below[-1]["ratio"] > 0.66 and worst["error_mean"] < TOLERANCE,
                     f"mean catenoid error < {TOLERANCE} in every frame up to the Laplace limit",
                     f"{len(below)} frames up to d/D = {below[-1]['ratio']:.4f}; largest {worst['error_mean']:.4f} "
                     f"at t = {worst['time']:.2f} s")
        smallest = min(r["error_mean"] for r in below)
        checks.check(smallest < 0.015, "the film contracts onto the catenoid", f"smallest mean error {smallest:.4f}")
        band = [r["curvature_abs_mean"] for r in below if 0.5 <= r["ratio"] < 0.6]
        checks.check(band and np.mean(band) < 0.3, "mean curvature tends to 0 (mean |2κ_c| R < 0.3 at 0.5 <= d/D < 0.6)",
                     f"{np.mean(band) if band else float('nan'):.3f}")
        limit = next((r["time"] for r in rows if r["ratio"] >= catenoid.LAPLACE_LIMIT), None)
        pinch = next((r["time"] for r in rows if r["neck"] * r["R"] < r["dx"]), None)
        checks.check(limit is not None and pinch is not None and pinch > limit,
                     "the neck collapses (below Δx) after the Laplace limit", f"limit at {limit}, pinch at {pinch}")
        volumes = [r["total_volume"] for r in rows]
        checks.check(max(volumes) - min(volumes) <= 1e-12 * max(volumes), "film volume constant",
                     f"{min(volumes)} .. {max(volumes)}")
        print(f"largest error {worst['error_mean']:.4f} (d/D = {worst['ratio']:.3f}), Laplace limit at {limit} s, "
              f"pinch-off at {pinch} s")
    print(f"run took {seconds:.1f} s")
    if temporary:
        shutil.rmtree(work, ignore_errors=True)
    checks.finish()


if __name__ == "__main__":
    main()
