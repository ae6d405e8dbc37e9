"""The bulk species end to end, on a small cube_relaxation run (8³ particles, 60 steps):
- a run restarted from a checkpoint ends bitwise equal to an uninterrupted run, on the same and on
  a different rank count, and the uninterrupted run is the same at 1, 2 and 3 ranks;
- frames hold the bulk species: group /bulk with every output field, ids from 2^62, and the
  XDMF file lists a bulk grid that ParaView can open (Polyvertex topology, position geometry).

    /usr/bin/python3 tests/bulk/test_bulk_restart.py WORKDIR
"""
import glob
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "app"))
from run_tfsph import SOURCE_DIR, Checks, run  # noqa: E402

work = sys.argv[1]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
t = Checks()
deck = os.path.join(SOURCE_DIR, "input", "cube_relaxation.yaml")
digest_tool = os.path.join(SOURCE_DIR, "tools", "state_digest.py")
# 8 particles per edge of a 4 mm cube: a few hundred particles, corners rounding, several list rebuilds.
base = [deck, "-set", "scene.bulk.edge_length=0.004", "-set", "scene.bulk.spacing=0.0005", "-set", "run.end_time=0.003",
        "-set", "run.frame_interval=0.001", "-set", "checkpoint.step_interval=20", "-set", "checkpoint.keep=10",
        "-set", "checkpoint.time_interval=0"]


def digest(path):
    out = subprocess.run(["/usr/bin/python3", digest_tool, path], capture_output=True, text=True)
    return out.stdout.split()[0] if out.returncode == 0 and out.stdout else f"unreadable: {out.stderr}"


def final_checkpoint(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "checkpoints", "checkpoint_*.h5")))
    return files[-1] if files else None


def reference(np, name):
    outdir = os.path.join(work, name)
    rc, out, err, _ = run(np, base + ["-set", f"run.output_dir={outdir}"])
    t.check(rc == 0, f"uninterrupted run at {np} ranks", out + err)
    return outdir


ref = reference(1, "ref")
ref_final = final_checkpoint(ref)
ref_digest = digest(ref_final)
t.check(ref_final is not None and not ref_digest.startswith("unreadable"), "reference checkpoint readable", ref_digest)
for first, second in [(2, 2), (2, 1), (1, 3)]:
    outdir = os.path.join(work, f"restart_{first}_{second}")
    rc, out, err, _ = run(first, base + ["-set", f"run.output_dir={outdir}", "-set", "run.max_steps=20"])
    t.check(rc == 0, f"first leg at {first} ranks", out + err)
    rc, out, err, _ = run(second, base + ["-set", f"run.output_dir={outdir}", "-restart", "latest"])
    t.check(rc == 0 and "restarted from" in out, f"restart {first}->{second} runs", out + err)
    final = final_checkpoint(outdir)
    t.check(final is not None and os.path.basename(final) == os.path.basename(ref_final),
            f"restart {first}->{second} ends at the same step", f"{final} vs {ref_final}")
    t.check(digest(final) == ref_digest, f"restart {first}->{second}: state bitwise equal to the uninterrupted run")
for np in (2, 3):
    t.check(digest(final_checkpoint(reference(np, f"ref{np}"))) == ref_digest, f"uninterrupted run at {np} ranks equals 1 rank")

# What a ParaView user opens: frames.xmf with a bulk grid, and the frame's /bulk group.
import h5py  # noqa: E402

frames = sorted(glob.glob(os.path.join(ref, "frames", "frame_*.h5")))
t.check(len(frames) == 4, f"4 frames written (t = 0, 1, 2, 3 ms), got {len(frames)}")
with h5py.File(frames[-1], "r") as f:
    t.check("bulk" in f and "film" not in f, "the frame has a bulk group and no film group", str(list(f.keys())))
    g = f["bulk"]
    for name in ("position", "velocity", "density", "pressure", "normal", "mass", "surfactant", "thickness_nm", "id"):
        t.check(name in g, f"frame field bulk/{name}", str(list(g.keys())))
    ids = g["id"][...]
    t.check(len(ids) == 512 and int(ids.min()) == 2 ** 62 and int(ids.max()) == 2 ** 62 + 511,
            "512 bulk particles with ids 2^62 .. 2^62 + 511", f"{len(ids)} {ids.min()} {ids.max()}")
    t.check(float(g["density"][...].min()) > 500 and float(g["density"][...].max()) < 1100, "densities are sensible")
xmf = open(os.path.join(ref, "frames", "frames.xmf")).read()
t.check('Name="bulk"' in xmf and "Polyvertex" in xmf and "bulk/position" in xmf and "bulk/pressure" in xmf,
        "frames.xmf lists the bulk grid with its position geometry and fields", xmf[:1500])
t.finish()
