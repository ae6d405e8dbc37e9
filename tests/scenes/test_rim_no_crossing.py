#!/usr/bin/python3
"""No particle crosses a rim or plane in 1,000 steps of each rim scene (the rims issue).

Runs each rim deck of input/ on 2 ranks for run.max_steps = 1000 at reduced size (-set overrides
below, a few seconds each), with run.end_time raised so the 1000 steps are all taken, and evaluates
the signed distance φ of every film particle (boundary == 0) to every solid of the deck's
`boundaries` list (the formulas of src/boundary/implicit_solid.cpp; moving solids translate with
velocity·t) in every output frame and in the end-of-run checkpoint (the state after step 1000).
Asserts φ >= −tol for all, and that every run exits 0 after exactly 1000 steps.
Tolerance: frames store positions as float32, each coordinate rounded by at most 2^-24 |x|, so φ
(1-Lipschitz in x) is off by at most √3 · 2^-24 · max|x| (≈ 6e-8 m at |x| = 0.6 m, 1e-5 Δx here);
the checkpoint is double: 64 · 2^-53 · (max|x| + |c|), the double rounding of the few operations in φ.
A particle through a wire or plane lands at φ ≈ −(wire radius) or below, orders above either bound.
Rim particles (boundary != 0) sit on the wire by construction and are not checked; their φ at t = 0
(−wire radius) checks the distance formulas against the rim_disk, catenoid and square_frame scenes' construction.
All six rim decks apply (each has solids in `boundaries`); bulk particles (dripping) are reported,
not asserted: the issue's requirement is about the film.
"""
import glob
import math
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "app"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import run_tfsph  # noqa: E402
import tfsph_frames  # noqa: E402

SOURCE = run_tfsph.SOURCE_DIR
STEPS = 1000
# deck -> overrides that shrink it (particle count) and a frame interval that gives a few frames.
SCENES = {
    "newton_profile": ["scene.spacing=0.02", "run.frame_interval=1.0"],
    "catenoid": ["scene.spacing=0.02", "run.frame_interval=0.5"],
    "square_frame": ["scene.spacing=0.1", "run.frame_interval=1.0"],
    "rayleigh_taylor": ["scene.spacing=0.025", "run.frame_interval=1.0"],
    "half_bubble": ["scene.film_particles=200", "run.frame_interval=1.0"],
    "dripping": ["scene.film_particles=150", "run.frame_interval=0.25"],
}


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def solid_phi(s, x, t):
    """Signed distance of points x (N,3) to one solid at time t (implicit_solid.cpp)."""
    c = np.asarray(s.get("center", [0, 0, 0]), float) + t * np.asarray(s.get("velocity", [0, 0, 0]), float)
    a = unit(s.get("axis", [0, 0, 1]))
    d = x - c
    kind = s["type"]
    if kind == "plane":
        return d @ a
    if kind in ("circular_rim", "tube"):
        z = d @ a
        radial = d - np.outer(z, a)
        rho = np.linalg.norm(radial, axis=1)
        if kind == "tube":
            return s["radius"] - rho if s.get("inside", False) else rho - s["radius"]
        # distance to the centre circle, minus the wire radius (a torus)
        return np.hypot(rho - s["radius"], z) - s["wire_radius"]
    if kind == "square_frame":
        e = unit(s["edge_direction"])
        f = np.cross(a, e)
        r = s["radius"]
        best = np.full(len(x), np.inf)
        for off, dirn in ((f, e), (-f, e), (e, f), (-e, f)):
            mid = c + r * off
            tt = np.clip((x - mid) @ dirn, -r, r)
            best = np.minimum(best, np.linalg.norm(x - (mid + np.outer(tt, dirn)), axis=1))
        return best - s["wire_radius"]
    raise SystemExit(f"unknown solid type {kind}")


def min_phi(solids, x, t):
    if len(x) == 0:
        return math.inf
    return min(float(solid_phi(s, x, t).min()) for s in solids)


def main():
    work = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="rim_no_crossing_")
    os.makedirs(work, exist_ok=True)
    checks = run_tfsph.Checks()
    total = 0.0
    for name, overrides in SCENES.items():
        out = os.path.join(work, name)
        args = [os.path.join(SOURCE, "input", name + ".yaml"), "-set", f"run.max_steps={STEPS}",
                "-set", "run.end_time=1000", "-set", f"run.output_dir={out}", "-set", "checkpoint.time_interval=0"]
        for o in overrides:
            args += ["-set", o]
        code, stdout, stderr, seconds = run_tfsph.run(2, args, timeout=300)
        total += seconds
        log = stdout + stderr
        checks.check(code == 0, f"{name}: tfsph runs", log[-2000:])
        checks.check(f"done: {STEPS} steps" in log, f"{name}: {STEPS} steps taken", log[-1000:])
        if code != 0:
            continue
        run = tfsph_frames.Run(out)
        solids = run.deck.get("boundaries") or []
        checks.check(len(solids) > 0, f"{name}: deck has solids")
        spacing = None
        worst, worst_where, worst_bulk = math.inf, "", math.inf
        states = []
        for path in run.paths:
            with h5py.File(path, "r") as f:
                x = np.asarray(f["film/position"][()], float)
                b = np.asarray(f["film/boundary"][()])
                float32 = f["film/position"].dtype == np.float32
                xb = np.asarray(f["bulk/position"][()], float) if "bulk" in f else np.zeros((0, 3))
                states.append((os.path.basename(path), float(np.asarray(f.attrs["time"]).reshape(-1)[0]), x, b, xb,
                               float32))
        ckpts = sorted(glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5")))
        checks.check(len(ckpts) > 0, f"{name}: end-of-run checkpoint written")
        if ckpts:
            with h5py.File(ckpts[-1], "r") as f:
                checks.check(int(f.attrs["step"]) == STEPS, f"{name}: checkpoint at step {STEPS}", str(f.attrs["step"]))
                xb = np.asarray(f["bulk/position"][()], float) if "bulk" in f else np.zeros((0, 3))
                states.append((os.path.basename(ckpts[-1]), float(f.attrs["time"]), np.asarray(f["film/position"][()], float),
                               np.asarray(f["film/boundary"][()]), xb, False))
        wires = [q for q in solids if q["type"] in ("circular_rim", "square_frame")]
        # (hanging_hemisphere's and half_bubble's rim particles are not laid on a wire centre line)
        if states and wires and run.deck["scene"]["type"] in ("rim_disk", "catenoid", "square_frame"):
            # Self-check of the distance formulas: rim particles are laid on the wire's centre line,
            # so at t = 0 their median φ (nearest solid) is −wire_radius to float32 rounding.
            label, t, x, b, xb, float32 = states[0]
            rim = x[np.asarray(b).reshape(len(x), -1)[:, 0] != 0]
            phis = np.min([solid_phi(q, rim, t) for q in wires], axis=0)
            want = -min(q["wire_radius"] for q in wires)
            checks.check(len(rim) > 0 and abs(float(np.median(phis)) - want) < 1e-6 * max(1.0, float(np.abs(x).max())),
                         f"{name}: rim particles on the wire (φ = −wire radius)", f"median {np.median(phis)} vs {want}")
        for label, t, x, b, xb, float32 in states:
            film = x[np.asarray(b).reshape(len(x), -1)[:, 0] == 0]
            if spacing is None:  # Δx from the first frame: median nearest-neighbour distance
                p = film[:400]
                dd = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2) + np.eye(len(p)) * 1e9
                spacing = float(np.median(dd.min(axis=1)))
            scale = max(float(np.abs(x).max()), 1e-300)
            centres = max(float(np.linalg.norm(np.asarray(s.get("center", [0, 0, 0]), float))) for s in solids)
            tol = math.sqrt(3) * 2.0 ** -24 * scale if float32 else 64 * 2.0 ** -53 * (scale + centres + 1.0)
            phi = min_phi(solids, film, t)
            checks.check(phi >= -tol, f"{name}: no film particle inside a solid ({label}, t = {t:.4g} s)",
                         f"min φ = {phi:.3e} m < −{tol:.1e} m")
            if phi < worst:
                worst, worst_where = phi, f"{label} t={t:.4g}"
            worst_bulk = min(worst_bulk, min_phi(solids, xb, t))
        bulk = f", bulk min φ/Δx = {worst_bulk / spacing:.3g}" if worst_bulk < math.inf else ""
        print(f"{name}: {len(states)} states, min φ = {worst:.4g} m = {worst / spacing:.4g} Δx (Δx ≈ {spacing:.3g} m, "
              f"at {worst_where}){bulk}; run {seconds:.1f} s", flush=True)
    print(f"runs took {total:.1f} s")
    checks.finish()


if __name__ == "__main__":
    main()
