#!/usr/bin/python3
"""Newton thickness profile (Fig. 11) at reduced size against Couder's decay length.

Runs input/newton_profile.yaml on 2 ranks with Δx = 0.016 m (R/Δx = 12.5: 554 particles instead of
1429) and μ = 8 Pa·s to t = 4.5 s, fits η = η0 exp(−z/L) to the thickness binned by height over the
frames at t >= 3.5 s with tools/newton_profile.analyse (the code behind docs/validation/rims.md;
bins within 4Δx of the rim left out) and compares L with Couder's L_C = 2(σ0 − σ*)/(ρ g η*).

Why this size settles in seconds. In the film plane the height pressure p = α_h γ0 h/h0² (eq. 20)
makes a 2D compressible fluid with sound speed c² = 2 α_h γ0/(ρ h0) (0.144 m/s), and the hydrostatic
profile has L = c²/g, which the deck makes equal to L_C. The profile drains in by the slowest
sloshing mode, ω1 ≈ 1.84 c/R (1.3 1/s), damped at ν_l k²/2 with ν_l = 3μ/ρ (shear + α_d bulk term)
and k = 1.84/R. The time step is the viscous one, dt = 1/(2 ν_l s) with s ≈ 2.4/Δx², so the steps
to settle, N ≈ (4.6/(ν_l k²/2))/dt ≈ 13 (R/Δx)², do not depend on μ while the mode is underdamped
and grow beyond critical damping (μ ≈ 10 Pa·s here): fewer steps need a coarser Δx. The full deck
(R/Δx = 20, μ = 2 Pa·s, Q ≈ 5) needs ~12 s; at R/Δx = 12.5 and μ = 8 Pa·s (just below critical)
the fit changes by 2% between the windows t >= 3 s and t >= 4 s.

Tolerance. The deck's model gives a linear profile whose exponential refit over the fitted bins is
0.955 L_C (docs/validation/rims.md). The discretisation steepens it: at full size, settled (μ = 8
Pa·s, t >= 4–5.5 s), L_fit/L_C = 0.86 (slope 1.11× the model's) at Δx/R = 0.05; at Δx/R = 0.1
(R = 0.1 m, g = 0.08 m/s²) the slope is 1.35× the model's, i.e. the excess (0.11 → 0.35, ×3.2 per
doubling of Δx) grows about as Δx^1.7. At Δx/R = 0.08 that predicts a slope 1.24× the model's,
L_fit/L_C ≈ 0.77 when settled (measured 0.775 in this window). Accept 0.6 <= L_fit/L_C <= 0.96:
the upper end is just above the model's own shape refitted (0.955; the discretisation only steepens
the profile), the lower one leaves about 20% below the predicted 0.77 for the residual sloshing (an
underdamped μ = 4 Pa·s run swings between 0.65 and 0.69). A factor 2 in the pressure, in g or in the −1 of eq. (20)
(L_fit/L_C ≈ 0.38 or 1.5) or an undrained film (L = ∞) fails.
"""
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "app"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import run_tfsph  # noqa: E402
import newton_profile  # noqa: E402
from tfsph_frames import Run  # noqa: E402

SOURCE = run_tfsph.SOURCE_DIR
LOW, HIGH = 0.6, 0.96


def main():
    temporary = len(sys.argv) <= 1
    work = tempfile.mkdtemp(prefix="newton_profile_run_") if temporary else sys.argv[1]
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "run")
    shutil.rmtree(out, ignore_errors=True)  # frames of an earlier run must not enter the fit
    code, stdout, stderr, seconds = run_tfsph.run(2, [
        os.path.join(SOURCE, "input", "newton_profile.yaml"),
        "-set", "scene.spacing=0.016", "-set", "film.viscosity=8", "-set", "run.end_time=4.5",
        "-set", "run.frame_interval=0.25", "-set", f"run.output_dir={out}", "-set", "checkpoint.time_interval=0"],
        timeout=400)
    checks = run_tfsph.Checks()
    checks.check(code == 0, "tfsph runs the reduced Newton profile", stdout[-2000:] + stderr[-2000:])
    if code == 0:
        r = newton_profile.analyse(Run(out), t_from=3.5, margin=4.0)
        ratio = r["L_fit"] / r["L_couder"]
        print(f"{r['used']} frames, {r['bins_fitted']} bins fitted: L_fit = {r['L_fit']:.4f} m, "
              f"L_C = {r['L_couder']:.4f} m, L_fit/L_C = {ratio:.3f}; slope {r['s_fit'] * 1e9:.1f} nm/m against the "
              f"model's {r['s_model'] * 1e9:.1f} nm/m; eta(0) = {r['eta_c'] * 1e9:.1f} nm")
        checks.check(r["bins_fitted"] >= 6, "the profile is resolved (at least 6 bins of 2Δx fitted)", str(r["bins_fitted"]))
        checks.check(LOW <= ratio <= HIGH, f"Couder decay length: {LOW} <= L_fit/L_C <= {HIGH}", f"{ratio:.3f}")
    print(f"run took {seconds:.1f} s")
    if temporary:
        shutil.rmtree(work, ignore_errors=True)
    checks.finish()


if __name__ == "__main__":
    main()
