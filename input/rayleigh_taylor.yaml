# Rayleigh–Taylor instability on a circular rim (Fig. 9): a disk film in a vertical circular rim
# (film plane xz, gravity −z). The upper half carries 4× the mass (density), the lower half 1.5×
# the volume (height), so it is thicker and shows another colour. The heavy top should sink and the
# thick bottom rise; here the thick half's higher height pressure dominates: it expands upward and
# the interface folds into bands and patches, not the clean fingers of Fig. 9 (docs/scenes.md);
# after about 3 s the film tears at the top rim, so the deck stops at 2.8 s.
#   R = 0.2 m, Δx = 0.008 m (2083 fluid + 157 rim particles; the paper: 126 k on R = 1 m),
#   g = 0.1 m/s², β = 0.02 m/s², T = 5 s, γ0 = 1e-5 N/m, jitter 0.2 Δx seeds the instability.
#   mpirun -n 2 build/tfsph input/rayleigh_taylor.yaml
schema_version: 1
run:
  end_time: 2.8             # s
  frame_interval: 0.2       # s
  seed: 42
scene:
  type: rim_disk
  radius: 0.2               # m
  center: [0, 0, 0]
  axis: [0, 1, 0]
  edge_direction: [1, 0, 0]
  spacing: 0.008            # m
  jitter: 0.2
  up: [0, 0, 1]
  upper_density_factor: 4.0
  lower_height_factor: 1.5
boundaries:
  - {type: circular_rim, center: [0, 0, 0], axis: [0, 1, 0], radius: 0.2, wire_radius: 0.002}
film:
  density: 1000.0
  viscosity: 0.02           # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  gravity: [0, 0, -0.1]     # m/s²
  periodic_force:
    amplitude: 0.02         # m/s²
    period: 5.0             # s
