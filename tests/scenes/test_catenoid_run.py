#!/usr/bin/python3
"""End-to-end catenoid check at reduced size (input/catenoid.yaml with -set overrides).

Runs tfsph on 2 ranks with Δx = 0.01 m (63 particles around a rim of R = 0.1 m, about 600
particles) from the cylinder at d/D = 0.33 while the rims separate at 0.03 m/s, until t = 0.9 s
(d/D = 0.465, below the Laplace limit 0.6627), then checks with tools/catenoid.py that the mean
relative radial distance of the fluid particles to the analytic catenoid, mean_i |r_i − a cosh(z_i/a)|/R,
stays below 0.06 in every frame, and that the film volume stays constant.
Tolerance: the run starts from the cylinder, whose mean distance to the catenoid at d/D = 0.33 is
0.039 R (tools/catenoid.py neck_radius_of, averaged over z), and the normal motion is undamped, so
the film oscillates about the moving catenoid with about that amplitude; the full-size deck
(Δx = 0.005 m) stays below 0.047 up to d/D = 0.47 (docs/validation/rims.md). 0.06 is the paper's
bound (Fig. 17) and leaves 20% over the 0.049 measured at this size (about 6 s on 2 cores).
A film that does not contract (stays a cylinder) or bulges exceeds it: the cylinder's own error
grows to 0.085 by d/D = 0.465; the film must also pass through the catenoid (error < 0.015 once).
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "app"))
import run_tfsph  # noqa: E402

SOURCE = run_tfsph.SOURCE_DIR


def main():
    work = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="catenoid_run_")
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "run")
    code, stdout, stderr, seconds = run_tfsph.run(2, [
        os.path.join(SOURCE, "input", "catenoid.yaml"),
        "-set", "scene.spacing=0.01", "-set", "run.end_time=0.9", "-set", "run.frame_interval=0.05",
        "-set", f"run.output_dir={out}", "-set", "checkpoint.time_interval=0"], timeout=300)
    checks = run_tfsph.Checks()
    checks.check(code == 0, "tfsph runs the reduced catenoid", stdout[-2000:] + stderr[-2000:])
    if code == 0:
        p = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "tools", "catenoid.py"), out,
                            "--csv", os.path.join(work, "catenoid.csv"), "--png", "",
                            "--check-error", "0.06", "--until-ratio", "0.6627"],
                           capture_output=True, text=True)
        print(p.stdout[-3000:])
        checks.check(p.returncode == 0, "mean catenoid error < 0.06 in every frame", p.stdout[-1500:] + p.stderr)
        table = [line.split(",") for line in open(os.path.join(work, "catenoid.csv")) if line[0].isdigit()]
        # The film falls from the cylinder through the catenoid (error 0.044 at t = 0, about 0.004
        # when it crosses at t ≈ 0.2 s in this set-up): a film that never reaches the catenoid
        # stays above 0.015.
        smallest = min(float(row[4]) for row in table)
        checks.check(smallest < 0.015, "the film passes through the catenoid", f"smallest mean error {smallest}")
        volumes = [row[10] for row in table]
        checks.check(len(set(volumes)) == 1, "film volume constant", str(volumes[:3]) + " ... " + str(volumes[-3:]))
    print(f"run took {seconds:.1f} s")
    checks.finish()


if __name__ == "__main__":
    main()
