"""End-to-end behaviour of the tfsph executable at a given rank count: bad input gives one clear
message and a non-zero exit without hanging; a good deck runs, writes its outputs, and exits 0.

    /usr/bin/python3 tests/app/test_cli.py NP WORKDIR
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from run_tfsph import SOURCE_DIR, Checks, run  # noqa: E402

np = int(sys.argv[1])
work = sys.argv[2]
os.makedirs(work, exist_ok=True)
t = Checks()
deck = os.path.join(SOURCE_DIR, "input", "kinematic.yaml")
small = ["-set", "scene.film_particles=1500", "-set", "scene.bulk_particles=1500", "-set", "run.end_time=0.3"]


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


good = open(deck).read()
bad_key = write("bad_key.yaml", good.replace("  cfl: 0.5", "  cfl: 0.5\n  clf: 0.2"))
# Each case: (arguments, expected exit code, text expected once on stderr).
cases = [
    ([bad_key, "--check"], 1, f"{bad_key}:10:3: unknown key 'clf' in 'run' (did you mean 'cfl'?)"),
    ([bad_key], 1, f"{bad_key}:10:3: unknown key 'clf' in 'run' (did you mean 'cfl'?)"),
    ([os.path.join(work, "missing.yaml")], 1, "cannot read deck"),
    ([deck, "-set", "film.gamma0=abc"], 1, "command line: -set film.gamma0=abc"),
    ([deck, "-set", "run.cfll=0.1"], 1, "unknown key 'cfll' in 'run' (did you mean 'cfl'?)"),
    ([deck, "--no-such-option"], 2, "unknown option '--no-such-option'"),
    ([], 2, "no deck given"),
    ([write("syntax.yaml", "schema_version: 1\nrun: [unclosed\n")], 1, "YAML syntax error"),
    ([write("version.yaml", good.replace("schema_version: 1", "schema_version: 7"))], 1, "schema_version 7 is not supported"),
    ([write("range.yaml", good.replace("cfl: 0.5", "cfl: 5"))], 1, "'run.cfl' = 5 is out of range"),
    ([deck, "-restart", os.path.join(work, "no_such_checkpoint.h5")] + small + ["-set", f"run.output_dir={work}/r"], 1,
     "no_such_checkpoint.h5"),
]
for args, code, message in cases:
    rc, out, err, seconds = run(np, args, timeout=60)
    label = " ".join(os.path.basename(a) for a in args)
    t.check(rc == code, f"[{label}] exit code {rc}, expected {code}", err)
    t.check(err.count(message) == 1, f"[{label}] stderr names the problem once: {message!r}", err)
    t.check("MPI_ABORT" not in err and "Traceback" not in err and "Segmentation" not in err,
            f"[{label}] no abort or crash dump", err)

rc, out, err, _ = run(np, [deck, "--check"])
t.check(rc == 0 and "deck OK" in out, "--check of a good deck", out + err)
rc, out, err, _ = run(np, ["--help-deck"])
t.check(rc == 0 and "gamma0" in out and "[film]" in out and out.count("schema_version") >= 1, "--help-deck lists the keys", err)

# A good run: outputs in the output directory.
outdir = os.path.join(work, "run")
rc, out, err, _ = run(np, [deck] + small + ["-set", f"run.output_dir={outdir}", "-set", "checkpoint.step_interval=20"])
t.check(rc == 0, "kinematic run exits 0", out + err)
t.check(out.count(" frame    time [s]") == 1, "progress table printed once (rank 0 only)", out)
for name in ["deck.resolved.yaml", "run.log", "diagnostics.csv", "frames/frames.xmf", "frames/frame_000003.h5",
             "checkpoints/latest"]:
    t.check(os.path.exists(os.path.join(outdir, name)), f"output {name} exists", out)
rows = open(os.path.join(outdir, "diagnostics.csv")).read().strip().splitlines()
t.check(len(rows) == 1 + 4, f"diagnostics.csv has a header and 4 frame rows, got {len(rows)}", "\n".join(rows))
t.check("frame" in open(os.path.join(outdir, "run.log")).read(), "run.log holds the progress table")

# A film run: the computed output fields (not stored per particle, made while a frame is written)
# appear in the frames with the values of their definitions. float64 frames, so the comparison is
# exact: thickness_nm = 2.0 * h_adv * 1e9 and area = half_volume / h, the same operations in the
# same order as film/film_fields.cpp; colour is display sRGB in [0, 1] and varies with the thickness.
import h5py  # noqa: E402
import numpy  # noqa: E402

film_out = os.path.join(work, "film")
rc, out, err, _ = run(np, [os.path.join(SOURCE_DIR, "input", "oscillating_bubble.yaml"), "-set", "scene.film_particles=600",
                           "-set", "run.max_steps=3", "-set", "output.precision=float64", "-set", f"run.output_dir={film_out}"])
t.check(rc == 0, "film run exits 0", out + err)
with h5py.File(os.path.join(film_out, "frames", "frame_000000.h5"), "r") as f:
    g = f["film"]
    t.check(all(name in g for name in ["thickness_nm", "colour", "area", "h_adv", "half_volume", "h"]),
            f"film frame holds the computed fields, has {sorted(g.keys())}")
    if all(name in g for name in ["thickness_nm", "colour", "area", "h_adv", "half_volume", "h"]):
        t.check(numpy.array_equal(g["thickness_nm"][...], 2.0 * g["h_adv"][...] * 1e9), "thickness_nm = 2 h_adv in nm, exactly")
        t.check(numpy.array_equal(g["area"][...], g["half_volume"][...] / g["h"][...]), "area = V/h, exactly")
        colour = g["colour"][...]
        t.check(colour.shape == (len(g["h"]), 3) and colour.min() >= 0.0 and colour.max() <= 1.0,
                f"colour is N x 3 in [0, 1], shape {colour.shape}")
        t.check(numpy.ptp(colour, axis=0).max() > 0.01, "colour varies over the film (Perlin/thickness variation)")
t.finish()
