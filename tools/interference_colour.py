"""Thin-film interference colour in numpy: the pipeline of src/io/interference_colour.cpp.

Used by tools/make_paraview_colormap.py and by tools/render.py (to colour frames that carry a thickness
but no colour). tests/colour/test_colour_tools.py checks that it agrees with the C++ code. The CIE
tables are read from the same colord-data files that tools/make_colour_tables.py turns into
src/io/cie_tables.cpp. Steps (docs/colour.md): Fresnel r for s and p, Airy reflectance, D65-weighted
XYZ with Y = 1 for a perfect reflector, IEC sRGB matrix, exposure, clipping, sRGB transfer curve.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_colour_tables  # noqa: E402  (reader of the colord CGATS files)

SRGB_FROM_XYZ = np.array([[3.2406, -1.5372, -0.4986],
                          [-0.9689, 1.8758, 0.0415],
                          [0.0557, -0.2040, 1.0570]])

DEFAULTS = dict(exposure=9.5, clipping="colorpy", n_film=1.33, n_out=1.0, incidence_angle=0.0)

_tables = None


def cie_tables():
    """(wavelengths nm, x-bar, y-bar, z-bar, D65), 81 samples 380-780 nm, from colord-data."""
    global _tables
    if _tables is None:
        columns = []
        cmf_nm, cmf_rows = make_colour_tables.read_cgats_spectra(make_colour_tables.DEFAULT_CMF)
        for row in cmf_rows:
            columns.append(make_colour_tables.pick(make_colour_tables.DEFAULT_CMF, cmf_nm, row))
        d65_nm, d65_rows = make_colour_tables.read_cgats_spectra(make_colour_tables.DEFAULT_ILLUMINANT)
        columns.append(make_colour_tables.pick(make_colour_tables.DEFAULT_ILLUMINANT, d65_nm, d65_rows[0]))
        values = np.array([[float(v) for v in column] for column in columns])
        _tables = (np.array(make_colour_tables.WAVELENGTHS, dtype=float),) + tuple(values)
    return _tables


def check_settings(exposure, clipping, n_film, n_out, incidence_angle):
    if not (np.isfinite(exposure) and exposure > 0):
        raise ValueError(f"exposure must be positive, got {exposure}")
    if clipping not in ("colorpy", "clamp"):
        raise ValueError(f"clipping must be 'colorpy' or 'clamp', got '{clipping}'")
    for name, n in (("n_film", n_film), ("n_out", n_out)):
        if not (np.isfinite(n) and n > 0):
            raise ValueError(f"{name} must be a positive refractive index, got {n}")
    if not (0 <= incidence_angle < 90):
        raise ValueError(f"incidence_angle must be in [0, 90) degrees, got {incidence_angle}")
    if n_out * np.sin(np.radians(incidence_angle)) / n_film >= 1:
        raise ValueError(f"incidence_angle {incidence_angle} is beyond the critical angle")


def fresnel(n_film, n_out, incidence_angle):
    """(r_s, r_p, cos theta_2) at the outer face, outer medium -> film."""
    theta1 = np.radians(incidence_angle)
    cos1 = np.cos(theta1)
    sin2 = n_out * np.sin(theta1) / n_film
    cos2 = np.sqrt(1.0 - sin2 * sin2)
    r_s = (n_out * cos1 - n_film * cos2) / (n_out * cos1 + n_film * cos2)
    r_p = (n_film * cos1 - n_out * cos2) / (n_film * cos1 + n_out * cos2)
    return r_s, r_p, cos2


def airy(r, delta):
    """|(r - r e^{i delta}) / (1 - r^2 e^{i delta})|^2 in the form 4r^2 s^2 / ((1 - r^2)^2 + 4r^2 s^2)."""
    s = np.sin(0.5 * delta)
    numerator = 4.0 * r * r * s * s
    return numerator / ((1.0 - r * r) ** 2 + numerator)


def reflectance_xyz(thickness_nm, n_film=1.33, n_out=1.0, incidence_angle=0.0):
    """XYZ (N, 3) at exposure 1 of films of full thickness d (nm); a perfect reflector has Y = 1."""
    d = np.atleast_1d(np.asarray(thickness_nm, dtype=float))
    if np.any(~np.isfinite(d)) or np.any(d < 0):
        raise ValueError("film thickness must be finite and non-negative")
    wavelengths, x_bar, y_bar, z_bar, d65 = cie_tables()
    r_s, r_p, cos2 = fresnel(n_film, n_out, incidence_angle)
    delta = (4.0 * np.pi * n_film * cos2) * d[:, None] / wavelengths[None, :]
    reflectance = 0.5 * (airy(r_s, delta) + airy(r_p, delta))
    weights = np.stack([d65 * x_bar, d65 * y_bar, d65 * z_bar], axis=1) / np.sum(d65 * y_bar)
    return reflectance @ weights


def srgb_encode(linear):
    linear = np.asarray(linear, dtype=float)
    power = 1.055 * np.power(np.maximum(linear, 0.0031308), 1.0 / 2.4) - 0.055
    return np.where(linear <= 0.0031308, 12.92 * linear, power)


def display_srgb(linear, clipping="colorpy"):
    """Clip exposed linear sRGB (N, 3) and encode it: display sRGB in [0, 1]."""
    c = np.array(linear, dtype=float, ndmin=2)
    if clipping == "colorpy":
        lowest = np.minimum(c.min(axis=1), 0.0)
        highest = c.max(axis=1)
        # Add white (-lowest) and rescale so the largest component keeps its value (ColorPy).
        negative = lowest < 0
        scale = np.where(highest > 0, highest / np.where(negative, highest - lowest, 1.0), 0.0)
        c = np.where(negative[:, None], scale[:, None] * (c - lowest[:, None]), c)
        cutoff = 1.0 + 0.5 / 255.0
        peak = c.max(axis=1)
        c = np.where((peak > cutoff)[:, None], c * (cutoff / np.where(peak > cutoff, peak, 1.0))[:, None], c)
    else:
        c = np.clip(c, 0.0, 1.0)
    return np.clip(srgb_encode(c), 0.0, 1.0)


def film_colour_rgb(thickness_nm, exposure=9.5, clipping="colorpy", n_film=1.33, n_out=1.0, incidence_angle=0.0):
    """Display sRGB (N, 3) in [0, 1] of films of full thickness d (nm)."""
    check_settings(exposure, clipping, n_film, n_out, incidence_angle)
    linear = reflectance_xyz(thickness_nm, n_film, n_out, incidence_angle) @ SRGB_FROM_XYZ.T
    return display_srgb(exposure * linear, clipping)


def to_8bit(rgb):
    """round(255 v), v clamped to [0, 1] (half away from zero, like the C++ std::lround)."""
    return np.floor(255.0 * np.clip(np.asarray(rgb, dtype=float), 0.0, 1.0) + 0.5).astype(np.uint8)
