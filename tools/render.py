#!/usr/bin/python3
"""Render tfsph frame files to PNG: particles as discs, z-buffered, no OpenGL or X server.

Usage:
  /usr/bin/python3 tools/render.py FRAME.h5 -o frame.png [camera and colour options]
  /usr/bin/python3 tools/render.py --strip frame_000.h5 frame_010.h5 ... -o strip.png

Each particle is a flat disc, oriented by its normal (dataset `normal`) or facing the camera, and
each pixel shows the nearest disc its ray hits (an exact ray-disc test, so the image is the same
for any particle order and bitwise repeatable). Discs are flat-coloured, unlit: by the stored
interference colour (`colour`, display sRGB in [0, 1]), or with --field by any scalar dataset
through a matplotlib colormap. A frame with `thickness_nm` but no `colour` is coloured by
tools/interference_colour.py at the default settings. --strip renders several frames with one camera
and one colour range, side by side.

Frame layout read (tolerant of missing pieces): groups /film and /bulk (or datasets at the root,
read as film), each with position (N,3), normal (N,3), colour (N,3), thickness_nm (N,), area (N,),
id (N,); attribute `time` on the root. Camera: eye = target + distance·(cos el·cos az,
cos el·sin az, sin el), z up, --fov the vertical field of view in degrees; target and distance
default to framing all particles.
"""
import argparse
import os
import sys

import numpy as np

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import h5py  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

ALIASES = {
    "position": ("position", "positions", "pos", "x"),
    "normal": ("normal", "normals", "n"),
    "colour": ("colour", "color", "Cd", "rgb"),
    "thickness_nm": ("thickness_nm", "thickness"),
    "area": ("area", "areas"),
    "volume": ("volume", "volumes"),
    "id": ("id", "ids", "global_id"),
}
BULK_DEFAULT_COLOUR = (0.55, 0.70, 0.90)
FILM_DEFAULT_COLOUR = (0.75, 0.75, 0.75)
PAIRS_PER_CHUNK = 2_000_000  # (disc, pixel) candidates processed at once; bounds memory


class RenderError(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# Reading frames


def _vectors(array, name, path):
    a = np.asarray(array, dtype=float)
    if a.ndim == 2 and a.shape[1] != 3 and a.shape[0] == 3:
        a = a.T  # stored component-major
    if a.ndim != 2 or a.shape[1] != 3:
        raise RenderError(f"{path}: dataset '{name}' has shape {a.shape}, expected (N, 3)")
    return a


def _find(group, key):
    for name in ALIASES.get(key, (key,)):
        if name in group and isinstance(group[name], h5py.Dataset):
            return name
    return None


def read_species(group, path, field=None):
    """Dict of numpy arrays for one species group (None where a dataset is absent)."""
    name = _find(group, "position")
    if name is None:
        return None
    data = {"position": _vectors(group[name][()], name, path)}
    n = len(data["position"])
    for key in ("normal", "colour"):
        name = _find(group, key)
        if name is None:
            data[key] = None
            continue
        raw = group[name][()]
        values = _vectors(raw, name, path)
        if key == "colour" and np.issubdtype(np.asarray(raw).dtype, np.integer):
            values = values / 255.0
        data[key] = values
    for key in ("thickness_nm", "area", "volume", "id"):
        name = _find(group, key)
        data[key] = None if name is None else np.asarray(group[name][()]).reshape(-1)
    data["field"] = None
    if field is not None and field in group and isinstance(group[field], h5py.Dataset):
        values = np.asarray(group[field][()], dtype=float)
        if values.ndim == 2:
            values = np.linalg.norm(_vectors(values, field, path), axis=1)  # vectors by magnitude
        data["field"] = values.reshape(-1)
    for key, values in data.items():
        if values is not None and len(values) != n:
            raise RenderError(f"{path}: dataset '{key}' of {group.name} has {len(values)} entries for {n} particles")
    return data


def read_frame(path, species, field=None):
    """{'film': dict or None, 'bulk': dict or None, 'time': float or None}."""
    if not os.path.exists(path):
        raise RenderError(f"{path}: no such file")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise RenderError(f"{path}: not an HDF5 file ({e})") from None
    with f:
        frame = {"film": None, "bulk": None, "time": None}
        if "time" in f.attrs:
            frame["time"] = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
        grouped = any(s in f and isinstance(f[s], h5py.Group) for s in ("film", "bulk"))
        for s in ("film", "bulk"):
            if s not in species:
                continue
            if grouped:
                if s in f and isinstance(f[s], h5py.Group):
                    frame[s] = read_species(f[s], path, field)
            elif s == "film":
                frame[s] = read_species(f, path, field)
        if frame["film"] is None and frame["bulk"] is None:
            raise RenderError(f"{path}: no particles of species {'/'.join(species)} "
                              "(expected groups /film or /bulk with a 'position' dataset)")
        if field is not None and all(frame[s] is None or frame[s]["field"] is None for s in ("film", "bulk")):
            groups = [f[s] for s in species if s in f and isinstance(f[s], h5py.Group)] or [f]
            available = sorted({k for g in groups for k in g if isinstance(g[k], h5py.Dataset)})
            raise RenderError(f"{path}: no dataset '{field}' (has: {', '.join(available)})")
        return frame


# ----------------------------------------------------------------------------------------------
# Discs


def disc_radii(data, kind, radius, radius_scale):
    n = len(data["position"])
    if radius is not None:
        return np.full(n, float(radius))
    if kind == "film" and data["area"] is not None:
        return radius_scale * np.sqrt(np.maximum(data["area"], 0.0) / np.pi)
    if kind == "bulk" and data["volume"] is not None:
        return radius_scale * np.cbrt(3.0 * np.maximum(data["volume"], 0.0) / (4.0 * np.pi))
    # No size stored: spacing of N points spread over the bounding box (2-D for films, 3-D for bulk).
    extent = np.sort(np.ptp(data["position"], axis=0))[::-1] if n > 1 else np.ones(3)
    extent = np.maximum(extent, 1e-12 * max(extent[0], 1e-300))
    spacing = np.sqrt(extent[0] * extent[1] / n) if kind == "film" else np.cbrt(np.prod(extent) / n)
    return np.full(n, 0.5 * radius_scale * spacing)


def disc_colours(data, kind, field_norm, cmap):
    n = len(data["position"])
    if field_norm is not None and data["field"] is not None:
        return np.asarray(cmap(field_norm(data["field"])))[:, :3]
    if field_norm is not None:  # this species lacks the field: plain colour
        return np.tile(BULK_DEFAULT_COLOUR if kind == "bulk" else FILM_DEFAULT_COLOUR, (n, 1))
    if data["colour"] is not None:
        return np.clip(data["colour"], 0.0, 1.0)
    if kind == "film" and data["thickness_nm"] is not None:
        import interference_colour
        return interference_colour.film_colour_rgb(np.maximum(data["thickness_nm"], 0.0))
    return np.tile(BULK_DEFAULT_COLOUR if kind == "bulk" else FILM_DEFAULT_COLOUR, (n, 1))


def gather_discs(frame, args, field_norm, cmap):
    """Concatenated arrays over the species: centre, normal (0 = face the camera), radius, colour, key."""
    parts = []
    for kind, order in (("film", 0), ("bulk", 1)):
        data = frame[kind]
        if data is None or len(data["position"]) == 0:
            continue
        n = len(data["position"])
        normal = np.zeros((n, 3))
        if kind == "film" and data["normal"] is not None and not args.facing_camera:
            length = np.linalg.norm(data["normal"], axis=1)
            ok = length > 0
            normal[ok] = data["normal"][ok] / length[ok, None]
        ids = data["id"].astype(np.uint64) if data["id"] is not None else np.arange(n, dtype=np.uint64)
        parts.append(dict(centre=data["position"], normal=normal,
                          radius=disc_radii(data, kind, args.radius, args.radius_scale),
                          colour=disc_colours(data, kind, field_norm, cmap),
                          species=np.full(n, order), ids=ids))
    if not parts:
        return None
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


# ----------------------------------------------------------------------------------------------
# Camera and rasterisation


class Camera:
    def __init__(self, target, distance, azimuth_deg, elevation_deg, fov_deg, width, height):
        az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
        self.eye = np.asarray(target, float) + distance * np.array(
            [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        self.forward = np.asarray(target, float) - self.eye
        self.forward /= np.linalg.norm(self.forward)
        right = np.cross(self.forward, [0.0, 0.0, 1.0])
        if np.linalg.norm(right) < 1e-9:  # looking straight up or down: y is up on screen
            right = np.cross(self.forward, [0.0, 1.0, 0.0])
        self.right = right / np.linalg.norm(right)
        self.up = np.cross(self.right, self.forward)
        self.width, self.height = width, height
        self.focal = 0.5 * height / np.tan(0.5 * np.radians(fov_deg))  # pixels

    def project(self, points):
        """Continuous pixel coordinates (col, row), pixel centres at integers, and depth along the view axis."""
        rel = points - self.eye
        z = rel @ self.forward
        with np.errstate(divide="ignore", invalid="ignore"):
            col = 0.5 * self.width + self.focal * (rel @ self.right) / z - 0.5
            row = 0.5 * self.height - self.focal * (rel @ self.up) / z - 0.5
        return col, row, z

    def ray_directions(self, cols, rows):
        """Unnormalised directions with unit component along the view axis (so t = depth)."""
        sx = (cols + 0.5 - 0.5 * self.width) / self.focal
        sy = (0.5 * self.height - (rows + 0.5)) / self.focal
        return self.forward[None, :] + sx[:, None] * self.right[None, :] + sy[:, None] * self.up[None, :]


def auto_camera(frames, args, width, height):
    points, radii = [], []
    for frame in frames:
        for kind in ("film", "bulk"):
            if frame[kind] is not None and len(frame[kind]["position"]):
                points.append(frame[kind]["position"])
                radii.append(disc_radii(frame[kind], kind, args.radius, args.radius_scale).max())
    points = np.concatenate(points)
    lo, hi = points.min(axis=0), points.max(axis=0)
    target = args.target if args.target is not None else 0.5 * (lo + hi)
    distance = args.distance
    if distance is None:
        reach = np.sqrt(np.max(np.sum((points - target) ** 2, axis=1))) + max(radii)
        half_fov = 0.5 * np.radians(args.fov)
        half_fov = min(half_fov, np.arctan(np.tan(half_fov) * width / height))
        distance = 1.05 * max(reach, 1e-12) / np.sin(half_fov)
    if distance <= 0:
        raise RenderError("--distance must be positive")
    return Camera(target, distance, args.azimuth, args.elevation, args.fov, width, height)


def rasterise(discs, camera, background):
    """Image (H, W, 3) float in [0, 1]: each pixel the colour of the nearest disc hit by its ray."""
    w, h = camera.width, camera.height
    depth = np.full(h * w, np.inf)
    owner = np.full(h * w, -1, dtype=np.int64)
    image = np.tile(np.asarray(background, float), (h * w, 1))
    if discs is None:
        return image.reshape(h, w, 3)
    centre, radius = discs["centre"], discs["radius"]
    # Screen bounding box of each disc: the projected corners of the cube around its bounding sphere.
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    cols, rows, zs = [], [], []
    for corner in corners:
        c, r, z = camera.project(centre + radius[:, None] * corner[None, :])
        cols.append(c)
        rows.append(r)
        zs.append(z)
    cols, rows, zs = np.array(cols), np.array(rows), np.array(zs)
    near = 1e-9 * np.linalg.norm(camera.eye) + 1e-300
    visible = np.all(zs > near, axis=0) & (radius > 0)  # discs reaching behind the eye are skipped
    x0 = np.clip(np.floor(cols.min(axis=0)), 0, w).astype(np.int64)
    x1 = np.clip(np.ceil(cols.max(axis=0)) + 1, 0, w).astype(np.int64)
    y0 = np.clip(np.floor(rows.min(axis=0)), 0, h).astype(np.int64)
    y1 = np.clip(np.ceil(rows.max(axis=0)) + 1, 0, h).astype(np.int64)
    bw, bh = np.where(visible, x1 - x0, 0), np.where(visible, y1 - y0, 0)
    count = np.maximum(bw, 0) * np.maximum(bh, 0)
    candidates = np.nonzero(count > 0)[0]
    # Deterministic tie-break for equal depth: species, then id (not the order in the file).
    rank = np.empty(len(centre), dtype=np.int64)
    rank[np.lexsort((discs["ids"], discs["species"]))] = np.arange(len(centre))
    # Chunks of consecutive discs with about PAIRS_PER_CHUNK (disc, pixel) pairs each.
    first_pair = np.cumsum(count[candidates]) - count[candidates]
    splits = np.nonzero(np.diff(first_pair // PAIRS_PER_CHUNK))[0] + 1
    for chunk in np.split(candidates, splits) if len(candidates) else []:
        n_pairs = count[chunk]
        disc = np.repeat(chunk, n_pairs)
        offset = np.arange(n_pairs.sum()) - np.repeat(np.cumsum(n_pairs) - n_pairs, n_pairs)
        col = x0[disc] + offset % bw[disc]
        row = y0[disc] + offset // bw[disc]
        direction = camera.ray_directions(col.astype(float), row.astype(float))
        normal = discs["normal"][disc]
        facing = ~np.any(normal != 0, axis=1)
        if facing.any():  # camera-facing discs: the plane through the centre normal to the eye ray
            towards_eye = camera.eye[None, :] - centre[disc[facing]]
            normal[facing] = towards_eye / np.linalg.norm(towards_eye, axis=1)[:, None]
        to_centre = centre[disc] - camera.eye[None, :]
        denominator = np.einsum("ij,ij->i", normal, direction)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.einsum("ij,ij->i", normal, to_centre) / denominator
        hit_point = t[:, None] * direction - to_centre
        inside = (np.abs(denominator) > 1e-12) & (t > 0) & \
                 (np.einsum("ij,ij->i", hit_point, hit_point) <= radius[disc] ** 2)
        pixel = (row * w + col)[inside]
        t, disc = t[inside], disc[inside]
        if len(pixel) == 0:
            continue
        order = np.lexsort((rank[disc], t, pixel))  # per pixel: nearest first, then by rank
        pixel, t, disc = pixel[order], t[order], disc[order]
        first = np.ones(len(pixel), bool)
        first[1:] = pixel[1:] != pixel[:-1]
        pixel, t, disc = pixel[first], t[first], disc[first]
        current = owner[pixel]
        better = (t < depth[pixel]) | ((t == depth[pixel]) & (current >= 0) & (rank[disc] < rank[np.maximum(current, 0)]))
        depth[pixel[better]] = t[better]
        owner[pixel[better]] = disc[better]
    drawn = owner >= 0
    image[drawn] = discs["colour"][owner[drawn]]
    return image.reshape(h, w, 3)


def to_8bit(image):
    return np.floor(255.0 * np.clip(image, 0.0, 1.0) + 0.5).astype(np.uint8)


CAPTION_POINTS = 9  # caption font size when it fits; smaller only when it must


def draw_captions(fig, renderer, captions, xs, y, max_width, max_height, colour):
    """Draw captions[i] (a list of parts: name, time, field range) at (xs[i], y) (figure fractions,
    as fig.text: left edge, vertical centre), each within max_width x max_height pixels: on one
    line at CAPTION_POINTS if all fit, else on one line or two (the first half of the parts above
    the rest), whichever allows the larger font; one layout and size for all panels of a strip.
    Drawn at a fixed size, a long caption ran into the next panel or off the image."""
    def layout(parts, two_lines):
        if not two_lines or len(parts) < 2:
            return "   ".join(parts)
        k = (len(parts) + 1) // 2
        return "   ".join(parts[:k]) + "\n" + "   ".join(parts[k:])

    def draw(two_lines, points):
        return [fig.text(x, y, layout(parts, two_lines), color=colour, fontsize=points, va="center")
                for parts, x in zip(captions, xs)]

    def scale_to_fit(texts):  # <= 1: the factor on the font size that makes every caption fit
        extents = [t.get_window_extent(renderer) for t in texts]
        return min(min(max_width / e.width, max_height / e.height) for e in extents)

    # Measure both layouts at full size; the extent scales about linearly with the font size.
    points = {}
    for two_lines in (False, True):
        texts = draw(two_lines, CAPTION_POINTS)
        points[two_lines] = CAPTION_POINTS * min(1.0, scale_to_fit(texts))
        for t in texts:
            t.remove()
    two_lines = points[True] > points[False]
    size = points[two_lines]
    texts = draw(two_lines, size)
    for _ in range(20):  # hinting can leave one a pixel over: shrink a little until all fit
        if scale_to_fit(texts) >= 1.0:
            break
        size *= 0.97
        for t in texts:
            t.set_fontsize(size)
    return texts


# ----------------------------------------------------------------------------------------------
# Command line


def parse_triple(text, name):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != 3:
        raise argparse.ArgumentTypeError(f"{name} takes three comma-separated numbers, got '{text}'")
    return np.array(values)


def parse_size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size takes WxH, e.g. 800x600, got '{text}'") from None
    if w <= 0 or h <= 0 or w * h > 100_000_000:
        raise argparse.ArgumentTypeError(f"--size {text}: need positive sizes and at most 1e8 pixels")
    return w, h


def parse_range(text):
    try:
        lo, hi = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--range takes LO,HI, got '{text}'") from None
    if not hi > lo:
        raise argparse.ArgumentTypeError(f"--range {text}: need HI > LO")
    return lo, hi


def build_parser():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("frame", nargs="?", help="frame file (HDF5)")
    p.add_argument("--strip", nargs="+", metavar="FRAME", help="render these frames side by side")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.add_argument("--azimuth", type=float, default=-60.0, help="degrees about z from +x (default -60)")
    p.add_argument("--elevation", type=float, default=25.0, help="degrees above the xy plane (default 25)")
    p.add_argument("--distance", type=float, default=None, help="eye to target (default: frame everything)")
    p.add_argument("--target", type=lambda s: parse_triple(s, "--target"), default=None, metavar="X,Y,Z")
    p.add_argument("--fov", type=float, default=30.0, help="vertical field of view, degrees (default 30)")
    p.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH")
    p.add_argument("--radius", type=float, default=None,
                   help="disc radius in metres (default: from area, sqrt(area/pi) x --radius-scale)")
    p.add_argument("--radius-scale", type=float, default=1.15,
                   help="factor on the area-equivalent radius (default 1.15, closes gaps between discs)")
    p.add_argument("--facing-camera", action="store_true", help="ignore normals: all discs face the camera")
    p.add_argument("--field", default=None, help="colour by this dataset (scalar, or vector magnitude)")
    p.add_argument("--cmap", default="viridis", help="matplotlib colormap for --field (default viridis)")
    p.add_argument("--range", type=parse_range, default=None, metavar="LO,HI",
                   help="--field range (default: min and max over all frames)")
    p.add_argument("--species", choices=["film", "bulk", "both"], default="both")
    p.add_argument("--background", type=lambda s: parse_triple(s, "--background"),
                   default=np.array([0.12, 0.12, 0.14]), metavar="R,G,B")
    p.add_argument("--no-annotate", action="store_true", help="no caption band (pixel-exact output)")
    return p


def render(argv=None):
    args = build_parser().parse_args(argv)
    paths = args.strip if args.strip else ([args.frame] if args.frame else [])
    if args.strip and args.frame:
        raise RenderError("give either one FRAME or --strip FRAME..., not both")
    if not paths:
        raise RenderError("no frame file given")
    if not (0 < args.fov < 180):
        raise RenderError("--fov must be between 0 and 180 degrees")
    if args.radius is not None and not args.radius > 0:
        raise RenderError("--radius must be positive")
    species = ("film", "bulk") if args.species == "both" else (args.species,)
    frames = [read_frame(p, species, args.field) for p in paths]
    width, height = args.size
    camera = auto_camera(frames, args, width, height)

    field_norm, cmap = None, None
    if args.field is not None:
        try:
            cmap = matplotlib.colormaps[args.cmap]
        except KeyError:
            raise RenderError(f"--cmap: unknown matplotlib colormap '{args.cmap}'") from None
        if args.range is not None:
            lo, hi = args.range
        else:
            values = np.concatenate([fr[k]["field"] for fr in frames for k in ("film", "bulk")
                                     if fr[k] is not None and fr[k]["field"] is not None])
            lo, hi = float(np.nanmin(values)), float(np.nanmax(values))
            if hi <= lo:
                hi = lo + 1.0
        field_norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi, clip=True)

    panels = [to_8bit(rasterise(gather_discs(fr, args, field_norm, cmap), camera, args.background)) for fr in frames]
    image = np.concatenate(panels, axis=1)
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    if args.no_annotate:
        matplotlib.image.imsave(args.output, image)
        return image
    band = 22
    dpi = 100
    fig = Figure(figsize=(image.shape[1] / dpi, (image.shape[0] + band) / dpi), dpi=dpi,
                 facecolor=tuple(args.background))
    fig.figimage(image, xo=0, yo=0, origin="upper")
    renderer = FigureCanvasAgg(fig).get_renderer()  # to measure the captions before saving
    colour = "white" if np.mean(args.background) < 0.5 else "black"
    captions = []
    for path, frame in zip(paths, frames):
        parts = [os.path.basename(path)]
        if frame["time"] is not None:
            parts.append(f"t = {frame['time']:.6g} s")
        if args.field is not None:
            parts.append(f"{args.field} [{field_norm.vmin:.4g}, {field_norm.vmax:.4g}] {args.cmap}")
        captions.append(parts)
    # The band keeps its height (all frames of a run stay one size); the captions are fitted to
    # their panels, 2% margins either side, 1 px above and below.
    draw_captions(fig, renderer, captions, [(i + 0.02) * width / image.shape[1] for i in range(len(paths))],
                  1 - 0.5 * band / (image.shape[0] + band), 0.96 * width, band - 2, colour)
    fig.savefig(args.output, dpi=dpi, facecolor=fig.get_facecolor())
    return image


def main(argv=None):
    try:
        render(argv)
    except RenderError as e:
        print(f"render.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
