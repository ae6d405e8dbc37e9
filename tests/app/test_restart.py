"""Restart and stop signals, end to end, on the kinematic scene:
- a run restarted from a checkpoint ends bitwise equal to an uninterrupted run, on the same and on
  a different rank count;
- SIGUSR1 (to mpirun) or SIGTERM (to the ranks) writes a checkpoint and exits with code 3, and the
  run restarted from `latest` ends bitwise equal too;
- a restart that changes a physics key is refused unless -allow-physics-change is given (a checkpoint
  from before a key was added, with every value equal, is accepted with a note);
- a corrupted, truncated or foreign checkpoint is refused with a clear message.

    /usr/bin/python3 tests/app/test_restart.py SCENARIO WORKDIR [DECK]
SCENARIO: ranks | signals | refusals; DECK: kinematic (default), oscillating_bubble, or rim_reseed (a
small rim_disk deck written here: a circular rim moving at 0.3 m/s with reseeding every step; the
ranks scenario then also checks that particles were reseeded both before and after the restart).
"""
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
from run_tfsph import SOURCE_DIR, Checks, run, start  # noqa: E402

scenario, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
t = Checks()
deck_name = sys.argv[3] if len(sys.argv) > 3 else "kinematic"
deck = os.path.join(SOURCE_DIR, "input", deck_name + ".yaml")
RIM_DECK = """schema_version: 1
run: {end_time: 0.05, frame_interval: 0.05, seed: 7}
scene: {type: rim_disk, radius: 0.05, center: [0, 0, 0], axis: [0, 0, 1], edge_direction: [1, 0, 0], spacing: 0.005}
boundaries:
  - {type: circular_rim, center: [0, 0, 0], axis: [0, 0, 1], radius: 0.05, wire_radius: 0.001, velocity: [0.3, 0, 0]}
film:
  viscosity: 0.02
  gamma0: 1.0e-5
  gamma_a: 0.0
  reseeding: {enabled: true, interval: 0.0}
"""
if deck_name == "rim_reseed":
    deck = os.path.join(work, "rim_reseed.yaml")
    with open(deck, "w") as f:
        f.write(RIM_DECK)
digest_tool = os.path.join(SOURCE_DIR, "tools", "state_digest.py")
if deck_name == "kinematic":
    base = ["-set", "scene.film_particles=1500", "-set", "scene.bulk_particles=1500", "-set", "run.end_time=0.4"]
elif deck_name == "rim_reseed":  # 35 steps of 364 + reseeded particles
    base = []
else:  # the oscillating bubble, small: 60 steps with impulses, vortices and the gas pressure
    base = ["-set", "scene.film_particles=2000", "-set", "run.end_time=0.4", "-set", "run.frame_interval=0.1"]
base += ["-set", "checkpoint.step_interval=13", "-set", "checkpoint.keep=10"]


def digest(path):
    out = subprocess.run(["/usr/bin/python3", digest_tool, path], capture_output=True, text=True)
    return out.stdout.split()[0] if out.returncode == 0 and out.stdout else f"unreadable: {out.stderr}"


def reseeded(path):
    import h5py  # noqa: E402
    with h5py.File(path, "r") as f:
        return f["meta/extra_scalars"].attrs.get("film.reseeded_particles", -1.0)


def final_checkpoint(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "checkpoints", "checkpoint_*.h5")))
    return files[-1] if files else None


def reference(np, name):
    outdir = os.path.join(work, name)
    rc, out, err, _ = run(np, [deck] + base + ["-set", f"run.output_dir={outdir}"])
    t.check(rc == 0, f"uninterrupted run at {np} ranks", out + err)
    return outdir


if scenario == "ranks":
    ref = reference(1, "ref")
    ref_final = final_checkpoint(ref)
    ref_digest = digest(ref_final)
    for first, second in [(1, 1), (2, 2), (2, 1), (1, 3)]:
        outdir = os.path.join(work, f"restart_{first}_{second}")
        rc, out, err, _ = run(first, [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "run.max_steps=26"])
        t.check(rc == 0, f"first leg at {first} ranks", out + err)
        mid = os.path.join(outdir, "checkpoints", "checkpoint_000000026.h5")
        t.check(os.path.exists(mid), f"checkpoint at step 26 written ({first} ranks)", out)
        rc, out, err, _ = run(second, [deck] + base + ["-set", f"run.output_dir={outdir}", "-restart", "latest"])
        t.check(rc == 0 and "restarted from" in out, f"restart {first}->{second} runs", out + err)
        final = final_checkpoint(outdir)
        t.check(os.path.basename(final) == os.path.basename(ref_final), f"restart {first}->{second} ends at the same step",
                f"{final} vs {ref_final}")
        got = digest(final)
        t.check(got == ref_digest, f"restart {first}->{second}: state bitwise equal to the uninterrupted run",
                f"{got} vs {ref_digest}")
        if deck_name == "rim_reseed":
            before, after = reseeded(mid), reseeded(final)
            t.check(0 < before < after == reseeded(ref_final),
                    f"restart {first}->{second}: reseeding before and after the restart step ({before} then {after}), "
                    f"counter as uninterrupted ({reseeded(ref_final)})")
    # The same run at 2 and 3 ranks ends bitwise equal too.
    for np in (2, 3):
        other = reference(np, f"ref{np}")
        t.check(digest(final_checkpoint(other)) == ref_digest, f"uninterrupted run at {np} ranks equals 1 rank")

elif scenario == "signals":
    base += ["-set", "run.end_time=1.5"]  # long enough to be signalled mid-run
    ref_digest = digest(final_checkpoint(reference(2, "ref")))
    for how in ("SIGUSR1 to mpirun", "SIGTERM to ranks"):
        outdir = os.path.join(work, how.split()[0])
        longer = [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "checkpoint.step_interval=0"]
        p = start(2, longer)
        time.sleep(0.5)
        # Wait for the run to be in its loop (first frame written), then signal.
        for _ in range(200):
            if os.path.exists(os.path.join(outdir, "frames", "frame_000001.h5")):
                break
            time.sleep(0.05)
        if how.startswith("SIGUSR1"):
            p.send_signal(signal.SIGUSR1)
        else:
            ranks = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split()
            for r in ranks:
                os.kill(int(r), signal.SIGTERM)
        out, err = p.communicate(timeout=120)
        t.check(p.returncode == 3, f"{how}: exit code 3, got {p.returncode}", out + err)
        t.check("writing a checkpoint and stopping" in out, f"{how}: says it stops", out)
        t.check(os.path.exists(os.path.join(outdir, "checkpoints", "latest")), f"{how}: checkpoint written")
        rc, out2, err2, _ = run(2, longer + ["-restart", "latest"])
        t.check(rc == 0, f"{how}: restart from latest", out2 + err2)
        t.check(digest(final_checkpoint(outdir)) == ref_digest, f"{how}: restarted run bitwise equal to uninterrupted")

    # SIGKILL at an arbitrary moment, checkpointing every step: whatever was being written,
    # `latest` names a complete checkpoint, and the run continues from it to the same end state.
    outdir = os.path.join(work, "killed")
    longer = [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "checkpoint.step_interval=1",
                              "-set", "checkpoint.keep=2"]
    p = start(2, longer)
    for _ in range(400):
        if len(glob.glob(os.path.join(outdir, "checkpoints", "checkpoint_*.h5"))) >= 2:
            break
        time.sleep(0.02)
    time.sleep(0.37)
    ranks = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split()
    for r in ranks:
        os.kill(int(r), signal.SIGKILL)
    p.communicate(timeout=60)
    rc, out, err, _ = run(3, longer + ["-restart", "latest", "-set", "checkpoint.step_interval=0"])
    t.check(rc == 0 and "restarted from" in out, "after SIGKILL, restart from latest works", out + err)
    t.check(digest(final_checkpoint(outdir)) == ref_digest, "after SIGKILL: restarted run bitwise equal to uninterrupted")

elif scenario == "refusals":
    outdir = os.path.join(work, "run")
    rc, out, err, _ = run(2, [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "run.max_steps=13"])
    t.check(rc == 0, "first leg", out + err)
    ck = os.path.join(outdir, "checkpoints", "checkpoint_000000013.h5")
    rc, out, err, _ = run(2, [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "kinematic.swirl_period=3",
                                               "-restart", ck])
    t.check(rc == 1 and "kinematic.swirl_period (2 -> 3)" in err and "-allow-physics-change" in err,
            "restart changing a physics key is refused, naming the key", err)
    rc, out, err, _ = run(2, [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "kinematic.swirl_period=3",
                                               "-restart", ck, "-allow-physics-change", "-set", "run.max_steps=2"])
    t.check(rc == 0, "... and allowed with -allow-physics-change", err)
    rc, out, err, _ = run(2, [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "output.precision=float64",
                                               "-set", "run.end_time=0.5", "-restart", ck, "-set", "run.max_steps=2"])
    t.check(rc == 0, "a changed output key and end time are accepted", err)
    # A checkpoint from before a physics key was added: its stored hash differs from today's, but
    # its deck, read with today's schema, has every physics value equal (the new key at its
    # default). Simulated by overwriting the stored hash: accepted with a note, not refused.
    import shutil  # noqa: E402
    import h5py  # noqa: E402
    older = os.path.join(work, "older_schema.h5")
    shutil.copyfile(ck, older)
    with h5py.File(older, "r+") as f:
        f.attrs.modify("physics_hash", "0" * len(f.attrs["physics_hash"]))
    rc, out, err, _ = run(2, [deck] + base + ["-set", f"run.output_dir={outdir}", "-restart", older, "-set", "run.max_steps=2"])
    t.check(rc == 0 and "written before physics keys were added" in out + err,
            "a checkpoint from an older key set with equal values restarts, with a note", out + err)
    rc, out, err, _ = run(2, [deck] + base + ["-set", f"run.output_dir={outdir}", "-set", "kinematic.swirl_period=3",
                                               "-restart", older])
    t.check(rc == 1 and "kinematic.swirl_period (2 -> 3)" in err, "... and still refused when a value changed", err)
    size = os.path.getsize(ck)
    truncated = os.path.join(work, "truncated.h5")
    with open(ck, "rb") as f, open(truncated, "wb") as g:
        g.write(f.read(size // 2))
    corrupted = os.path.join(work, "corrupted.h5")
    data = bytearray(open(ck, "rb").read())
    for k in range(size // 2, size // 2 + 64):
        data[k] ^= 0x5A
    open(corrupted, "wb").write(bytes(data))
    foreign = os.path.join(work, "foreign.h5")
    import h5py  # noqa: E402
    with h5py.File(foreign, "w") as f:
        f["x"] = [1.0, 2.0]
    for path, words in [(truncated, "truncated"), (corrupted, "corrupt"), (foreign, "not a tfsph checkpoint"),
                        (os.path.join(work, "absent.h5"), "absent.h5")]:
        for np in (1, 2, 3):
            rc, out, err, secs = run(np, [deck] + base + ["-set", f"run.output_dir={outdir}", "-restart", path], timeout=60)
            t.check(rc == 1 and words in err and err.count("tfsph: error") == 1,
                    f"{os.path.basename(path)} at {np} ranks refused with one message containing '{words}'", err)
t.finish()
