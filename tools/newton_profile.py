#!/usr/bin/python3
"""Newton thickness profile (paper Fig. 11, §9): film thickness against height on a vertical film.

Usage:
  /usr/bin/python3 tools/newton_profile.py RUN_DIR [--from T] [--csv F] [--png F]

Reads the frames of a newton_profile run (input/newton_profile.yaml), takes the fluid particles
(boundary = 0) of the frames at t >= --from (default: the last third of the run), bins the
thickness η = 2h (numerical half-height h) by height z above the rim centre (along −gravity) and
fits
  * an exponential η = η0 exp(−z/L) (least squares on ln η)  → the decay length L_fit,
  * a straight line η = η0 − s z                              → the slope s_fit.
It compares them with
  * Couder et al. (1989): η(z) = η* exp(−ρ g η* z / (2(σ0 − σ*))), decay length
    L_C = 2(σ0 − σ*)/(ρ g η*)  (z = height; the paper writes it with z the depth),
  * this model: the film is at rest when the pressure force of Algorithm 2, −(V/h)∇(h p) (film/
    film_forces.hpp), balances gravity, ∇(h p) = ρ h g. With p = α_h (γ0/h0)(h/h0) (eq. 20 without
    the −1, film.height_pressure_offset = false) that is 2 α_h γ0 h ∇h / h0² = ρ h g: a *linear*
    profile, slope s_model = ρ g h0² / (2 α_h γ0) (in h; twice that in η), whose local decay length
    at the centre is L_model = h_c / s_model = 2 α_h γ0 h_c / (ρ g h0²).
Bins within --margin spacings (default 2) of the rim (top and bottom) are left out of the fits.
Writes the binned profile to --csv and a plot to --png and prints the numbers.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tfsph_frames import Run  # noqa: E402


def analyse(run, t_from=None, margin=2.0, sigma_drop=4e-6, eta_star=387.875e-9):
    """Bins η = 2h by height over the frames at t >= t_from and fits the exponential and the line.

    Returns a dict with the binned rows (z, mean, std, samples), the fit mask, L_fit, the slope
    and the predictions (L_couder, s_model, L_model, L_model_expfit). The ctest test
    tests/scenes/test_newton_profile_run.py calls this, so the test and the docs share one fit.
    """
    deck = run.deck
    rho = float(deck["film"]["density"])
    g_vec = np.array(deck["film"]["gravity"], float)
    g = np.linalg.norm(g_vec)
    up = -g_vec / g
    h0 = float(deck["film"]["rest_half_thickness"])
    alpha_h = float(deck["film"]["alpha_h"])
    gamma0 = float(deck["film"]["gamma0"])
    R = float(deck["scene"]["radius"])
    dx = float(deck["scene"]["spacing"])
    centre = np.array(deck["scene"]["center"], float)
    offset = bool(deck["film"].get("height_pressure_offset", False))

    frames = list(run.frames())
    t_end = frames[-1].time
    if t_from is None:
        t_from = frames[0].time + 2.0 / 3.0 * (t_end - frames[0].time)
    zs, etas = [], []
    used = 0
    for f in frames:
        if f.time < t_from - 1e-12:
            continue
        fluid = f["boundary"] == 0
        zs.append((f["position"][fluid] - centre) @ up)
        etas.append(2.0 * f["h"][fluid])
        used += 1
    z, eta = np.concatenate(zs), np.concatenate(etas)

    width = 2.0 * dx
    edges = np.arange(-R, R + 0.5 * width, width)
    which = np.digitize(z, edges) - 1
    rows = []
    for b in range(len(edges) - 1):
        sel = which == b
        if sel.sum() < 3:
            continue
        zc = 0.5 * (edges[b] + edges[b + 1])
        rows.append((zc, eta[sel].mean(), eta[sel].std(), int(sel.sum())))
    rows = np.array(rows)
    interior = np.abs(rows[:, 0]) <= R - margin * dx - 0.5 * width
    zb, eb = rows[interior, 0], rows[interior, 1]
    w = rows[interior, 3]
    # Exponential fit: weighted least squares on ln η; linear fit on η.
    c_exp = np.polyfit(zb, np.log(eb), 1, w=np.sqrt(w))
    L_fit = -1.0 / c_exp[0]
    eta0_exp = np.exp(c_exp[1])
    c_lin = np.polyfit(zb, eb, 1, w=np.sqrt(w))
    s_fit = -c_lin[0]  # in η per metre
    eta_c = c_lin[1]

    L_couder = 2.0 * sigma_drop / (rho * g * eta_star)
    s_model_h = rho * g * h0 ** 2 / (2.0 * alpha_h * gamma0) if not offset else rho * g * h0 ** 2 / (alpha_h * gamma0)
    s_model = 2.0 * s_model_h  # in η
    L_model = eta_c / s_model
    # Exponential fitted to the model's straight line over the same bins (what the fit would give
    # for a perfect model profile), to separate "shape" from "slope".
    model_line = eta_c - s_model * zb
    L_model_expfit = -1.0 / np.polyfit(zb, np.log(np.maximum(model_line, 1e-30)), 1, w=np.sqrt(w))[0]
    return dict(z=z, eta=eta, rows=rows, interior=interior, used=used, t_from=t_from, t_end=t_end, R=R,
                L_fit=L_fit, eta0_exp=eta0_exp, s_fit=s_fit, eta_c=eta_c, L_couder=L_couder, s_model=s_model,
                L_model=L_model, L_model_expfit=L_model_expfit, bins_fitted=int(interior.sum()))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", help="run folder (with frames/ and deck.resolved.yaml)")
    p.add_argument("--from", dest="t_from", type=float, default=None, help="average frames at t >= this [s]")
    p.add_argument("--sigma-drop", type=float, default=4e-6, help="σ0 − σ* [N/m] (default 4e-6: σ* = 71.996 mN/m, σ0 = 72 mN/m)")
    p.add_argument("--eta-star", type=float, default=387.875e-9, help="η* [m] (default the paper's 387.875 nm)")
    p.add_argument("--margin", type=float, default=2.0, help="leave out bins within this many spacings of the rim (default 2)")
    p.add_argument("--csv", default="docs/validation/newton_profile.csv")
    p.add_argument("--png", default="docs/validation/newton_profile.png")
    a = p.parse_args(argv)

    run = Run(a.run)
    r = analyse(run, a.t_from, a.margin, a.sigma_drop, a.eta_star)
    z, eta, rows, interior, used, t_from, t_end, R = (r[k] for k in ("z", "eta", "rows", "interior", "used", "t_from", "t_end", "R"))
    L_fit, eta0_exp, s_fit, eta_c = r["L_fit"], r["eta0_exp"], r["s_fit"], r["eta_c"]
    L_couder, s_model, L_model, L_model_expfit = r["L_couder"], r["s_model"], r["L_model"], r["L_model_expfit"]

    print(f"frames used: {used} (t >= {t_from:.3g} s of {t_end:.3g} s), fluid samples: {len(z)}")
    print(f"fit: eta(0) = {eta_c * 1e9:.2f} nm, exponential decay length L_fit = {L_fit:.4f} m, "
          f"linear slope s_fit = {s_fit * 1e9:.2f} nm/m")
    print(f"Couder: L_C = 2(sigma0 - sigma*)/(rho g eta*) = {L_couder:.4f} m  -> L_fit/L_C = {L_fit / L_couder:.3f}")
    print(f"model: slope s = {s_model * 1e9:.2f} nm/m (s_fit/s = {s_fit / s_model:.3f}); "
          f"L at the centre = {L_model:.4f} m; exponential fit of the model line = {L_model_expfit:.4f} m "
          f"(L_fit/that = {L_fit / L_model_expfit:.3f})")

    for path in (a.csv, a.png):
        if path and os.path.dirname(path):
            os.makedirs(os.path.dirname(path), exist_ok=True)
    if a.csv:
        with open(a.csv, "w") as out:
            out.write("# Newton profile: thickness eta = 2h binned by height z (bins of 2 dx), "
                      f"frames t >= {t_from:.3g} s of run {os.path.abspath(run.folder)}\n")
            out.write(f"# L_fit_m={L_fit:.6g}, L_couder_m={L_couder:.6g}, L_model_centre_m={L_model:.6g}, "
                      f"L_model_expfit_m={L_model_expfit:.6g}, slope_fit_nm_per_m={s_fit * 1e9:.6g}, "
                      f"slope_model_nm_per_m={s_model * 1e9:.6g}\n")
            out.write("z_m,eta_mean_nm,eta_std_nm,samples,in_fit,eta_couder_nm,eta_model_nm\n")
            for (zc, em, es, n), inside in zip(rows, interior):
                out.write(f"{zc:.6g},{em * 1e9:.6g},{es * 1e9:.6g},{int(n)},{int(inside)},"
                          f"{eta_c * np.exp(-zc / L_couder) * 1e9:.6g},{(eta_c - s_model * zc) * 1e9:.6g}\n")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        pick = np.random.default_rng(0).choice(len(z), size=min(len(z), 4000), replace=False)
        ax.plot(z[pick], eta[pick] * 1e9, ".", ms=1.5, color="0.7", label="particles")
        ax.errorbar(rows[:, 0], rows[:, 1] * 1e9, yerr=rows[:, 2] * 1e9, fmt="o", ms=3, color="C1",
                    label="binned mean ± std")
        zz = np.linspace(-R, R, 200)
        ax.plot(zz, eta0_exp * np.exp(-zz / L_fit) * 1e9, "C1--", lw=1, label=f"exp fit, L = {L_fit:.3f} m")
        ax.plot(zz, eta_c * np.exp(-zz / L_couder) * 1e9, "C0", lw=1.5,
                label=f"Couder, L = {L_couder:.3f} m")
        ax.plot(zz, (eta_c - s_model * zz) * 1e9, "C2:", lw=1.5, label="model (linear), eq. (20) balance")
        ax.set_xlabel("height z above the rim centre [m]")
        ax.set_ylabel("thickness η = 2h [nm]")
        ax.set_title(f"Newton profile, t ≥ {t_from:.3g} s ({used} frames)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
