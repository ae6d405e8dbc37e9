#!/usr/bin/python3
"""Full-size cube relaxation (docs/validation/bulk.md): run input/cube_relaxation.yaml with tfsph,
then measure per frame the sphericity deviation of the drop (tools/bulk_shape.py) and compare
the mechanical pressure inside (diagnostics column bulk_core_total_pressure_Pa: the state-equation
pressure plus the cohesion virial, mean over the particles within R/2 of the centre) with the
Laplace pressure 2γ/R. Writes docs/validation/bulk_relaxation.csv and .png.

    /usr/bin/python3 tools/bulk_relaxation.py [--ranks 2] [--tfsph build/tfsph] [--out DIR]
        [--analyse-only] [--set key=value ...]
"""
import argparse
import csv
import glob
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import bulk_shape  # noqa: E402

root = os.path.join(here, "..")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--tfsph", default=os.path.join(root, "build", "tfsph"))
    ap.add_argument("--out", default="/tmp/tfsph_bulk_relaxation")
    ap.add_argument("--deck", default=os.path.join(root, "input", "cube_relaxation.yaml"))
    ap.add_argument("--analyse-only", action="store_true", help="only analyse the frames already in --out")
    ap.add_argument("--set", action="append", default=[], help="deck override section.key=value")
    ap.add_argument("--docs", default=os.path.join(root, "docs", "validation"))
    args = ap.parse_args()
    if not args.analyse_only:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(args.ranks), args.tfsph, args.deck,
               "-set", f"run.output_dir={args.out}"] + [a for s in args.set for a in ("-set", s)]
        env = dict(os.environ, OMPI_MCA_io="romio321")
        p = subprocess.run(cmd, env=env, capture_output=True, text=True)
        print(p.stdout[-2000:])
        if p.returncode != 0:
            sys.exit(f"tfsph failed:\n{p.stderr}")
    rows = {round(float(r["time_s"]), 9): r for r in csv.DictReader(open(os.path.join(args.out, "diagnostics.csv")))}
    table = []
    for path in sorted(glob.glob(os.path.join(args.out, "frames", "frame_*.h5"))):
        frame = bulk_shape.read_frame(path)
        shape = bulk_shape.shape(frame["position"], frame["normal"], frame["mass"])
        r = rows.get(round(frame["time"], 9))
        if r is None:
            continue
        table.append({"time_s": frame["time"], "sphericity_deviation": shape["sphericity_deviation"],
                      "surface_particles": shape["surface_particles"], "surface_radius_m": shape["mean_radius"],
                      "core_total_pressure_Pa": float(r["bulk_core_total_pressure_Pa"]),
                      "core_eos_pressure_Pa": float(r["bulk_core_pressure_Pa"]),
                      "laplace_pressure_Pa": float(r["bulk_laplace_pressure_Pa"]),
                      "kinetic_energy_J": float(r["bulk_kinetic_energy_J"]),
                      "particles": int(float(r["bulk_particles"]))})
    os.makedirs(args.docs, exist_ok=True)
    with open(os.path.join(args.docs, "bulk_relaxation.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
        w.writeheader()
        w.writerows(table)
    last = table[-1]
    # The pressure over the last quarter of the run (the drop at rest), as a mean.
    tail = [t for t in table if t["time_s"] >= 0.75 * last["time_s"]]
    p_mean = sum(t["core_total_pressure_Pa"] for t in tail) / len(tail)
    lap = last["laplace_pressure_Pa"]
    print(f"{last['particles']} particles, t = {last['time_s']:.3f} s: sphericity deviation {last['sphericity_deviation']:.4f} "
          f"(start {table[0]['sphericity_deviation']:.4f}); core pressure {last['core_total_pressure_Pa']:.3f} Pa, "
          f"last-quarter mean {p_mean:.3f} Pa, Laplace 2γ/R = {lap:.3f} Pa, error {100 * (p_mean / lap - 1):+.1f}%")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = [r["time_s"] for r in table]
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].semilogy(t, [r["sphericity_deviation"] for r in table], "o-", ms=3)
    ax[0].axhline(0.02, color="grey", ls="--", label="2% criterion")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("sphericity deviation (l ≤ 4 RMS)")
    ax[0].legend()
    ax[0].set_title(f"cube → sphere, {last['particles']} particles")
    ax[1].plot(t, [r["core_total_pressure_Pa"] for r in table], "o-", ms=3, label="p + p_coh (mechanical), core")
    ax[1].plot(t, [r["laplace_pressure_Pa"] for r in table], "k--", label="Laplace 2γ/R")
    ax[1].fill_between(t, [0.9 * r["laplace_pressure_Pa"] for r in table], [1.1 * r["laplace_pressure_Pa"] for r in table],
                       color="grey", alpha=0.2, label="±10%")
    ax[1].set_ylim(-20, 3 * lap)
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("pressure [Pa]")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.docs, "bulk_relaxation.png"), dpi=110)


if __name__ == "__main__":
    main()
