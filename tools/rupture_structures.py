#!/usr/bin/env python3
"""Filaments and droplets of a coupled film + bulk run (bubble rupture, docs/validation/rupture.md).

The bulk particles of each frame are clustered by a linking length ℓ (friends of friends; default
1.5 bulk spacings Δx_b, read from the run's deck.resolved.yaml `scene.bulk.spacing`). For a
cluster of N particles:
  - L: its geodesic length, the longest shortest path through the linking graph (edges weighted
    by distance; two Dijkstra sweeps), which follows a curved thread where a principal axis
    measures only the chord;
  - on_path: the fraction of its particles within one linking length of that path's particles.
A **filament** is a cluster with L ≥ 5 Δx_b that follows a curve, on_path ≥ 0.5 (a thread, straight
or curved, ~1; a closed loop 0.5–0.7); a long cluster with on_path < 0.5 is a **sheet** (a patch or
network of threads); every other cluster of ≥ 2 particles is a **droplet**; single particles are
counted apart ("singles").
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


def structures(x, link, spacing):
    """One dict per cluster of x: n, length L (geodesic), on_path (fraction of the members within
    one linking length of the geodesic path), width (mean distance of the members from the
    path's nodes), pca_ratio, kind."""
    from scipy.spatial import cKDTree

    if len(x) == 0:
        return []
    labels, graph, _ = clusters(x, link)
    out = []
    for lab in np.unique(labels):
        members = np.flatnonzero(labels == lab)
        n = len(members)
        if n == 1:
            out.append(dict(n=1, length=0.0, on_path=1.0, width=0.0, pca_ratio=1.0, kind="single"))
            continue
        p = x[members]
        c = p - p.mean(axis=0)
        w = np.linalg.eigvalsh(c.T @ c / n)
        pca_ratio = float(np.sqrt(w[-1] / max(w[-2], 1e-30)))
        length, path = geodesic_path(graph[members][:, members])
        dist, _ = cKDTree(p[path]).query(p)
        on_path = float(np.mean(dist <= link))
        width = float(np.mean(dist))
        # A filament follows a curve: long (L >= 5 Δx_b) and at least half of its particles
        # within one linking length of its longest path (a straight or curved thread ~1, a closed
        # loop ~0.5–0.7; a sheet or a compact drop of that length much less). Long clusters that
        # fail the curve test are networks or sheets; short ones are droplets.
        if length >= 5.0 * spacing:
            kind = "filament" if on_path >= 0.5 else "sheet"
        else:
            kind = "droplet"
        out.append(dict(n=n, length=length, on_path=on_path, width=width, pca_ratio=pca_ratio, kind=kind))
    return out


def load(path):
    with h5py.File(path, "r") as f:
        t = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
        xf = f["film"]["position"][()] if "film" in f and "position" in f["film"] else np.zeros((0, 3))
        xb = f["bulk"]["position"][()] if "bulk" in f and "position" in f["bulk"] else np.zeros((0, 3))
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
    print(f"# link {link*1e3:.1f} mm ({args.link} x bulk spacing {spacing*1e3:.1f} mm); filament: L >= {5*spacing*1e3:.0f} mm, on_path >= 0.5")
    print("# t[s]  film  bulk  filaments  droplets  singles  in_filaments  longest_filament[m]  largest_droplet  sheets(particles)  detached_film")
    for path in frames:
        t, xf, xb = load(path)
        s = structures(xb, link, spacing)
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
                   in_sheets=sum(c["n"] for c in sheets), detached=detached)
        rows.append(row)
        print(f"{t:6.3f} {row['film']:6d} {row['bulk']:6d} {row['filaments']:5d} {row['droplets']:5d} {single:5d} "
              f"{row['in_filaments']:6d} {row['longest']:8.3f} {row['largest_droplet']:5d} {row['sheets']:3d}({row['in_sheets']:5d}) {detached:5d}")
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
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(t, [r["filaments"] for r in rows], "o-", label="filaments")
        ax.plot(t, [r["droplets"] for r in rows], "s-", label="droplets (≥ 2 particles)")
        ax.plot(t, [r["singles"] for r in rows], "^-", label="single bulk particles")
        ax.plot(t, [r["sheets"] for r in rows], "d-", label="sheets / networks")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("count")
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)


if __name__ == "__main__":
    main()
