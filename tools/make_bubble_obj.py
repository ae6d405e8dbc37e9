#!/usr/bin/python3
"""Write a small irregular closed bubble mesh: an icosphere with smooth low-order bumps.

The paper's irregular bubble (Fig. 4, lower) ships without its mesh, so this makes a stand-in:
r(n) = R (1 + sum of low-order polynomial bumps in the unit direction n), star-shaped and smooth,
counter-clockwise triangles seen from outside (outward normals).

    /usr/bin/python3 tools/make_bubble_obj.py [--radius 1.0] [--subdivisions 4] [--out input/meshes/irregular_bubble.obj]

Subdivision 4 gives 2562 vertices and 5120 triangles.
"""
import argparse
import sys

import os

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def icosphere(subdivisions):
    t = (1.0 + 5.0 ** 0.5) / 2.0
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    vertices = [np.array(v, dtype=float) / np.linalg.norm(v) for v in vertices]
    for _ in range(subdivisions):
        midpoint = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                m = vertices[a] + vertices[b]
                vertices.append(m / np.linalg.norm(m))
                midpoint[key] = len(vertices) - 1
            return midpoint[key]

        refined = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    return np.array(vertices), np.array(faces)


def bump_radius(n):
    """Relative radius 1 + bumps for unit directions n (rows): degrees 2 to 4, amplitude < 0.25."""
    x, y, z = n[:, 0], n[:, 1], n[:, 2]
    return (1.0 + 0.10 * (1.5 * z * z - 0.5) + 0.08 * x * y + 0.07 * (x ** 3 - 3.0 * x * y * y)
            + 0.05 * (35.0 * z ** 4 - 30.0 * z * z + 3.0) / 8.0 + 0.06 * x * z)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--radius", type=float, default=1.0, help="mean radius R [m]")
    parser.add_argument("--subdivisions", type=int, default=4, help="icosphere subdivisions (4: 5120 triangles)")
    parser.add_argument("--out", default=os.path.join(ROOT, "input", "meshes", "irregular_bubble.obj"))
    args = parser.parse_args()
    if not (args.radius > 0) or not (0 <= args.subdivisions <= 7):
        sys.exit("make_bubble_obj: need radius > 0 and 0 <= subdivisions <= 7")
    directions, faces = icosphere(args.subdivisions)
    radius = bump_radius(directions)
    assert radius.min() > 0.5, "bumps must keep the surface star-shaped"
    vertices = args.radius * radius[:, None] * directions
    # Orient every triangle outward: its normal must point away from the origin (star-shaped).
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    outward = np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) > 0
    faces[~outward] = faces[~outward][:, ::-1]
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
    with open(args.out, "w") as out:
        out.write("# irregular bubble: icosphere (%d subdivisions) with smooth bumps, R = %.17g m\n"
                  % (args.subdivisions, args.radius))
        out.write("# written by tools/make_bubble_obj.py; %d vertices, %d triangles, area %.9g m^2, volume %.9g m^3\n"
                  % (len(vertices), len(faces), area, volume))
        for v in vertices:
            out.write("v %.17g %.17g %.17g\n" % tuple(v))
        for f in faces:
            out.write("f %d %d %d\n" % tuple(f + 1))
    print("%s: %d vertices, %d triangles, area %.6g m^2, volume %.6g m^3"
          % (args.out, len(vertices), len(faces), area, volume))


if __name__ == "__main__":
    main()
