#!/usr/bin/python3
"""Tests of the Python colour tools against the C++ pipeline.

Usage: /usr/bin/python3 tests/colour/test_colour_tools.py PATH/TO/colour_dump
(ctest: colour_tools_py). colour_dump prints the C++ colours (film_colour_rgb, film_reflectance_xyz)
as CSV.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import interference_colour  # noqa: E402
import make_paraview_colormap  # noqa: E402

COLOUR_DUMP = None
PRESET = os.path.join(ROOT, "tools", "paraview", "thickness_interference.json")


def read(path):
    with open(path, encoding="ascii") as f:
        return f.read()


def cpp_colours(start, stop, step, **settings):
    args = [COLOUR_DUMP, repr(start), repr(stop), repr(step)] + [f"{k}={v}" for k, v in settings.items()]
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    table = np.loadtxt(out.splitlines()[1:], delimiter=",", ndmin=2)
    return table[:, 0], table[:, 1:4], table[:, 4:7]


class NumpyPipelineAgreesWithCpp(unittest.TestCase):
    SETTINGS = [
        {},
        {"clipping": "clamp", "incidence_angle": 40.0},
        {"n_out": 1.003, "exposure": 5.0},
        {"n_film": 1.45, "incidence_angle": 70.0, "exposure": 20.0},
    ]

    def test_same_colours_everywhere(self):
        for settings in self.SETTINGS:
            with self.subTest(**settings):
                d, rgb, xyz = cpp_colours(0.0, 3000.0, 0.5, **settings)
                py_xyz = interference_colour.reflectance_xyz(
                    d, **{k: v for k, v in settings.items() if k in ("n_film", "n_out", "incidence_angle")})
                py_rgb = interference_colour.film_colour_rgb(d, **settings)
                # Same double-precision formulas; only summation order and libm differ: a few ulps of
                # XYZ ≤ 0.1 (measured 2e-16). The exposure (≤ 20), matrix (row sums ≤ 5.3) and sRGB
                # slope (≤ 12.92) amplify that to ≤ 1e-12 on display values (measured 1.5e-14).
                np.testing.assert_allclose(py_xyz, xyz, rtol=0, atol=1e-15)
                np.testing.assert_allclose(py_rgb, rgb, rtol=0, atol=1e-12)
                same = np.all(interference_colour.to_8bit(py_rgb) == interference_colour.to_8bit(rgb), axis=1)
                self.assertTrue(same.all())

    def test_reference_values(self):
        # docs/colour.md reference table, ±1 per 8-bit channel.
        reference = {0: (0, 0, 0), 100: (216, 223, 214), 200: (119, 0, 135), 400: (193, 22, 203), 500: (79, 218, 83)}
        rgb8 = interference_colour.to_8bit(interference_colour.film_colour_rgb(list(reference)))
        for (d, expected), got in zip(reference.items(), rgb8):
            self.assertLessEqual(np.abs(got.astype(int) - expected).max(), 1, f"{d} nm: {got}")


class ParaViewPreset(unittest.TestCase):
    def setUp(self):
        with open(PRESET, encoding="ascii") as f:
            self.presets = json.load(f)

    def test_standard_preset_format(self):
        self.assertIsInstance(self.presets, list)
        self.assertEqual(len(self.presets), 1)
        p = self.presets[0]
        self.assertEqual(p["ColorSpace"], "RGB")
        self.assertTrue(p["Name"])
        points = np.array(p["RGBPoints"], dtype=float)
        self.assertEqual(points.size % 4, 0)
        points = points.reshape(-1, 4)
        self.assertEqual(points[0, 0], 0.0)
        self.assertEqual(points[-1, 0], 1500.0)
        self.assertTrue(np.all(np.diff(points[:, 0]) > 0))
        self.assertTrue(np.all((points[:, 1:] >= 0) & (points[:, 1:] <= 1)))

    def test_committed_preset_is_up_to_date(self):
        self.assertEqual(make_paraview_colormap.to_json(make_paraview_colormap.preset()),
                         read(PRESET),
                         "regenerate with /usr/bin/python3 tools/make_paraview_colormap.py")

    def test_linear_interpolation_of_the_preset_matches_cpp(self):
        # ParaView interpolates RGB linearly between points. The generator refines until that is
        # within half a count at 8 probes per interval; between probes (and with 6-decimal values)
        # it may exceed that slightly, so the test allows the reference table's ±1 count.
        points = np.array(self.presets[0]["RGBPoints"]).reshape(-1, 4)
        d, rgb, _ = cpp_colours(0.0, 1500.0, 0.05)
        interpolated = np.stack([np.interp(d, points[:, 0], points[:, 1 + c]) for c in range(3)], axis=1)
        self.assertLessEqual(np.abs(interpolated - rgb).max(), 1.0 / 255)


class GeneratedCieTables(unittest.TestCase):
    def test_committed_table_is_up_to_date(self):
        committed = os.path.join(ROOT, "src", "io", "cie_tables.cpp")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "cie_tables.cpp")
            subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_colour_tables.py"), "--output", out],
                           check=True, capture_output=True)
            self.assertEqual(read(out), read(committed),
                             "regenerate with /usr/bin/python3 tools/make_colour_tables.py")

    def test_tables_hold_the_documented_samples(self):
        wavelengths, x_bar, y_bar, z_bar, d65 = interference_colour.cie_tables()
        self.assertEqual(len(wavelengths), 81)
        self.assertEqual((wavelengths[0], wavelengths[-1]), (380.0, 780.0))
        self.assertEqual(y_bar[wavelengths.tolist().index(555.0)], 1.0)  # ȳ peaks at 1 at 555 nm
        self.assertEqual(d65[wavelengths.tolist().index(560.0)], 1.0)    # colord normalises D65 at 560 nm


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit("usage: test_colour_tools.py PATH/TO/colour_dump")
    COLOUR_DUMP = sys.argv.pop(1)
    unittest.main(verbosity=2)
