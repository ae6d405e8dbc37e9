# Volumetric SPH validation (§7.1 solver alone, docs/validation/bulk.md): a 10 mm cube of a
# viscous water-like liquid, at rest, no gravity, relaxes to a sphere under surface tension.
# The sphere's pressure should be the Laplace value 2γ/R = 23.2 Pa (R = 6.20 mm, the radius of
# the sphere of the cube's volume).
#   mpirun -n 2 build/tfsph input/cube_relaxation.yaml
schema_version: 1
run:
  end_time: 0.3            # s; the l = 2 mode (period 0.13 s) is damped in τ = R²/(5ν) = 0.04 s
  frame_interval: 0.01     # s
  cfl: 0.2                 # dt = 0.2 H/(c + |u|)
scene:
  type: bulk_block
  bulk:
    edge_length: 0.01      # m
    spacing: 5.0e-4        # m, 20 particles per edge (8000)
    center: [0, 0, 0]
  jitter: 0.1              # of the spacing: keeps the lattice from locking into a crystal
bulk:
  density: 1000            # kg/m³
  sound_speed: 6.0         # m/s: the cohesive pressure (about 8 s γ/H = 250 Pa) compresses the drop by < 1%
  viscosity: 0.2           # Pa·s, damps the drop's oscillation within a few periods
  surface_tension: 0.072   # N/m
  kernel_radius: 2.3       # spacings, about 50 neighbours
parallel:
  skin: 0.15
checkpoint:
  time_interval: 0.1       # s
