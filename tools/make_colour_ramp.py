#!/usr/bin/python3
"""Render the docs' check of the colour pipeline: a flat disc of film particles whose thickness
grows linearly with radius from 0 at the centre to 1500 nm at the rim (Newton's rings), through the
same frame layout and renderer as simulation output, plus a labelled thickness scale.

Usage (from the repository root):  /usr/bin/python3 tools/make_colour_ramp.py
Writes docs/images/colour_ramp.png and docs/images/colour_scale.png (options: --output-dir, --keep-frame).
"""
import argparse
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import interference_colour  # noqa: E402
import render  # noqa: E402

RIM_NM = 1500.0


def ramp_frame(path, spacing=0.006):
    """Hexagonal lattice in the unit disc, z = 0, normals +z, thickness 1500 nm × radius."""
    rows = np.arange(-1.0, 1.0 + spacing, spacing * np.sqrt(3) / 2)
    points = []
    for k, y in enumerate(rows):
        x = np.arange(-1.0, 1.0 + spacing, spacing) + (0.5 * spacing if k % 2 else 0.0)
        points.append(np.stack([x, np.full_like(x, y)], axis=1))
    xy = np.concatenate(points)
    xy = xy[np.hypot(xy[:, 0], xy[:, 1]) <= 1.0]
    n = len(xy)
    thickness = RIM_NM * np.hypot(xy[:, 0], xy[:, 1])
    with h5py.File(path, "w") as f:
        f.attrs["time"] = 0.0
        g = f.create_group("film")
        g.create_dataset("position", data=np.column_stack([xy, np.zeros(n)]).astype(np.float32))
        g.create_dataset("normal", data=np.tile(np.float32([0, 0, 1]), (n, 1)))
        g.create_dataset("thickness_nm", data=thickness.astype(np.float32))
        g.create_dataset("colour", data=interference_colour.film_colour_rgb(thickness).astype(np.float32))
        g.create_dataset("area", data=np.full(n, np.sqrt(3) / 2 * spacing ** 2, dtype=np.float32))
        g.create_dataset("id", data=np.arange(n, dtype=np.uint64))
    return n


def scale_image(path):
    from matplotlib.figure import Figure
    thickness = np.linspace(0.0, RIM_NM, 1501)
    rgb = interference_colour.film_colour_rgb(thickness)
    fig = Figure(figsize=(8.0, 1.3), dpi=100)
    ax = fig.add_axes([0.03, 0.42, 0.94, 0.5])
    ax.imshow(rgb[None, :, :], aspect="auto", extent=(0, RIM_NM, 0, 1), interpolation="nearest")
    ax.set_yticks([])
    ax.set_xticks(np.arange(0, RIM_NM + 1, 100))
    ax.tick_params(labelsize=7)
    ax.set_xlabel("film thickness d = 2h [nm]   (n_film 1.33, n_out 1, normal incidence, D65 x 9.5)", fontsize=8)
    fig.savefig(path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--output-dir", default=os.path.join(HERE, "..", "docs", "images"))
    p.add_argument("--keep-frame", default=None, help="also keep the synthetic frame file here")
    a = p.parse_args()
    os.makedirs(a.output_dir, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        frame = a.keep_frame or os.path.join(tmp, "colour_ramp.h5")
        n = ramp_frame(frame)
        out = os.path.join(a.output_dir, "colour_ramp.png")
        status = render.main([frame, "-o", out, "--azimuth", "-90", "--elevation", "90", "--target", "0,0,0",
                              "--fov", "30", "--size", "640x640", "--background", "0.5,0.5,0.5"])
        if status:
            sys.exit(status)
    scale_image(os.path.join(a.output_dir, "colour_scale.png"))
    print(f"wrote {os.path.normpath(out)} ({n} particles) and colour_scale.png")


if __name__ == "__main__":
    main()
