# Catenoid (Figs. 13, 17): two coaxial circular rims of radius R = 0.1 m (D = 0.2 m), joined by a
# cylinder of film of length d0 = 0.066 m (d/D = 0.33, the paper's start), pulled apart at
# 0.0075 m/s each (the separation grows at 0.015 m/s). Surface tension draws the film towards the
# catenoid r(z) = a cosh(z/a) through the rims; beyond the Laplace limit d/D = 0.6627
# (d = 0.1325 m, t ≈ 4.44 s) no catenoid exists and the neck collapses until the film splits.
# tools/catenoid.py measures the distance to the analytic catenoid, the mean curvature and the
# split time (docs/validation/rims.md). No reseeding, so the film volume stays constant.
#   Δx = 0.005 m: 126 particles around, 16 staggered rows ≈ 0.87 Δx apart (2016 particles);
#   γ0 = 1e-5 N/m, h0 = 250 nm: membrane waves at sqrt(γ0/(ρ h0)) = 0.2 m/s, 27× the rim speed.
#   Quasi-static: the catenoid's neck mode softens towards the Laplace limit (da/dd → ∞ there), so
#   the film lags a fast pull; at 0.015 m/s each the lag near the limit reached 0.06–0.1 R.
#   film.normal_damping = 1/s (air drag on the normal motion, a tfsph addition): the cylinder's
#   start-up oscillation about the catenoid (period ≈ 0.45 s, amplitude ≈ 0.04 R) decays as
#   e^(−t/2 s); a stronger drag makes the film lag the soft neck mode near the limit instead.
#   mpirun -n 2 build/tfsph input/catenoid.yaml
schema_version: 1
run:
  end_time: 5.5             # s (pinch-off at 5.34 s; the pinched-off particles then slow the steps)
  frame_interval: 0.02      # s
  seed: 46
scene:
  type: catenoid
  radius: 0.1               # m
  separation: 0.066         # m, initial distance between the rims
  center: [0, 0, 0]
  axis: [0, 0, 1]
  spacing: 0.005            # m
boundaries:
  - {type: circular_rim, center: [0, 0, -0.033], axis: [0, 0, 1], radius: 0.1, wire_radius: 0.0015, velocity: [0, 0, -0.0075]}
  - {type: circular_rim, center: [0, 0, 0.033], axis: [0, 0, 1], radius: 0.1, wire_radius: 0.0015, velocity: [0, 0, 0.0075]}
film:
  density: 1000.0
  viscosity: 1.0e-2         # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  normal_damping: 1.0       # 1/s
