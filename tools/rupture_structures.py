#!/usr/bin/env python3
"""Filaments and droplets of a coupled film + bulk run (bubble rupture, docs/validation/rupture.md).

The bulk particles of each frame are clustered by a linking length ℓ (friends of friends; default
1.5 bulk spacings Δx_b, read from the run's deck.resolved.yaml `scene.bulk.spacing`). For a
cluster of N particles:
  - L: its geodesic length, the longest shortest path through the linking graph (edges weighted
    by distance; two Dijkstra sweeps), which follows a curved thread where a principal axis
    measures only the chord;
  - slenderness N Δx_b / L: particles per length (a thread one particle wide at spacing Δx_b has
    ~1, a ribbon k wide ~k; a square k × k sheet ~k/√2, a compact blob or a shell much more);
  - spread: the 90th percentile of the members' distances from that path (the polyline), in Δx_b
    (a thread ~0, a 3-wide ribbon ≤ 2; a branch off the path, a closed ring or a patch across the
    path more).
Strands (strands()): the threads also inside networks, found particle by particle (a local
principal-axis test; see STRAND_MAX_RATIO), so a web's branches count one by one.
Local shapes (local_shapes()): the share of the bulk whose neighbourhood is linear (a thread up
to about 2 Δx_b thick), planar (a sheet one or two particles thick) or volumetric (a drop, a
thicker rope or slab), by the same local test within each cluster; unlike classify() it does not
depend on how the clusters link into networks, nor on how densely a thread packs its particles.
A **filament** is a cluster with L ≥ 5 Δx_b, slenderness ≤ 4 and spread ≤ 2.5 Δx_b: long, at most a
few particles thick, and following its path (straight or curved). A long cluster that fails
either test is a **sheet** (a patch, a blob, a shell or a connected network); every other cluster
of ≥ 2 particles is a **droplet**; single particles are counted apart ("singles").
tests/transitions/test_rupture_structures.py checks the classes on synthetic shapes (a thread, a
curved thread, a 3-wide ribbon: filaments; a cube, a ball, a flat 6 × 6 sheet, a hollow shell, a
Y of three threads: not). A closed ring fails the spread test and counts as a sheet.
With --film the film is clustered too (linking 1.5 film spacings): pieces other than the largest
are "detached film".

  /usr/bin/python3 tools/rupture_structures.py OUT [--link 1.5] [--every 5] [--csv out.csv] [--plot p.png]
"""
import argparse
import glob
import os
import re

import h5py
import numpy as np


def deck_value(out, key, default=None):
    """A scalar from OUT/deck.resolved.yaml by its dotted key (the resolved deck is nested YAML)."""
    path = os.path.join(out, "deck.resolved.yaml")
    if not os.path.exists(path):
        return default
    stack = []
    for line in open(path):
        s = line.split("#", 1)[0].rstrip()
        if not s.strip():
            continue
        indent = len(s) - len(s.lstrip())
        m = re.match(r"\s*([A-Za-z0-9_]+):\s*(.*)$", s)
        if not m:
            continue
        while stack and stack[-1][0] >= indent:
            stack.pop()
        stack.append((indent, m.group(1)))
        if ".".join(k for _, k in stack) == key and m.group(2):
            try:
                return float(m.group(2))
            except ValueError:
                return m.group(2)
    return default


def clusters(x, link):
    """Friends-of-friends labels at linking length `link` and the sparse distance graph."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    tree = cKDTree(x)
    pairs = tree.query_pairs(link, output_type="ndarray")
    d = np.linalg.norm(x[pairs[:, 0]] - x[pairs[:, 1]], axis=1) if len(pairs) else np.zeros(0)
    # +1e-12: a zero distance (coincident particles) must still be an edge of the sparse graph
    graph = coo_matrix((d + 1e-12, (pairs[:, 0], pairs[:, 1])), shape=(len(x), len(x))).tocsr() if len(pairs) else \
        coo_matrix((len(x), len(x))).tocsr()
    _, labels = connected_components(graph, directed=False)
    return labels, graph, tree


def geodesic_path(graph):
    """The longest shortest path of a connected graph (two Dijkstra sweeps: from node 0 to the
    farthest node a, then from a to its farthest b): its length and the nodes on it."""
    from scipy.sparse.csgraph import dijkstra

    d0 = dijkstra(graph, directed=False, indices=0)
    a = int(np.argmax(np.where(np.isfinite(d0), d0, -1)))
    d1, pred = dijkstra(graph, directed=False, indices=a, return_predecessors=True)
    b = int(np.argmax(np.where(np.isfinite(d1), d1, -1)))
    path = [b]
    while path[-1] != a:
        path.append(int(pred[path[-1]]))
    return float(d1[b]), np.array(path)


def path_distances(p, path_points):
    """Distance of each point of p from the polyline through path_points (segments, or the one
    point of a one-node path)."""
    if len(path_points) == 1:
        return np.linalg.norm(p - path_points[0], axis=1)
    a, b = path_points[:-1], path_points[1:]
    ab = b - a
    best = np.full(len(p), np.inf)
    for k in range(len(a)):  # paths are short (tens of nodes): a loop over segments is cheap
        denom = max(float(ab[k] @ ab[k]), 1e-300)
        s = np.clip((p - a[k]) @ ab[k] / denom, 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(p - (a[k] + s[:, None] * ab[k]), axis=1))
    return best


# Filament thresholds (module constants, so the test and the docs use the same numbers).
MIN_LENGTH = 5.0       # L ≥ 5 Δx_b
MAX_SLENDERNESS = 4.0  # N Δx_b / L ≤ 4
MAX_SPREAD = 2.5       # 90th percentile distance from the path ≤ 2.5 Δx_b (a 3-wide ribbon 2, a 4-wide 3)


def classify(x, link, spacing, clustering=None):
    """(labels, one dict per cluster in label order): n, length L (geodesic), slenderness
    n Δx_b / L, spread (90th-percentile distance from the path, in Δx_b), on_path (fraction
    within one linking length of the path), pca_ratio, kind."""
    if len(x) == 0:
        return np.zeros(0, dtype=int), []
    labels, graph, _ = clustering if clustering is not None else clusters(x, link)
    out = []
    for lab in np.unique(labels):
        members = np.flatnonzero(labels == lab)
        n = len(members)
        if n == 1:
            out.append(dict(n=1, length=0.0, slenderness=0.0, spread=0.0, on_path=1.0, pca_ratio=1.0, kind="single"))
            continue
        p = x[members]
        c = p - p.mean(axis=0)
        w = np.linalg.eigvalsh(c.T @ c / n)
        pca_ratio = float(np.sqrt(w[-1] / max(w[-2], 1e-30)))
        length, path = geodesic_path(graph[members][:, members])
        dist = path_distances(p, p[path[::-1]])
        on_path = float(np.mean(dist <= link))
        spread = float(np.percentile(dist, 90)) / spacing
        slenderness = n * spacing / max(length, 1e-300)
        # A filament: long, a few particles thick (particles per length) and close to its path
        # (the spread catches a flat patch or a fold across the path that the count alone might pass).
        if length >= MIN_LENGTH * spacing:
            kind = "filament" if slenderness <= MAX_SLENDERNESS and spread <= MAX_SPREAD else "sheet"
        else:
            kind = "droplet"
        out.append(dict(n=n, length=length, slenderness=slenderness, spread=spread, on_path=on_path,
                        pca_ratio=pca_ratio, kind=kind))
    return labels, out


# Strand thresholds: a particle is thread-like when its same-cluster neighbours within
# STRAND_RADIUS Δx_b lie along a line (the second principal variance ≤ STRAND_MAX_RATIO × the
# first). On lattices of spacing 1 at radius 3: a thread 0, a 2-wide ribbon 0.08, a 2 × 2 rope
# 0.10, a 3-wide ribbon 0.21–0.25, a 3 × 2 rope 0.26–0.28, a 4-wide ribbon 0.33–0.44, a flat
# sheet 0.33–1; 0.29 lies between the 3-wide and the 4-wide. A 3 × 3 rope (0.28–0.30) straddles
# it, and 3-wide shapes sit close to it: on jittered lattices (±0.05 Δx) a 3 × 2 rope keeps only a
# few to a quarter of its particles as thread-like and may split, a 3-wide ribbon loses 25–30%. So
# the strand count is a lower bound for threads 3 particles wide, and exact for thinner ones. A
# network's junctions fail (three directions). The strands are the connected thread-like parts of
# L ≥ MIN_LENGTH Δx_b.
STRAND_RADIUS = 3.0
STRAND_MAX_RATIO = 0.29


def local_variances(x, labels, tree, radius):
    """Per particle, the principal variances (ascending) of its same-cluster neighbours within
    radius; NaN for fewer than 3 such neighbours (itself included)."""
    out = np.full((len(x), 3), np.nan)
    for i, near in enumerate(tree.query_ball_point(x, radius)):
        near = [j for j in near if labels[j] == labels[i]]
        if len(near) < 3:
            continue
        c = x[near] - x[near].mean(axis=0)
        out[i] = np.linalg.eigvalsh(c.T @ c / len(near))
    return out


def strands(x, link, spacing, clustering=None, variances=None):
    """The threads of x including those inside networks: one dict (n, length, slenderness) per
    strand. A network of threads (a web) is one cluster that classify() calls a sheet; here its
    junction particles drop out and its branches count one by one. clustering: clusters(x, link),
    variances: local_variances(...) at STRAND_RADIUS Δx_b, when the caller has them already."""
    if len(x) == 0:
        return []
    from scipy.sparse.csgraph import connected_components

    labels, graph, tree = clustering if clustering is not None else clusters(x, link)
    w = variances if variances is not None else local_variances(x, labels, tree, STRAND_RADIUS * spacing)
    with np.errstate(invalid="ignore"):
        threadlike = w[:, 1] <= STRAND_MAX_RATIO * w[:, 2]
    idx = np.flatnonzero(threadlike)
    if len(idx) == 0:
        return []
    sub = graph[idx][:, idx]
    _, sub_labels = connected_components(sub, directed=False)
    out = []
    for lab in np.unique(sub_labels):
        members = np.flatnonzero(sub_labels == lab)
        if len(members) < 2:
            continue
        length, _ = geodesic_path(sub[members][:, members])
        if length >= MIN_LENGTH * spacing:
            out.append(dict(n=len(members), length=length, slenderness=len(members) * spacing / length))
    return out


# Local shape of each particle's neighbourhood (STRAND_RADIUS Δx_b, same cluster), from its
# principal variances w0 <= w1 <= w2: "linear" by the strand test (w1 <= STRAND_MAX_RATIO w2),
# else "planar" when w0 <= PLANAR_MAX_RATIO w1 (at spacing 1 and radius 3: a monolayer ~0, a
# bilayer 0.12–0.18 inside and 0.32–0.39 at its edges, a three-layer slab 0.33–0.9, a ball 0.4–0.8;
# 0.25 lies between the inside of two and of three layers), else
# "volumetric"; "sparse" below 3 neighbours. A sheet's edge row can pass the linear test (a
# half-disc has ratio 0.28): 8% of a 12 × 12 sheet, 19% of a 4-wide ribbon count as linear; a
# 3 × 3 rope at spacing 1 straddles the linear test (STRAND_MAX_RATIO); the edge rows of a bilayer
# count as volumetric (29% of a 12 × 12 × 2 bilayer).
PLANAR_MAX_RATIO = 0.25


def local_shapes(x, link, spacing, clustering=None, variances=None):
    """Fractions of the particles of x whose neighbourhood is linear, planar, volumetric, sparse
    (clustering and variances as for strands())."""
    if len(x) == 0:
        return dict(linear=0.0, planar=0.0, volumetric=0.0, sparse=0.0)
    labels, _, tree = clustering if clustering is not None else clusters(x, link)
    w = variances if variances is not None else local_variances(x, labels, tree, STRAND_RADIUS * spacing)
    sparse = np.isnan(w[:, 0])
    with np.errstate(invalid="ignore"):
        linear = ~sparse & (w[:, 1] <= STRAND_MAX_RATIO * w[:, 2])
        planar = ~sparse & ~linear & (w[:, 0] <= PLANAR_MAX_RATIO * w[:, 1])
    volumetric = ~sparse & ~linear & ~planar
    return dict(linear=float(linear.mean()), planar=float(planar.mean()), volumetric=float(volumetric.mean()),
                sparse=float(sparse.mean()))


def structures(x, link, spacing):
    """One dict per cluster of x (see classify)."""
    return classify(x, link, spacing)[1]


def load(path):
    """Time and film and bulk positions, each in id order: the frames list particles rank by rank,
    and the geodesic search starts from the first particle, so an order by rank would make the
    counts depend (slightly) on the rank count."""
    def positions(f, species):
        if species not in f or "position" not in f[species]:
            return np.zeros((0, 3))
        x = f[species]["position"][()]
        return x[np.argsort(f[species]["id"][()], kind="stable")] if "id" in f[species] else x

    with h5py.File(path, "r") as f:
        t = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
        xf, xb = positions(f, "film"), positions(f, "bulk")
    return t, xf, xb


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--link", type=float, default=1.5, help="linking length in bulk spacings")
    ap.add_argument("--spacing", type=float, default=0.0, help="bulk spacing [m]; 0: from the resolved deck")
    ap.add_argument("--every", type=int, default=5, help="analyse every n-th frame")
    ap.add_argument("--film", action="store_true", help="also count detached film pieces")
    ap.add_argument("--csv", default="")
    ap.add_argument("--plot", default="")
    args = ap.parse_args()
    spacing = args.spacing or deck_value(args.out, "scene.bulk.spacing", 0.0)
    if not spacing:
        raise SystemExit("no bulk spacing: pass --spacing")
    link = args.link * spacing
    n_film = deck_value(args.out, "scene.film_particles", 0.0)
    radius = deck_value(args.out, "scene.radius", 0.0)
    film_spacing = np.sqrt(4 * np.pi * radius**2 / n_film) if n_film and radius else 0.0
    frames = sorted(glob.glob(os.path.join(args.out, "frames", "frame_*.h5")))
    frames = frames[:: args.every] + ([frames[-1]] if (len(frames) - 1) % args.every else [])
    rows = []
    print(f"# link {link*1e3:.1f} mm ({args.link} x bulk spacing {spacing*1e3:.1f} mm); filament: L >= {MIN_LENGTH*spacing*1e3:.0f} mm, "
          f"n dx_b / L <= {MAX_SLENDERNESS}, p90 distance from the path <= {MAX_SPREAD} dx_b")
    print("# t[s]  film  bulk  filaments  droplets  singles  in_filaments  longest_filament[m]  largest_droplet  sheets(particles)  detached_film  strands  in_strands  strand_width(n_dx/L)  local_linear  local_planar  local_volumetric")
    for path in frames:
        t, xf, xb = load(path)
        clustering = clusters(xb, link) if len(xb) else None
        s = classify(xb, link, spacing, clustering)[1]
        variances = local_variances(xb, clustering[0], clustering[2], STRAND_RADIUS * spacing) if clustering else None
        st = strands(xb, link, spacing, clustering, variances)
        shape = local_shapes(xb, link, spacing, clustering, variances)
        fil = [c for c in s if c["kind"] == "filament"]
        sheets = [c for c in s if c["kind"] == "sheet"]
        drop = [c for c in s if c["kind"] == "droplet"]
        single = sum(1 for c in s if c["kind"] == "single")
        detached = -1
        if args.film and film_spacing and len(xf):
            labels = clusters(xf, 1.5 * film_spacing)[0]
            _, counts = np.unique(labels, return_counts=True)
            detached = int(len(counts) - 1)
        row = dict(t=t, film=len(xf), bulk=len(xb), filaments=len(fil), droplets=len(drop), singles=single,
                   in_filaments=sum(c["n"] for c in fil), longest=max([c["length"] for c in fil], default=0.0),
                   largest_droplet=max([c["n"] for c in drop], default=0), sheets=len(sheets),
                   in_sheets=sum(c["n"] for c in sheets), strands=len(st), in_strands=sum(c["n"] for c in st),
                   strand_width=float(np.median([c["slenderness"] for c in st])) if st else 0.0, detached=detached,
                   local_linear=shape["linear"], local_planar=shape["planar"], local_volumetric=shape["volumetric"])
        rows.append(row)
        print(f"{t:6.3f} {row['film']:6d} {row['bulk']:6d} {row['filaments']:5d} {row['droplets']:5d} {single:5d} "
              f"{row['in_filaments']:6d} {row['longest']:8.3f} {row['largest_droplet']:5d} {row['sheets']:3d}({row['in_sheets']:5d}) {detached:5d} {row['strands']:5d} {row['in_strands']:6d} {row['strand_width']:5.2f}  "
              f"{row['local_linear']:5.2f} {row['local_planar']:5.2f} {row['local_volumetric']:5.2f}")
    if args.csv:
        with open(args.csv, "w") as f:
            f.write(",".join(rows[0].keys()) + "\n")
            for r in rows:
                f.write(",".join(str(v) for v in r.values()) + "\n")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        t = [r["t"] for r in rows]
        fig, ax = plt.subplots(figsize=(8, 3.5))
        ax.plot(t, [r["filaments"] for r in rows], "o-", label="filaments")
        ax.plot(t, [r["droplets"] for r in rows], "s-", label="droplets (≥ 2 particles)")
        ax.plot(t, [r["singles"] for r in rows], "^-", label="single bulk particles")
        ax.plot(t, [r["sheets"] for r in rows], "d-", label="long non-threads (clumps, sheets, networks)")
        ax.plot(t, [r["strands"] for r in rows], "v-", label="strands (threads, also inside networks)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("count")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)


if __name__ == "__main__":
    main()
