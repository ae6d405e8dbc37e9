#!/usr/bin/python3
"""Write the ParaView colour-map preset tools/paraview/thickness_interference.json: film thickness
in nm (the frame field thickness_nm = 2h) to its interference colour.

Usage (from the repository root):  /usr/bin/python3 tools/make_paraview_colormap.py
Options: --max-nm 1500 --step-nm 1 --exposure 9.5 --clipping colorpy --n-film 1.33 --n-out 1.0
         --incidence-angle 0 --output FILE

The colours come from tools/interference_colour.py, the numpy twin of src/io/interference_colour.cpp
(tests/colour/test_colour_tools.py checks they agree). ParaView interpolates linearly in RGB between
points; the points are 1 nm apart, refined where needed so that this interpolation stays within half
an 8-bit count of the pipeline.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import interference_colour  # noqa: E402


TOLERANCE = 0.5 / 255  # half an 8-bit count
SMALLEST_STEP_NM = 1.0 / 64


def adaptive_points(max_nm, step_nm, settings):
    """Thicknesses and colours such that linear interpolation between them (what ParaView does)
    stays within TOLERANCE of the pipeline. Starts from a uniform grid and halves each interval whose
    interpolation misses at any of 8 interior test points. Refinement is needed where a channel
    reaches 0 or 1 (the clip and the sRGB curve have kinks there; 1 nm would err by up to 6 counts)."""
    nodes = np.arange(0.0, max_nm + 0.5 * step_nm, step_nm)
    nodes[-1] = max_nm
    fractions = (np.arange(8) + 0.5) / 8
    while True:
        colours = interference_colour.film_colour_rgb(nodes, **settings)
        a, b = nodes[:-1], nodes[1:]
        probes = a[:, None] + (b - a)[:, None] * fractions[None, :]
        exact = interference_colour.film_colour_rgb(probes.ravel(), **settings).reshape(len(a), 8, 3)
        linear = colours[:-1, None, :] + fractions[None, :, None] * (colours[1:] - colours[:-1])[:, None, :]
        error = np.abs(exact - linear).max(axis=(1, 2))
        split = (error > TOLERANCE) & ((b - a) > SMALLEST_STEP_NM)
        if not split.any():
            return nodes, colours
        nodes = np.sort(np.concatenate([nodes, 0.5 * (a[split] + b[split])]))


def preset(max_nm=1500.0, step_nm=1.0, **settings):
    s = dict(interference_colour.DEFAULTS, **settings)
    thickness, rgb = adaptive_points(max_nm, step_nm, s)
    points = []
    for d, (r, g, b) in zip(thickness, rgb):
        points += [float(d), round(float(r), 6), round(float(g), 6), round(float(b), 6)]
    name = (f"tfsph thin-film interference 0-{max_nm:g} nm (D65 x {s['exposure']:g}, "
            f"n_film {s['n_film']:g}, n_out {s['n_out']:g}, {s['incidence_angle']:g} deg, {s['clipping']})")
    return [{
        "Name": name,
        "Creator": "tfsph tools/make_paraview_colormap.py",
        "ColorSpace": "RGB",
        "NanColor": [1.0, 0.0, 1.0],
        "RGBPoints": points,
    }]


def to_json(data):
    """The standard preset JSON, one RGB point (x, r, g, b) per line so diffs stay readable."""
    entry = data[0]
    lines = ["[", "  {"]
    for key in ("Name", "Creator", "ColorSpace", "NanColor"):
        lines.append(f"    {json.dumps(key)}: {json.dumps(entry[key])},")
    lines.append('    "RGBPoints": [')
    p = entry["RGBPoints"]
    rows = [", ".join(json.dumps(v) for v in p[i:i + 4]) for i in range(0, len(p), 4)]
    lines.append(",\n".join("      " + row for row in rows))
    lines += ["    ]", "  }", "]"]
    return "\n".join(lines) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--max-nm", type=float, default=1500.0)
    p.add_argument("--step-nm", type=float, default=1.0)
    p.add_argument("--exposure", type=float, default=9.5)
    p.add_argument("--clipping", choices=["colorpy", "clamp"], default="colorpy")
    p.add_argument("--n-film", type=float, default=1.33)
    p.add_argument("--n-out", type=float, default=1.0)
    p.add_argument("--incidence-angle", type=float, default=0.0)
    p.add_argument("--output", default=os.path.join(here, "paraview", "thickness_interference.json"))
    a = p.parse_args()
    if not (a.step_nm > 0 and a.max_nm >= a.step_nm):
        p.error("need --step-nm > 0 and --max-nm >= --step-nm")
    try:
        data = preset(a.max_nm, a.step_nm, exposure=a.exposure, clipping=a.clipping, n_film=a.n_film,
                      n_out=a.n_out, incidence_angle=a.incidence_angle)
    except ValueError as e:
        p.error(str(e))
    os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
    with open(a.output, "w", encoding="ascii") as f:
        f.write(to_json(data))
    print(f"wrote {os.path.normpath(a.output)} ({len(data[0]['RGBPoints']) // 4} points)")


if __name__ == "__main__":
    main()
