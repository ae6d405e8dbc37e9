"""Shape measures of a bulk drop in a tfsph frame (docs/validation/bulk.md), shared by the
bulk tools:
- surface particles: |n| > 0.6, n the Akinci colour-field normal (|n| is about 1 on the free
  surface and below 0.45 one layer in, so the threshold sits in the gap);
- sphericity deviation: the surface radius r(n̂) of the surface particles about the centre of mass
  is fitted by least squares with every polynomial of degree <= 4 in the direction n̂, i.e. the
  spherical harmonics l <= 4 (a cube's shape is mostly l = 4, an oscillating drop's l = 2); the
  deviation is the RMS over the surface particles of (fit − R̄)/R̄, R̄ the mean of the fit. The
  particle-scale roughness (l > 4) is left out: it is noise of size ~Δx, not shape.
"""
import itertools

import numpy as np


def monomials(u):
    cols = []
    for a, b, c in itertools.product(range(5), repeat=3):
        if a + b + c <= 4:
            cols.append(u[:, 0] ** a * u[:, 1] ** b * u[:, 2] ** c)
    return np.stack(cols, axis=1)


def shape(position, normal, mass, threshold=0.6):
    centre = (mass[:, None] * position).sum(axis=0) / mass.sum()
    surface = np.linalg.norm(normal, axis=1) > threshold
    d = position[surface] - centre
    r = np.linalg.norm(d, axis=1)
    u = d / r[:, None]
    A = monomials(u)
    coeff, *_ = np.linalg.lstsq(A, r, rcond=None)
    fit = A @ coeff
    mean = fit.mean()
    return {"surface_particles": int(surface.sum()), "mean_radius": float(mean),
            "sphericity_deviation": float(np.sqrt(np.mean((fit - mean) ** 2)) / mean), "centre": centre}


def read_frame(path):
    import h5py
    with h5py.File(path, "r") as f:
        g = f["bulk"]
        return {k: g[k][:].astype(np.float64) for k in ("position", "normal", "mass", "pressure", "density")} | \
            {"time": float(f.attrs["time"])}
