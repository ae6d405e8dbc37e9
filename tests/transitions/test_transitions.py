"""Codimension transitions end to end (§7.1), at reduced size:
  marangoni  drops merge into a disk film (bulk -> film) at 1, 2 and 3 ranks: transfers happen,
             the final states are bitwise equal, mass and momentum are unchanged by every transfer
             (exactly) and so is the total surfactant amount, to round-off (bound below);
  rupture    the punctured bubble (film -> bulk) at 1, 2 and 3 ranks: bitwise equal, mass and
             momentum exact through the transfers;
  rupture_rim  the same with the rim criterion (transitions.max_thickness_ratio) firing: rim
             particles beyond the punctured ones (counted at the puncture step) leave, from the
             hole's edge (picked by id), at 1, 2 and 3 ranks bitwise equal (the limit uses the
             film's mean h, an exact global sum); with the ratio 0 only the punctured leave;
  rupture_erosion  the same with the edge erosion (transitions.edge_erosion_speed) firing: edge
             particles leave after the punctured ones, from the hole (picked by id), at 1, 2 and 3
             ranks bitwise equal (the draws are keyed by id and step); the closed bubble at rest
             (no puncture) loses none; restarted at 2 ranks from the 1-rank run's checkpoint at
             0.1 s (erosion before and after it), it ends bitwise equal to the uninterrupted run;
             resumed in a copy of its own output folder, its diagnostics keep their columns
             (the bubble's, NaN after the puncture) and equal the uninterrupted run's rows;
  rupture_perforation  the same with hole nucleation (transitions.perforation.*) behind a front
             spreading from the puncture at 1 m/s: several separate holes open, each particle
             within the front's reach plus a hole radius of the puncture centre when it leaves, at
             1, 2 and 3 ranks bitwise equal (sites drawn by (id, step), gathered on every rank);
             restarted at 2 ranks from the 1-rank checkpoint at 0.15 s it ends bitwise equal; with
             the rate 0 only the punctured leave; without a puncture the first hole opens the bubble;
  dripping   the hemisphere hanging from a circular rim (rim scene run coupled, thickness
             criterion; reseeding off, as it adds mass) at 1 and 2 ranks: the drained bottom goes to the bulk, the rim particles
             stay film, total mass of both species is exactly constant, bitwise equal;
  restart    the marangoni run stopped between transfers and restarted (1 -> 3 ranks) ends
             bitwise equal to the uninterrupted run.

    /usr/bin/python3 tests/transitions/test_transitions.py SCENARIO WORKDIR
"""
import csv
import glob
import os
import shutil
import subprocess
import sys

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "app"))
from run_tfsph import SOURCE_DIR, Checks, run  # noqa: E402

scenario, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
t = Checks()
digest_tool = os.path.join(SOURCE_DIR, "tools", "state_digest.py")

MARANGONI = [os.path.join(SOURCE_DIR, "input", "marangoni_droplets.yaml"),
             "-set", "scene.radius=0.06", "-set", "scene.drops.ring_radius=0.015", "-set", "scene.drops.height=0.004",
             "-set", "scene.drops.radius=0.003", "-set", "scene.drops.speed=0.3", "-set", "run.end_time=0.03",
             "-set", "run.frame_interval=0.01", "-set", "checkpoint.time_interval=0"]
RUPTURE = [os.path.join(SOURCE_DIR, "input", "bubble_rupture.yaml"),
           "-set", "scene.film_particles=1200", "-set", "run.end_time=0.09", "-set", "run.frame_interval=0.03",
           "-set", "transitions.puncture.radius=0.1", "-set", "checkpoint.time_interval=0", "-set", "film.edge_tension=true",
           "-set", "transitions.edge_erosion_speed=0"]  # the deck's erosion has its own scenario (rupture_erosion)

# The reduced rupture runs the deck's bulk (unclamped, Δx_b = 12.7 mm, ρ0 = 0.0767 kg/m³, set for
# 10,000 film particles; at 1200 the converted particles carry 8× the mass of a bulk lattice cell,
# which changes the bulk's motion, not the transfer rules these scenarios check).
# The reduced rupture with a low rim limit (1.1× the mean h), so the rim sheds within 0.6 s at
# 1200 particles (the deck's 1.25 fired from 0.46–0.54 s in the 4000-particle runs without
# erosion, docs/validation/rupture.md); frames every 0.05 s, so one falls on
# the puncture step. The deck's volume noise is off: its thick patches (h up to ~1.2 h̄ at 1200
# particles) pass a 1.1 limit anywhere on the bubble; the mass noise stays (it leaves h even).
RUPTURE_RIM = RUPTURE + ["-set", "run.end_time=0.6", "-set", "run.frame_interval=0.05",
                         "-set", "transitions.max_thickness_ratio=1.1", "-set", "scene.perlin.volume_amplitude=0"]
# The reduced rupture with the edge erosion (transitions.edge_erosion_speed) as the only criterion
# after the puncture (the rim criterion off), 0.2 s; a checkpoint at 0.1 s for the restart leg.
RUPTURE_EROSION = RUPTURE + ["-set", "run.end_time=0.2", "-set", "run.frame_interval=0.05",
                             "-set", "checkpoint.time_interval=0.1",
                             "-set", "transitions.max_thickness_ratio=0", "-set", "transitions.edge_erosion_speed=0.5"]
# The reduced rupture with hole nucleation as the only criterion after the puncture (holes of
# 0.1 m, two film spacings at 1200 particles), to 0.25 s, frames every 0.025 s to follow where the
# particles leave: over the whole film at 20 sites per m² and s (12.6 expected on the 3.14 m²
# bubble, about 2 per m², sparse against the 8 per m² at which holes of that size touch), and
# behind a front at 1 m/s at 2000 per m² and s (the front passes the punctured hole's edge at
# 0.16 s; a few holes in the band it sweeps by 0.25 s). Holes from 0.06 s, a step after the
# puncture's, so the puncture step's transfers are the punctured particles alone.
PERFORATION_RADIUS, FRONT_SPEED, PERFORATION_TIME, PERFORATION_END = 0.1, 1.0, 0.06, 0.25
RUPTURE_PERFORATION = RUPTURE + ["-set", f"run.end_time={PERFORATION_END}", "-set", "run.frame_interval=0.025",
                                 "-set", "checkpoint.time_interval=0.15", "-set", "transitions.max_thickness_ratio=0",
                                 "-set", "transitions.perforation.rate=20",
                                 "-set", f"transitions.perforation.radius={PERFORATION_RADIUS}",
                                 "-set", f"transitions.perforation.time={PERFORATION_TIME}"]
RUPTURE_PERFORATION_FRONT = RUPTURE_PERFORATION + ["-set", "transitions.perforation.rate=2000",
                                                   "-set", f"transitions.perforation.front_speed={FRONT_SPEED}"]
PUNCTURE_TIME = 0.05  # transitions.puncture.time of input/bubble_rupture.yaml; a frame falls on it
DRIPPING = [os.path.join(SOURCE_DIR, "input", "dripping.yaml"),
            "-set", "scene.film_particles=300", "-set", "run.end_time=0.5", "-set", "run.frame_interval=0.1",
            "-set", "checkpoint.time_interval=0", "-set", "film.reseeding.enabled=false"]  # reseeding adds mass


def digest(path):
    out = subprocess.run(["/usr/bin/python3", digest_tool, path], capture_output=True, text=True)
    return out.stdout.split()[0] if out.returncode == 0 and out.stdout else f"unreadable: {out.stderr}"


def final_checkpoint(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "checkpoints", "checkpoint_*.h5")))
    return files[-1] if files else None


def rows(outdir):
    with open(os.path.join(outdir, "diagnostics.csv")) as f:
        return list(csv.DictReader(f))


def leg(np, base, name, extra=()):
    outdir = os.path.join(work, name)
    rc, out, err, seconds = run(np, base + ["-set", f"run.output_dir={outdir}"] + list(extra), timeout=240)
    t.check(rc == 0, f"{name}: run at {np} ranks", out + err)
    print(f"{name}: {seconds:.1f} s", flush=True)
    return outdir


def conservation(outdir, direction, what):
    r = rows(outdir)
    last = r[-1]
    transfers = float(last[f"transfers_{direction}"])
    t.check(transfers > 0, f"{what}: {direction} transfers happen", f"{transfers}")
    # ExactAccumulator sums are exact and 2m <-> m_b/2 is exact, so the totals do not move at all.
    t.check(float(last["transfer_mass_error_kg"]) == 0.0, f"{what}: mass unchanged by the transfers",
            last["transfer_mass_error_kg"])
    t.check(float(last["transfer_momentum_error_kg_m_s"]) == 0.0, f"{what}: momentum unchanged by the transfers",
            last["transfer_momentum_error_kg_m_s"])
    # Surfactant: film -> bulk moves (V/h)Γ exactly; bulk -> film sets Γ = a/(V/h_s) and the film
    # term is (V/h_s)Γ: two roundings, |error| <= 2^-52 |a| per merged particle. So the total error
    # is at most 2^-52 × (amount moved) <= 2^-52 × transfers × max amount; the total amount bounds
    # the amount moved, so 2^-52 × total is a valid bound per transfer step; allow it per transfer.
    total = max(float(x["total_surfactant_amount_m2"]) for x in r)
    bound = transfers * 2.0 ** -52 * total
    err = float(last["transfer_surfactant_error_m2"])
    t.check(err <= bound, f"{what}: surfactant amount kept by the transfers, {err:.3g} <= {bound:.3g} m²")
    return transfers



def same_at_ranks(ref, args, what, ranks=(2, 3), prefix=""):
    """The final state at each rank count in `ranks` is bitwise that of the 1-rank leg `ref`."""
    ref_digest = digest(final_checkpoint(ref))
    for np in ranks:
        other = leg(np, args, f"{prefix}np{np}")
        t.check(digest(final_checkpoint(other)) == ref_digest, f"{what} at {np} ranks bitwise equal to 1 rank")

def puncture_state(outdir):
    """(punctured count, bulk ids) right after the puncture: the first diagnostics row with a
    film -> bulk transfer must be the puncture step's (t = puncture time; frames fall on it)."""
    r = [x for x in rows(outdir) if float(x["transfers_film_to_bulk"]) > 0]
    t.check(len(r) > 0 and abs(float(r[0]["time_s"]) - PUNCTURE_TIME) < 1e-12,
            f"{outdir}: the first transfers are the puncture's, at t = {PUNCTURE_TIME} s",
            r[0]["time_s"] if r else "no transfers")
    frame = None
    for path in sorted(glob.glob(os.path.join(outdir, "frames", "frame_*.h5"))):
        with h5py.File(path, "r") as f:
            if abs(float(f.attrs["time"]) - PUNCTURE_TIME) < 1e-12:
                frame = set(f["bulk/id"][:].tolist())
    t.check(frame is not None, f"{outdir}: a frame at the puncture time")
    return int(float(r[0]["transfers_film_to_bulk"])) if r else 0, frame or set()


def only_punctured_leave(args, name, extra, what):
    """Control leg at 1 rank: with the criterion under test off, the punctured particles are
    the only transfers."""
    off = leg(1, args, name, extra)
    punctured_off, _ = puncture_state(off)
    n_off = float(rows(off)[-1]["transfers_film_to_bulk"])
    t.check(punctured_off > 0 and n_off == punctured_off, what, f"{n_off:.0f} transfers, {punctured_off} punctured")


if scenario == "marangoni":
    ref = leg(1, MARANGONI, "np1")
    n = conservation(ref, "bulk_to_film", "marangoni")
    print(f"bulk -> film transfers: {n:.0f}; surfactant error {rows(ref)[-1]['transfer_surfactant_error_m2']} m²")
    same_at_ranks(ref, MARANGONI, "marangoni")
elif scenario == "rupture":
    ref = leg(1, RUPTURE, "np1")
    n = conservation(ref, "film_to_bulk", "rupture")
    print(f"film -> bulk transfers: {n:.0f}")
    same_at_ranks(ref, RUPTURE, "rupture")
elif scenario == "rupture_rim":
    ref = leg(1, RUPTURE_RIM, "np1")
    n = conservation(ref, "film_to_bulk", "rupture_rim")
    punctured, ids_after_puncture = puncture_state(ref)
    t.check(len(ids_after_puncture) == punctured, "rupture_rim: the frame at the puncture holds the punctured particles",
            f"{len(ids_after_puncture)} bulk particles, {punctured} transfers")
    with h5py.File(final_checkpoint(ref), "r") as f:
        xf, xb, ib = f["film/position"][:], f["bulk/position"][:], f["bulk/id"][:]
    t.check(n > punctured, f"rupture_rim: rim particles leave after the {punctured} punctured ones", f"{n:.0f} transfers")
    # The shed particles by id: in the bulk at the end, not right after the puncture.
    import numpy  # noqa: E402
    shed = numpy.array([i not in ids_after_puncture for i in ib.tolist()])
    t.check(int(shed.sum()) == int(n) - punctured, "rupture_rim: every later transfer is a shed bulk particle",
            f"{int(shed.sum())} shed, {int(n) - punctured} later transfers")
    # Where they are: the polar angle about the puncture axis (+x through the bubble's centre, the
    # origin) of the shed particles lies within 0.3 rad (3 film spacings, Δx/R = 0.1 rad each) of
    # the hole's edge (the film's smallest angle); they left from the rim and move with it.
    def angle(x):
        return numpy.arccos(numpy.clip(x[:, 0] / numpy.linalg.norm(x, axis=1), -1, 1))
    edge = numpy.sort(angle(xf))[2]
    ang_b = angle(xb[shed])
    t.check(numpy.all(numpy.abs(ang_b - edge) < 0.3), "rupture_rim: the shed particles come from the hole's edge",
            f"edge {edge:.3f} rad, shed at {numpy.round(ang_b, 3).tolist()}")
    print(f"film -> bulk transfers: {n:.0f} ({punctured} punctured)")
    # Control: the criterion off (max_thickness_ratio = 0), the same 0.6 s: only the punctured leave.
    only_punctured_leave(RUPTURE_RIM, "ratio0", ["-set", "transitions.max_thickness_ratio=0"],
                         "rupture_rim: with max_thickness_ratio = 0 only the punctured particles transfer")
    same_at_ranks(ref, RUPTURE_RIM, "rupture_rim")
elif scenario == "rupture_erosion":
    ref = leg(1, RUPTURE_EROSION, "np1")
    n = conservation(ref, "film_to_bulk", "rupture_erosion")
    punctured, ids_after_puncture = puncture_state(ref)
    t.check(n > punctured, f"rupture_erosion: edge particles leave after the {punctured} punctured ones",
            f"{n:.0f} transfers")
    import numpy  # noqa: E402
    with h5py.File(final_checkpoint(ref), "r") as f:
        xf, xb, ib = f["film/position"][:], f["bulk/position"][:], f["bulk/id"][:]
    eroded = numpy.array([i not in ids_after_puncture for i in ib.tolist()])
    t.check(int(eroded.sum()) == int(n) - punctured, "rupture_erosion: every later transfer is an eroded bulk particle",
            f"{int(eroded.sum())} eroded, {int(n) - punctured} later transfers")

    def angle(x):
        return numpy.arccos(numpy.clip(x[:, 0] / numpy.linalg.norm(x, axis=1), -1, 1))
    # Where they left: inside the hole, between the puncture and the film's edge now (the edge
    # moved on after each left), none beyond it by more than 2 film spacings (Δx/R = 0.1 rad at
    # 1200 particles): the criterion fires on the free edge only, not in the film.
    edge = numpy.sort(angle(xf))[2]
    ang_b = angle(xb[eroded])
    t.check(numpy.all(ang_b < edge + 0.2), "rupture_erosion: the eroded particles come from the hole's edge",
            f"edge {edge:.3f} rad, eroded at up to {ang_b.max():.3f} rad")
    print(f"film -> bulk transfers: {n:.0f} ({punctured} punctured), edge at {edge:.3f} rad")
    # Control: the closed bubble at rest (no puncture) has no free edge: nothing leaves.
    rest = leg(1, RUPTURE_EROSION, "at_rest", ["-set", "transitions.puncture.time=-1"])
    n_rest = float(rows(rest)[-1]["transfers_film_to_bulk"])
    t.check(n_rest == 0, "rupture_erosion: a closed bubble at rest loses no particle", f"{n_rest:.0f} transfers")
    same_at_ranks(ref, RUPTURE_EROSION, "rupture_erosion")
    # Restart: from the 1-rank run's checkpoint at 0.1 s, at 2 ranks, to the end. The draws are
    # keyed by (id, step), so the step counter and the ids must come back; eroded particles leave
    # both before and after the checkpoint, so both halves exercise the criterion.
    checkpoints = sorted(glob.glob(os.path.join(ref, "checkpoints", "checkpoint_*.h5")))
    mid, bulk_mid, t_mid = None, 0, None
    for path in checkpoints[:-1]:  # not the final one
        with h5py.File(path, "r") as f:
            tc = float(numpy.asarray(f.attrs["time"]).reshape(-1)[0])
            if abs(tc - 0.1) < 0.02 and (t_mid is None or abs(tc - 0.1) < abs(t_mid - 0.1)):
                mid, bulk_mid, t_mid = path, len(f["bulk/id"]), tc
    t.check(mid is not None, "rupture_erosion: a checkpoint at t ≈ 0.1 s", str(checkpoints))
    if mid is not None:
        t.check(punctured < bulk_mid < n, "rupture_erosion: the restart point falls between erosions",
                f"{punctured} punctured, {bulk_mid} bulk at 0.1 s, {n:.0f} at the end")
        restarted = os.path.join(work, "restart")
        rc, out, err, _ = run(2, RUPTURE_EROSION + ["-set", f"run.output_dir={restarted}", "-restart", mid], timeout=240)
        t.check(rc == 0 and "restarted from" in out, "rupture_erosion: restart at 2 ranks", out + err)
        final = final_checkpoint(restarted)
        t.check(final is not None and os.path.basename(final) == os.path.basename(final_checkpoint(ref)),
                "rupture_erosion: the restart ends at the same step", f"{final}")
        t.check(final is not None and digest(final) == digest(final_checkpoint(ref)),
                "rupture_erosion: restarted (1 -> 2 ranks) bitwise equal to the uninterrupted run")
        # Resumed in its own output folder, as a batch job does after its time limit: the
        # diagnostics file is kept and appended to, with the columns it has. The bubble's columns
        # stay after the puncture (NaN), so the restart finds the same header.
        resumed = os.path.join(work, "resumed")
        shutil.copytree(ref, resumed)
        mid_copy = os.path.join(resumed, "checkpoints", os.path.basename(mid))
        rc, out, err, _ = run(1, RUPTURE_EROSION + ["-set", f"run.output_dir={resumed}", "-restart", mid_copy], timeout=240)
        t.check(rc == 0 and "restarted from" in out, "rupture_erosion: resumed in its own output folder after the puncture",
                out + err)
        ref_rows, resumed_rows = rows(ref), rows(resumed)
        steady = [k for k in ref_rows[0] if k != "wall_s"]
        t.check(list(resumed_rows[0]) == list(ref_rows[0]) and "bubble0_volume_m3" in resumed_rows[0],
                "rupture_erosion: the resumed diagnostics keep their columns, the bubble's too")
        t.check([[r[k] for k in steady] for r in resumed_rows] == [[r[k] for k in steady] for r in ref_rows],
                "rupture_erosion: the resumed diagnostics rows equal the uninterrupted run's (but wall_s)",
                f"{len(resumed_rows)} rows against {len(ref_rows)}")
        t.check(ref_rows[-1]["bubble0_volume_m3"] == "nan", "rupture_erosion: the bubble columns are NaN after the puncture",
                ref_rows[-1]["bubble0_volume_m3"])
elif scenario == "rupture_perforation":
    import numpy  # noqa: E402

    def hole_particles(outdir, ids_after_puncture):
        """[(time of the frame it is first bulk in, its film position in the frame before)] of
        every particle that left after the puncture."""
        frames = []
        for path in sorted(glob.glob(os.path.join(outdir, "frames", "frame_*.h5"))):
            with h5py.File(path, "r") as f:
                frames.append({"t": float(f.attrs["time"]), "film_id": f["film/id"][:], "film_x": f["film/position"][:],
                               "film_speed": numpy.linalg.norm(f["film/velocity"][:], axis=1).max(),
                               "bulk_id": set(f["bulk/id"][:].tolist()) if "bulk/id" in f else set()})  # none before the puncture
        found = []
        for before, after in zip(frames, frames[1:]):
            new = after["bulk_id"] - before["bulk_id"] - ids_after_puncture
            pick = numpy.isin(before["film_id"], list(new))
            # The film moves at most about its fastest speed × the frame interval (taken twice).
            drift = 2.0 * before["film_speed"] * (after["t"] - before["t"])
            found += [(after["t"], x, drift) for x in before["film_x"][pick]]
        return found

    def separate_holes(points):
        """Groups of the positions linked at 1.5 film spacings (√(4πR²/N) = 5.1 cm at 1200)."""
        link = 1.5 * numpy.sqrt(4.0 * numpy.pi * 0.5 ** 2 / 1200)
        group = list(range(len(points)))

        def root(i):
            while group[i] != i:
                group[i] = group[group[i]]
                i = group[i]
            return i
        for i in range(len(points)):
            for j in numpy.nonzero(numpy.linalg.norm(points[i + 1:] - points[i], axis=1) < link)[0]:
                group[root(i)] = root(i + 1 + int(j))
        return len({root(i) for i in range(len(points))})

    # Over the whole film: separate holes, exact conservation, the same at 1, 2, 3 ranks and
    # across a restart.
    ref = leg(1, RUPTURE_PERFORATION, "np1")
    n = conservation(ref, "film_to_bulk", "rupture_perforation")
    punctured, ids_after_puncture = puncture_state(ref)
    holes = hole_particles(ref, ids_after_puncture)
    t.check(len(holes) == int(n) - punctured, "rupture_perforation: every later transfer is a hole's particle",
            f"{len(holes)} found in the frames, {int(n) - punctured} transfers after the puncture")
    n_holes = separate_holes(numpy.array([x for _, x, _ in holes])) if holes else 0
    t.check(n_holes >= 4, "rupture_perforation: several separate holes open over the film",
            f"{n_holes} groups of {len(holes)} particles")
    print(f"film -> bulk transfers: {n:.0f} ({punctured} punctured), {len(holes)} in {n_holes} holes")
    only_punctured_leave(RUPTURE_PERFORATION, "rate0", ["-set", "transitions.perforation.rate=0"],
                         "rupture_perforation: with the rate 0 only the punctured particles transfer")
    same_at_ranks(ref, RUPTURE_PERFORATION, "rupture_perforation")
    # Restart at 2 ranks from the 1-rank checkpoint at 0.15 s (holes before and after it): the
    # draws are keyed by (id, step) and the front by the time, both restored.
    checkpoints = sorted(glob.glob(os.path.join(ref, "checkpoints", "checkpoint_*.h5")))
    t.check(len(checkpoints) >= 2, "rupture_perforation: a checkpoint before the end", str(checkpoints))
    if len(checkpoints) >= 2:
        with h5py.File(checkpoints[0], "r") as f:
            bulk_mid = len(f["bulk/id"])
        t.check(punctured < bulk_mid < n, "rupture_perforation: holes open both before and after the restart point",
                f"{punctured} punctured, {bulk_mid} bulk particles at the checkpoint, {n:.0f} at the end")
        outdir = os.path.join(work, "restart")
        rc, out, err, _ = run(2, RUPTURE_PERFORATION + ["-set", f"run.output_dir={outdir}", "-restart", checkpoints[0]],
                              timeout=240)
        t.check(rc == 0 and "restarted from" in out, "rupture_perforation: restart at 2 ranks", out + err)
        t.check(digest(final_checkpoint(outdir)) == digest(final_checkpoint(ref)),
                "rupture_perforation: restarted (1 -> 2 ranks) bitwise equal to the uninterrupted run")
    # No puncture: the first hole opens the closed bubble (its gas model off, the bubble's
    # diagnostics NaN from that frame on), before it the bubble is closed.
    unpunctured = leg(1, RUPTURE_PERFORATION, "no_puncture", ["-set", "transitions.puncture.time=-1"])
    r = rows(unpunctured)
    first = next((k for k, x in enumerate(r) if float(x["transfers_film_to_bulk"]) > 0), None)
    t.check(first is not None and first > 0, "rupture_perforation: holes open without a puncture",
            f"first transfer in row {first}")
    if first:
        t.check(all(x["bubble0_volume_m3"] != "nan" for x in r[:first]) and
                all(x["bubble0_volume_m3"] == "nan" for x in r[first:]),
                "rupture_perforation: the first hole opens the closed bubble",
                str([x["bubble0_volume_m3"] for x in r]))
    # Behind the front: a site lies within v_f (t − t0) of the puncture centre when it nucleates,
    # and its particles within the radius of it.
    front = leg(1, RUPTURE_PERFORATION_FRONT, "front")
    n_front = conservation(front, "film_to_bulk", "rupture_perforation front")
    punctured_front, ids_front = puncture_state(front)
    near = hole_particles(front, ids_front)
    centre = numpy.array([0.5, 0.0, 0.0])
    beyond = [numpy.linalg.norm(x - centre) - (FRONT_SPEED * (t_after - PERFORATION_TIME) + PERFORATION_RADIUS + drift)
              for t_after, x, drift in near]
    t.check(len(near) == int(n_front) - punctured_front and len(near) > 0,
            "rupture_perforation: holes open behind the front", f"{len(near)} hole particles")
    t.check(len(near) > 0 and max(beyond) < 0.0, "rupture_perforation: no hole ahead of the front",
            f"farthest {max(beyond) if near else float('nan'):+.3f} m beyond the front's reach + radius + drift")
    same_at_ranks(front, RUPTURE_PERFORATION_FRONT, "rupture_perforation front", ranks=(2,), prefix="front_")
elif scenario == "dripping":
    ref = leg(1, DRIPPING, "np1")
    n = conservation(ref, "film_to_bulk", "dripping")
    r = rows(ref)
    # ExactAccumulator: the total of film 2m plus bulk m is the same double in every row.
    t.check(len({x["total_mass_kg"] for x in r}) == 1, "dripping: total mass of film + bulk constant in every frame",
            str(sorted({x["total_mass_kg"] for x in r})))
    with h5py.File(final_checkpoint(ref), "r") as f:
        rim = int((f["film/boundary"][:] != 0).sum())
        film, bulk = len(f["film/id"]), len(f["bulk/id"])
        zb = f["bulk/position"][:, 2]
        zf = f["film/position"][:, 2]
    with h5py.File(os.path.join(ref, "frames", "frame_000000.h5"), "r") as f:
        rim0 = int((f["film/boundary"][:] != 0).sum())
    t.check(rim == rim0 and rim > 0, f"dripping: the {rim0} rim particles stay film", f"{rim} at the end")
    # The thickness criterion marks the drained bottom: the bulk particles sit in the lowest tenth
    # of the film's height range, not at the rim.
    t.check(bulk == n and zb.max() < zf.min() + 0.1 * (zf.max() - zf.min()),
            "dripping: the transferred particles come from the film's bottom",
            f"bulk z in [{zb.min():.3f}, {zb.max():.3f}], film z in [{zf.min():.3f}, {zf.max():.3f}]")
    print(f"film -> bulk transfers: {n:.0f} of {film + bulk} particles")
    same_at_ranks(ref, DRIPPING, "dripping", ranks=(2,))
elif scenario == "restart":
    ref = leg(1, MARANGONI, "ref")
    ref_final = final_checkpoint(ref)
    # Stop at step 30, after the first transfers and before the last ones (about steps 20-45).
    outdir = os.path.join(work, "legs")
    rc, out, err, _ = run(1, MARANGONI + ["-set", f"run.output_dir={outdir}", "-set", "run.max_steps=30"], timeout=240)
    t.check(rc == 0, "first leg", out + err)
    mid = os.path.join(outdir, "checkpoints", "checkpoint_000000030.h5")
    t.check(os.path.exists(mid), "checkpoint at step 30 written")
    with h5py.File(mid, "r") as f:
        pending = len(f["bulk/id"])
    with h5py.File(ref_final, "r") as f:
        left = len(f["bulk/id"])
    # The reduced deck starts with 4 drops × 7 = 28 bulk particles.
    t.check(0 < pending < 28 and left < pending, "the first leg stops between transfers",
            f"{pending} bulk particles at step 30, {left} at the end")
    rc, out, err, _ = run(3, MARANGONI + ["-set", f"run.output_dir={outdir}", "-restart", "latest"], timeout=240)
    t.check(rc == 0 and "restarted from" in out, "restart at 3 ranks", out + err)
    final = final_checkpoint(outdir)
    t.check(os.path.basename(final) == os.path.basename(ref_final), "restart ends at the same step", f"{final} {ref_final}")
    t.check(digest(final) == digest(ref_final), "restarted run bitwise equal to the uninterrupted one")
    t.check(rows(outdir)[-1]["transfers_bulk_to_film"] == rows(ref)[-1]["transfers_bulk_to_film"],
            "transfer counter restored")
else:
    sys.exit(f"unknown scenario {scenario}")
t.finish()
