#!/usr/bin/python3
"""Tests of tools/render.py on synthetic frames written here with h5py (ctest: render_py).

The scene is seen from eye (10, 0, 0) looking at the origin (azimuth 0, elevation 0): screen right
is +y, screen up is +z. Disc colours are multiples of 1/255, so every covered pixel must be exact.
"""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import matplotlib.image
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import interference_colour  # noqa: E402
import render  # noqa: E402

W, H, FOV, DIST = 120, 90, 40.0, 10.0
CAMERA = ["--azimuth", "0", "--elevation", "0", "--distance", str(DIST), "--target", "0,0,0",
          "--fov", str(FOV), "--size", f"{W}x{H}", "--no-annotate"]
BACKGROUND = (0.0, 0.0, 0.0)
RED, BLUE, GREEN = (204, 51, 26), (26, 153, 230), (40, 200, 60)


def pixel_of(point):
    """Independent pinhole projection for this test's camera: (row, col) of the pixel containing point."""
    x, y, z = point
    depth = DIST - x
    focal = 0.5 * H / np.tan(np.radians(0.5 * FOV))
    col = 0.5 * W + focal * y / depth  # continuous, pixel k spans [k, k+1)
    row = 0.5 * H - focal * z / depth
    return int(np.floor(row)), int(np.floor(col))


def write_frame(path, film=None, bulk=None, time=None, root_level=False):
    with h5py.File(path, "w") as f:
        if time is not None:
            f.attrs["time"] = time
        for name, species in (("film", film), ("bulk", bulk)):
            if species is None:
                continue
            g = f if root_level else f.create_group(name)
            for key, values in species.items():
                dtype = np.uint64 if key == "id" else np.float32  # frame files are float32
                g.create_dataset(key, data=np.asarray(values, dtype=dtype))


def scene():
    """Far red disc (r 2) at the origin, nearer blue disc (r 1) overlapping it, and a green disc
    (r 1) tilted 60° about y: 2 wide on screen, and its top and bottom edges (x = ∓0.87, z = ±0.5)
    project to z/depth = +0.046 and −0.055 (the red disc's rim is at 0.2)."""
    tilt = np.radians(60.0)
    return {
        "position": [[0, 0, 0], [3, 0.8, 0.5], [0, -3.2, 0]],
        "normal": [[1, 0, 0], [1, 0, 0], [np.cos(tilt), 0, np.sin(tilt)]],
        "colour": [np.array(RED) / 255, np.array(BLUE) / 255, np.array(GREEN) / 255],
        "thickness_nm": [100.0, 200.0, 500.0],
        "area": [np.pi * 4, np.pi * 1, np.pi * 1],
        "id": [7, 3, 11],
    }


def radius_args():
    return ["--radius-scale", "1.0"]  # area-equivalent radii: 2, 1, 1


class RenderTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def run_render(self, frame, *extra):
        out = self.path("out.png")
        self.assertEqual(render.main([frame, "-o", out, "--background", "0,0,0"] + CAMERA + list(extra)), 0)
        return self.read_png(out)

    @staticmethod
    def read_png(path):
        image = matplotlib.image.imread(path)
        return np.rint(image[:, :, :3] * 255).astype(int)

    def assert_pixel(self, image, point, colour, offset=(0, 0)):
        row, col = pixel_of(point)
        self.assertEqual(tuple(image[row + offset[0], col + offset[1]]), tuple(colour), f"pixel of {point}")

    def test_discs_colours_and_occlusion(self):
        frame = self.path("frame.h5")
        write_frame(frame, film=scene(), time=0.5)
        image = self.run_render(frame, *radius_args())
        self.assertEqual(image.shape, (H, W, 3))
        # Inside the blue disc, which lies in front of the red one: blue wins.
        self.assert_pixel(image, (3, 0.8, 0.5), BLUE)
        self.assert_pixel(image, (3, 0.8 + 0.7, 0.5), BLUE)
        # The red disc where blue does not cover it.
        self.assert_pixel(image, (0, -1.2, -1.2), RED)
        self.assert_pixel(image, (0, 0.0, -1.5), RED)
        # Background beyond the red disc's rim (radius 2 at depth 10).
        self.assert_pixel(image, (0, 0, 2.3), BACKGROUND)
        self.assert_pixel(image, (0, 1.6, -1.6), BACKGROUND)  # distance 2.26 from the centre
        # The tilted green disc: full width along y, foreshortened along z (cos 60°).
        self.assert_pixel(image, (0, -3.2 + 0.8, 0), GREEN)
        self.assert_pixel(image, (0, -3.2 - 0.8, 0), GREEN)
        self.assert_pixel(image, (0, -3.2, 0.25), GREEN)
        self.assert_pixel(image, (0, -3.2, -0.3), GREEN)
        self.assert_pixel(image, (0, -3.2, 0.8), BACKGROUND)
        self.assert_pixel(image, (0, -3.2, -0.8), BACKGROUND)
        # Every pixel is one of the four colours: no antialiasing, no blending.
        colours = {tuple(c) for c in image.reshape(-1, 3)}
        self.assertEqual(colours, {RED, BLUE, GREEN, BACKGROUND})

    def test_disc_covers_exactly_the_pixels_whose_centres_it_contains(self):
        # A face-on disc at the target, 10.3 px in screen radius: pixel (row, col) is covered iff its
        # centre (col + 0.5, row + 0.5) lies within 10.3 px of the image centre (W/2, H/2).
        focal = 0.5 * H / np.tan(np.radians(0.5 * FOV))
        radius = 10.3 * DIST / focal
        frame = self.path("frame.h5")
        write_frame(frame, film={"position": [[0, 0, 0]], "normal": [[1, 0, 0]], "colour": [np.array(RED) / 255]})
        image = self.run_render(frame, "--radius", repr(radius))
        rows, cols = np.mgrid[0:H, 0:W]
        expected = (cols + 0.5 - W / 2) ** 2 + (rows + 0.5 - H / 2) ** 2 <= 10.3 ** 2
        covered = np.all(image == RED, axis=2)
        np.testing.assert_array_equal(covered, expected)

    def test_nearer_disc_hides_farther_in_any_order_and_both_directions(self):
        # Same scene with the particles stored in another order: identical image.
        forward, shuffled = self.path("a.h5"), self.path("b.h5")
        write_frame(forward, film=scene())
        s = scene()
        permuted = {k: [v[i] for i in (2, 0, 1)] for k, v in s.items()}
        write_frame(shuffled, film=permuted)
        a = self.run_render(forward, *radius_args())
        b = self.run_render(shuffled, *radius_args())
        np.testing.assert_array_equal(a, b)
        # Viewed from behind (azimuth 180), the red disc is now in front and hides the blue one.
        out = self.path("back.png")
        argv = [forward, "-o", out, "--background", "0,0,0"] + CAMERA + radius_args()
        argv[argv.index("--azimuth") + 1] = "180"
        self.assertEqual(render.main(argv), 0)
        back = self.read_png(out)
        row, col = pixel_of((0, -0.8, 0.5))  # the blue disc's centre mirrored in y: behind red now
        self.assertEqual(tuple(back[row, col]), RED)

    def test_species_selection_and_camera_facing_bulk(self):
        frame = self.path("frame.h5")
        # A bulk particle (no normal: faces the camera; radius 0.3 from its volume) in front of red.
        bulk = {"position": [[5, -0.5, -0.5]], "colour": [np.array((250, 240, 10)) / 255],
                "volume": [4 / 3 * np.pi * 0.3 ** 3], "id": [1]}
        write_frame(frame, film=scene(), bulk=bulk)
        both = self.run_render(frame, "--species", "both", *radius_args())
        film_only = self.run_render(frame, "--species", "film", *radius_args())
        bulk_only = self.run_render(frame, "--species", "bulk", *radius_args())
        self.assert_pixel(both, (5, -0.5, -0.5), (250, 240, 10))
        self.assert_pixel(both, (5, -0.5 + 0.25, -0.5), (250, 240, 10))
        self.assert_pixel(both, (5, -0.5 + 0.4, -0.5), RED)  # beyond its 0.3 radius
        self.assert_pixel(film_only, (5, -0.5, -0.5), RED)
        self.assert_pixel(bulk_only, (5, -0.5, -0.5), (250, 240, 10))
        self.assert_pixel(bulk_only, (0, 0, 0), BACKGROUND)

    def test_field_colouring(self):
        frame = self.path("frame.h5")
        write_frame(frame, film=scene())
        image = self.run_render(frame, *radius_args(), "--field", "thickness_nm", "--cmap", "viridis",
                                "--range", "0,1000")
        cmap = matplotlib.colormaps["viridis"]
        for point, value in (((0, -1.2, -1.2), 100.0), ((3, 0.8, 0.5), 200.0), ((0, -3.2, 0.0), 500.0)):
            expected = np.floor(255 * np.asarray(cmap(value / 1000.0))[:3] + 0.5).astype(int)
            self.assert_pixel(image, point, tuple(expected))

    def test_thickness_without_colour_uses_the_interference_pipeline(self):
        frame = self.path("frame.h5")
        s = scene()
        del s["colour"]
        write_frame(frame, film=s, root_level=True)  # also: datasets at the root, no groups
        image = self.run_render(frame, *radius_args())
        expected = interference_colour.to_8bit(interference_colour.film_colour_rgb(np.float32([100.0, 200.0])))
        self.assert_pixel(image, (0, -1.2, -1.2), tuple(expected[0]))
        self.assert_pixel(image, (3, 0.8, 0.5), tuple(expected[1]))

    def test_strip_renders_frames_side_by_side(self):
        first, second = self.path("frame_000.h5"), self.path("frame_010.h5")
        write_frame(first, film=scene(), time=0.0)
        s = scene()
        s["colour"][0] = np.array(GREEN) / 255
        write_frame(second, film=s, time=1.0)
        out = self.path("strip.png")
        self.assertEqual(render.main(["--strip", first, second, "-o", out, "--background", "0,0,0"]
                                     + CAMERA + radius_args()), 0)
        strip = self.read_png(out)
        self.assertEqual(strip.shape, (H, 2 * W, 3))
        np.testing.assert_array_equal(strip[:, :W], self.run_render(first, *radius_args()))
        np.testing.assert_array_equal(strip[:, W:], self.run_render(second, *radius_args()))
        row, col = pixel_of((0, -1.2, -1.2))
        self.assertEqual(tuple(strip[row, col]), RED)
        self.assertEqual(tuple(strip[row, W + col]), GREEN)

    def test_command_line_and_annotation(self):
        frame = self.path("frame.h5")
        write_frame(frame, film=scene(), time=0.25)
        out = self.path("annotated.png")
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "render.py"), frame, "-o", out, "--size", "64x48"],
                       check=True, capture_output=True)
        image = matplotlib.image.imread(out)
        self.assertEqual(image.shape[:2], (48 + 22, 64))  # caption band on top
        # Clear errors, exit code 2, no traceback.
        bad = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "render.py"), self.path("missing.h5"),
                              "-o", out], capture_output=True, text=True)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("no such file", bad.stderr)
        self.assertNotIn("Traceback", bad.stderr)
        self.assertEqual(render.main([frame, "-o", out, "--field", "pressure"]), 2)

    def test_captions_stay_within_their_panels(self):
        # Three narrow panels with the longest caption (name, time, field range, colormap: about
        # 330 px at the full 9 pt): each caption is fitted to its own panel, so the band is
        # background at every panel border and at the image edges, and each panel has its caption.
        paths = [self.path(f"frame_{i:06d}.h5") for i in range(3)]
        for i, p in enumerate(paths):
            write_frame(p, film=scene(), time=0.04 * i)
        out = self.path("captions.png")
        argv = ["--strip"] + paths + ["-o", out, "--background", "0,0,0", "--field", "thickness_nm",
                                      "--range", "0,1000"] + [a for a in CAMERA if a != "--no-annotate"]
        self.assertEqual(render.main(argv), 0)
        image = self.read_png(out)
        band = image.shape[0] - H
        self.assertEqual((band, image.shape[1]), (22, 3 * W))  # band height and width as without fitting
        inked = np.any(image[:band] != 0, axis=(0, 2))  # columns of the band with any caption pixel
        for border in (0, W, 2 * W, 3 * W):
            self.assertFalse(np.any(inked[max(border - 2, 0):border + 2]), f"caption pixels at column {border}")
        for i in range(3):
            self.assertTrue(np.any(inked[i * W:(i + 1) * W]), f"no caption in panel {i}")

    def test_repeatable_to_the_bit(self):
        frame = self.path("frame.h5")
        rng = np.random.default_rng(1)
        n = 2000
        normal = rng.normal(size=(n, 3))
        write_frame(frame, film={"position": rng.uniform(-1, 1, (n, 3)), "normal": normal,
                                 "colour": rng.uniform(0, 1, (n, 3)), "area": np.full(n, 0.01),
                                 "id": np.arange(n)})
        a = self.run_render(frame)
        b = self.run_render(frame)
        np.testing.assert_array_equal(a, b)
        # Rasterising in many small chunks (z-buffer merged across chunks) gives the same image.
        default_chunk = render.PAIRS_PER_CHUNK
        try:
            render.PAIRS_PER_CHUNK = 300
            c = self.run_render(frame)
        finally:
            render.PAIRS_PER_CHUNK = default_chunk
        np.testing.assert_array_equal(a, c)
        self.assertGreater(len({tuple(c) for c in a.reshape(-1, 3)}), 100)  # many discs drawn


if __name__ == "__main__":
    unittest.main(verbosity=2)
