#!/usr/bin/python3
"""Whole-run benchmark: run a deck for a fixed number of steps at several rank counts, without
frame output, and print microseconds per particle-step, parallel efficiency and peak memory.

    /usr/bin/python3 tools/bench_run.py input/oscillating_bubble.yaml --ranks 1 2 --steps 50 \
        --set scene.film_particles=160000

Efficiency at P ranks = t(1) / (P t(P)), from the wall time of the time loop as tfsph reports it.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
DONE = re.compile(r"done: (\d+) steps in ([\d.e+-]+) s, ([\d.e+-]+) us per particle-step \(wall\), ([\d.e+-]+) core-us per "
                  r"particle-step, (\d+) ranks?, peak memory (\d+) MiB \(([\d.e+-]+) bytes per particle, ([\d.e+-]+) above the start-up baseline\)")


def run(deck, ranks, steps, sets, tfsph, extra):
    out = tempfile.mkdtemp(prefix="tfsph_bench_")
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "core" if ranks <= os.cpu_count() else "none",
           "-n", str(ranks), tfsph, deck, "-set", f"run.max_steps={steps}", "-set", "output.frames=false",
           "-set", "output.diagnostics=false", "-set", f"run.output_dir={out}", "-set", "run.end_time=1e9",
           "-set", "checkpoint.keep=1"] + [a for s in sets for a in ("-set", s)] + extra
    env = dict(os.environ, OMPI_MCA_io="romio321")
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    m = DONE.search(p.stdout)
    if p.returncode != 0 or not m:
        sys.exit(f"benchmark run failed ({' '.join(cmd)}):\n{p.stdout}\n{p.stderr}")
    return {"steps": int(m.group(1)), "wall": float(m.group(2)), "us": float(m.group(3)), "core_us": float(m.group(4)),
            "mib": int(m.group(6)), "bytes_per_particle": float(m.group(7)), "above_baseline": float(m.group(8)), "log": p.stdout}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("deck")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--set", action="append", default=[], help="deck override section.key=value")
    ap.add_argument("--tfsph", default=os.path.join(here, "..", "build", "tfsph"))
    ap.add_argument("--label", default="")
    ap.add_argument("--log-view", action="store_true", help="pass -log_view and print it for the largest rank count")
    args = ap.parse_args()
    results = {}
    for n in args.ranks:
        results[n] = run(args.deck, n, args.steps, args.set, args.tfsph, ["-log_view"] if args.log_view and n == max(args.ranks) else [])
    t1 = results.get(1, {}).get("wall")
    print(f"| case | ranks | steps | wall [s] | µs per particle-step | core-µs per particle-step | parallel efficiency | peak memory per particle [B] | above start-up baseline [B] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, r in results.items():
        eff = f"{100 * t1 / (n * r['wall']):.0f}%" if t1 else "-"
        print(f"| {args.label or os.path.basename(args.deck)} | {n} | {r['steps']} | {r['wall']:.3f} | {r['us']:.3g} | {r['core_us']:.3g} | {eff} | {r['bytes_per_particle']:.0f} | {r['above_baseline']:.0f} |")
    if args.log_view:
        print(results[max(args.ranks)]["log"])


if __name__ == "__main__":
    main()
