"""tools/rupture_structures.py on synthetic clusters (spacing Δx_b = 1, linking 1.5 Δx_b): a
straight thread, a curved thread (a half circle) and a 3-wide ribbon are filaments; a cube, a
filled ball, a flat 6 × 6 sheet and a hollow shell are not (long: "sheet"; short: "droplet");
a lone particle is a single. strands() finds the threads also inside networks (a Y, a '#' web) and
none in blobs, sheets or shells. local_shapes() calls a thread linear, flat sheets, a bilayer and a
4-wide ribbon planar, a three-layer slab, a cube and a ball volumetric, and a compacted rope
(3 × 3 at 0.63 Δx_b, as threads held by cohesion alone pack) linear. Prints each shape's length, slenderness and spread, so a change of
the thresholds shows its margin.

    /usr/bin/python3 tests/transitions/test_rupture_structures.py
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import rupture_structures as rs  # noqa: E402

rng = np.random.default_rng(5)


def jitter(x, a=0.05):
    """A small random offset: real clusters are not lattices, and ties in the graph are broken."""
    return x + rng.uniform(-a, a, x.shape)


def grid(nx, ny, nz):
    return np.array([[i, j, k] for i in range(nx) for j in range(ny) for k in range(nz)], float)


def shell(radius, n):
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    r = np.sqrt(1 - z * z)
    phi = np.pi * (3 - np.sqrt(5)) * k
    return radius * np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


arc = np.linspace(0, np.pi, 25)
ball = grid(7, 7, 7) - 3.0
ball = ball[np.linalg.norm(ball, axis=1) <= 3.0]
cases = {
    # shape: (points, expected kind)
    "thread (20 particles)": (jitter(grid(20, 1, 1)), "filament"),
    "curved thread (half circle, radius 8)": (jitter(np.column_stack([8 * np.cos(arc), 8 * np.sin(arc), 0 * arc])), "filament"),
    "ribbon 3 x 20": (jitter(grid(20, 3, 1)), "filament"),
    "cube 5 x 5 x 5": (jitter(grid(5, 5, 5)), "sheet"),
    "ball, radius 3": (jitter(ball), "sheet"),
    "flat sheet 6 x 6": (jitter(grid(6, 6, 1)), "sheet"),
    # three 12-particle threads from one point: slender (n Δx/L ≈ 1.5) but the third arm is far
    # from the longest path (two arms): the spread test's case, a network
    "Y network of three threads": (jitter(np.vstack([np.outer(np.arange(1, 13), [np.cos(a), np.sin(a), 0.0])
                                                    for a in (0.0, 2.1, 4.2)] + [np.zeros((1, 3))])), "sheet"),
    "hollow shell, radius 3 (113 particles at spacing ~1)": (jitter(shell(3.0, 113)), "sheet"),
    "small drop 2 x 2 x 2": (jitter(grid(2, 2, 2)), "droplet"),
}
failures = 0
for name, (x, expected) in cases.items():
    found = rs.structures(x, 1.5, 1.0)
    ok = len(found) == 1 and found[0]["kind"] == expected
    s = found[0]
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {len(found)} cluster(s), n {s['n']}, L {s['length']:.2f}, "
          f"n dx/L {s['slenderness']:.2f}, spread {s['spread']:.2f} -> {s['kind']} (expected {expected})")
    failures += not ok
# Strands: the thread-like parts, also inside a network. The Y's three arms count one by one
# (its junction drops out); a '#' web of four 30-particle threads crossing 10 Δx_b apart gives
# the 8 end pieces beyond the junctions (a junction takes ~3 Δx_b out of each thread it crosses,
# so the 4 middle pieces keep ~4 particles, L ≈ 3 < 5 Δx_b, and do not count); blobs, sheets,
# shells and a 4-wide ribbon (a band, not a thread: ratio 0.33–0.44 > 0.29) have none.
web = np.vstack([np.column_stack([np.arange(30.0), np.full(30, y), np.zeros(30)]) for y in (10.0, 20.0)] +
                [np.column_stack([np.full(30, x), np.arange(30.0), np.zeros(30)]) for x in (10.0, 20.0)])
web = np.unique(np.round(web, 6), axis=0)
strand_cases = {
    "thread (20 particles)": (cases["thread (20 particles)"][0], 1),
    "ribbon 3 x 20": (cases["ribbon 3 x 20"][0], 1),
    "Y network of three threads": (cases["Y network of three threads"][0], 3),
    "# web of four threads": (jitter(web), 8),
    "ribbon 4 x 20": (jitter(grid(20, 4, 1)), 0),
    "cube 5 x 5 x 5": (cases["cube 5 x 5 x 5"][0], 0),
    "ball, radius 3": (cases["ball, radius 3"][0], 0),
    "flat sheet 6 x 6": (cases["flat sheet 6 x 6"][0], 0),
    "hollow shell, radius 3 (113 particles at spacing ~1)": (cases["hollow shell, radius 3 (113 particles at spacing ~1)"][0], 0),
}
for name, (x, expected) in strand_cases.items():
    found = rs.strands(x, 1.5, 1.0)
    ok = len(found) == expected
    print(f"{'ok  ' if ok else 'FAIL'} strands of {name}: {len(found)} (expected {expected}); "
          f"n {[c['n'] for c in found]}, L {[round(c['length'], 1) for c in found]}")
    failures += not ok
# Local shapes: the share of the expected class (measured shares in the message). A sheet's edge
# row can pass the linear test (a half-disc neighbourhood has ratio 0.28 on the continuum): 8% of
# a 12 x 12 sheet, 19% of a 4-wide ribbon, so "linear" overstates threads where sheets have edges.
shape_cases = {
    "thread (20 particles)": (cases["thread (20 particles)"][0], "linear", 1.0),
    "flat sheet 6 x 6": (cases["flat sheet 6 x 6"][0], "planar", 0.9),
    "flat sheet 12 x 12": (jitter(grid(12, 12, 1)), "planar", 0.9),
    "ribbon 4 x 20": (jitter(grid(20, 4, 1)), "planar", 0.75),
    "bilayer 12 x 12 x 2": (jitter(grid(12, 12, 2)), "planar", 0.6),  # its edge rows (29%) count as 3D
    "slab 12 x 12 x 3": (jitter(grid(12, 12, 3)), "volumetric", 0.9),
    "cube 5 x 5 x 5": (cases["cube 5 x 5 x 5"][0], "volumetric", 0.9),
    "ball, radius 3": (cases["ball, radius 3"][0], "volumetric", 0.9),
    "rope 3 x 3 x 30 at 0.63": (jitter(0.63 * grid(30, 3, 3), 0.03), "linear", 0.9),
}
for name, (x, expected, share) in shape_cases.items():
    found = rs.local_shapes(x, 1.5, 1.0)
    ok = found[expected] >= share
    print(f"{'ok  ' if ok else 'FAIL'} local shapes of {name}: " + ", ".join(f"{k} {v:.2f}" for k, v in found.items()) +
          f" (expected {expected} >= {share})")
    failures += not ok
# Several shapes at once, far apart: one cluster each, and the labels of classify() match.
parts = [cases["thread (20 particles)"][0], cases["cube 5 x 5 x 5"][0] + [0, 50, 0], np.array([[0.0, -40, 0]])]
labels, found = rs.classify(np.vstack(parts), 1.5, 1.0)
kinds = sorted(s["kind"] for s in found)
ok = kinds == ["filament", "sheet", "single"] and len(np.unique(labels)) == 3
print(f"{'ok  ' if ok else 'FAIL'} three shapes together: {kinds}")
failures += not ok
sys.exit(1 if failures else 0)
