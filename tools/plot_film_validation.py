#!/usr/bin/python3
"""Figures and the continuum reference for docs/validation/film_dynamics.md.

Reads the CSVs written by tools/film_validation.sh from the given folder and writes
film_capillary_wave.png, film_capillary_modes.png, film_flat.png, film_bubble_rest.png and
film_height.png into its parent (docs/validation/).
Also computes the exact linear response of a soap bubble to the same push (Lamb's normal modes,
omega_l^2 = (v/R)^2 (l-1)(l+2)) and measures its front the way validation_cases.cpp does, to show
that the measure itself returns v. Usage: /usr/bin/python3 tools/plot_film_validation.py DIR
"""
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from numpy.polynomial import legendre  # noqa: E402

R, GAMMA, RHO, H0 = 0.8, 1.1e-5, 1000.0, 4e-7
V = np.sqrt(GAMMA / (RHO * H0))


def read(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def front_speed(t, w, s, threshold=0.5, fit=(0.5, 1.6)):
    """The front measure of validation_cases.cpp: per bin edge, the first time the jump of w
    across it reaches `threshold` of its largest value; a line through (time, distance)."""
    jump = np.abs(np.diff(w, axis=1))
    edges = 0.5 * (s[1:] + s[:-1])
    ts, ss = [], []
    for b, edge in enumerate(edges):
        if edge < fit[0] or edge > fit[1]:
            continue
        a = jump[:, b]
        if t[np.argmax(a)] > 0.9 * t[-1]:
            continue
        level = threshold * a.max()
        k = int(np.argmax(a >= level))
        t0, a0 = (t[k - 1], a[k - 1]) if k > 0 else (0.0, 0.0)
        ts.append(t0 + (t[k] - t0) * (level - a0) / (a[k] - a0))
        ss.append(edge)
    return np.polyfit(ts, ss, 1)[0], np.array(ts), np.array(ss)


def lamb_response(cap=0.2, duration=0.2, lmax=400, bins=56, end=12.5, dt=0.02):
    """Normal speed of a soap bubble pushed inward in a polar cap, sum over Lamb modes l >= 2."""
    ls = np.arange(lmax + 1)
    mu = np.cos(np.linspace(0.0, cap / R, 4001))
    cap_modes = np.array([(2 * l + 1) / 2 * -np.trapz(legendre.legval(mu, [0] * l + [1]), mu) for l in ls])
    omega = np.sqrt(np.maximum((V / R) ** 2 * (ls - 1) * (ls + 2), 1e-30))
    t = np.arange(dt, end, dt)
    s = (np.arange(bins) + 0.5) * np.pi * R / bins
    p = np.array([legendre.legval(np.cos(s / R), [0] * l + [1]) for l in ls])
    w = np.zeros((len(t), bins))
    for k, tk in enumerate(t):
        m = np.where(tk < duration, np.sin(omega * tk), np.sin(omega * tk) - np.sin(omega * (tk - duration))) / omega
        m = -m * cap_modes
        m[:2] = 0.0  # breathing and translation are removed from the simulated signal too
        w[k] = m @ p
    return t, w, s


def capillary(folder):
    sizes = [n for n in (1000, 2000, 4000, 8000, 16000) if os.path.exists(f"{folder}/capillary_wave_N{n}.csv.profile.csv")]
    if not sizes:
        return
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    n = 8000 if 8000 in sizes else sizes[-1]
    d = np.genfromtxt(f"{folder}/capillary_wave_N{n}.csv.profile.csv", delimiter=",", skip_header=1)
    t, w = d[:, 0], d[:, 1:]
    s = (np.arange(w.shape[1]) + 0.5) * np.pi * R / w.shape[1]
    lim = np.abs(w).max()
    axes[0].pcolormesh(s, t, w, shading="auto", cmap="RdBu_r", vmin=-lim, vmax=lim)
    axes[0].plot(s, s / V, "k--", lw=1, label=f"s = v t, v = {V:.4f} m/s")
    speed, ts, ss = front_speed(t, w, s)
    axes[0].plot(ss, ts, "ko", ms=3, label=f"front (fit {speed:.4f} m/s)")
    axes[0].set(xlabel="geodesic distance from the pushed pole s [m]", ylabel="t [s]", ylim=(0, t[-1]),
                title=f"normal speed of the wave, N = {n}")
    axes[0].legend(loc="upper left")
    lt, lw_, ls_ = lamb_response()
    theory_speed, _, _ = front_speed(lt, lw_, ls_)
    rows = []
    for n in sizes:
        d = np.genfromtxt(f"{folder}/capillary_wave_N{n}.csv.profile.csv", delimiter=",", skip_header=1)
        tt, ww = d[:, 0], d[:, 1:]
        sp, _, _ = front_speed(tt, ww, (np.arange(ww.shape[1]) + 0.5) * np.pi * R / ww.shape[1])
        rows.append((n, sp))
    axes[1].plot([r[0] for r in rows], [100 * (r[1] / V - 1) for r in rows], "o-", label="simulation (H = 4 dx)")
    axes[1].axhline(100 * (theory_speed / V - 1), color="g", ls=":", label="same measure on Lamb's exact response")
    axes[1].axhspan(-5, 5, color="0.9", zorder=0)
    axes[1].set(xscale="log", xlabel="particles", ylabel="front speed − √(γ/ρh) [%]", title="front speed vs resolution")
    axes[1].legend()
    fig.tight_layout()
    fig.savefig(f"{folder}/../film_capillary_wave.png", dpi=90)
    print(f"capillary wave: Lamb reference front speed {theory_speed:.5f} m/s ({100 * (theory_speed / V - 1):+.2f}%)")
    for n, sp in rows:
        print(f"  N = {n}: {sp:.4f} m/s ({100 * (sp / V - 1):+.2f}%)")


def modes(folder):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for n in (4000, 16000):
        path = f"{folder}/capillary_modes_N{n}.csv"
        if os.path.exists(path):
            d = read(path)
            ax.plot(d["kH"], d["ratio"], "o-", label=f"N = {n}")
    k = np.linspace(0, 5.5, 100)
    ax.plot(k, 1 - k**2 / 112, "k:", label="1 − (kH)²/112 (Spiky Laplacian, small kH)")
    ax.set(xlabel="kH = √(l(l+1)) H / R", ylabel="ω simulated / ω Lamb", title="standing waves of the bubble")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{folder}/../film_capillary_modes.png", dpi=90)


def flat(folder):
    paths = {k: f"{folder}/flat_{k}.csv" for k in ("rest", "rest_square", "jitter", "jitter_offset", "bump")}
    if not all(os.path.exists(p) for p in paths.values()):
        return
    d = {k: read(p) for k, p in paths.items()}
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.3))
    for key, label in (("jitter", "p = α_h ρc² h/h0 (chosen)"), ("jitter_offset", "p = α_h ρc² (h/h0 − 1)")):
        axes[0].plot(d[key]["time_s"], d[key]["h_std_rel"], label=label)
        axes[1].plot(d[key]["time_s"], d[key]["min_distance_rel"], label=label)
    axes[0].set(xlabel="t [s]", ylabel="std(h)/h_rest", title="jittered flat film: evenness")
    axes[1].set(xlabel="t [s]", ylabel="closest pair / Δx", title="jittered flat film: closest pair", ylim=(0, 0.7))
    axes[0].legend()
    axes[1].legend()
    axes[2].plot(d["bump"]["time_s"], d["bump"]["bump_peak_rel"])
    axes[2].set(xlabel="t [s]", ylabel="max h/h_rest − 1", title="Gaussian bump a = 0.2, σ = 5Δx")
    axes[3].semilogy(d["rest"]["time_s"], d["rest"]["max_speed_m_s"], label="hexagonal lattice")
    axes[3].semilogy(d["rest_square"]["time_s"], d["rest_square"]["max_speed_m_s"], label="square lattice")
    axes[3].set(xlabel="t [s]", ylabel="max |u| [m/s]", title="flat film at rest")
    axes[3].legend()
    fig.tight_layout()
    fig.savefig(f"{folder}/../film_flat.png", dpi=90)


def bubble(folder):
    path = f"{folder}/bubble_rest.csv"
    if not os.path.exists(path):
        return
    d = read(path)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(d["time_s"], 100 * (d["radius_m"] / d["radius_m"][0] - 1))
    ax[0].set(xlabel="t [s]", ylabel="R_eq/R_eq(0) − 1 [%]", title="closed bubble at rest, R = 0.8 m")
    ax[1].plot(d["time_s"], d["max_speed_m_s"])
    ax[1].set(xlabel="t [s]", ylabel="max |u| [m/s]", title="settling of the discretised sphere")
    fig.tight_layout()
    fig.savefig(f"{folder}/../film_bubble_rest.png", dpi=90)


def height(folder):
    path = f"{folder}/height.csv"
    if not os.path.exists(path):
        return
    d = read(path)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(d["time_s"] * 10, 100 * d["mean_rel_diff"], label="mean |h − ĥ|/h")
    ax.plot(d["time_s"] * 10, 100 * d["max_rel_diff"], label="max |h − ĥ|/h")
    ax.axhline(5, color="k", ls=":", label="paper's bound on the mean (Fig. 19)")
    ax.set(xlabel="frame (10 fps)", ylabel="[%]", title="numerical vs advected height, disk R = 0.2 m")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{folder}/../film_height.png", dpi=90)


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else "docs/validation/film"
    capillary(folder)
    modes(folder)
    flat(folder)
    bubble(folder)
    height(folder)
