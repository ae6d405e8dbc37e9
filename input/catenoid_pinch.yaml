# Catenoid beyond the Laplace limit leaves a droplet at the pinched neck (Fig. 13): the deck
# input/catenoid.yaml at twice its pull speed and without its normal damping (rims R = 0.1 m pulled
# apart at 0.03 m/s from d/D = 0.33) with the codimension transitions of §7.1. Past d/D = 0.6627
# the neck collapses and splits (t ≈ 2.74 s at this speed); there the liquid left at the axis loses its film
# neighbours and folds sharply, so it goes to the bulk solver as a droplet, the two halves snap
# flat onto their rims, and the run goes on (the film-only deck stops at 2.8 s: the scattered
# film particles collapse dt). Measure: docs/scenes.md (catenoid_pinch).
#   mpirun -n 2 build/tfsph input/catenoid_pinch.yaml
schema_version: 1
run:
  end_time: 3.2             # s: 0.46 s past the pinch
  frame_interval: 0.02      # s
  seed: 46
scene:
  type: catenoid
  radius: 0.1               # m
  separation: 0.066         # m, initial distance between the rims
  center: [0, 0, 0]
  axis: [0, 0, 1]
  spacing: 0.005            # m
  bulk:
    # Bulk spacing: sets the bulk kernel radius (2.3 × 4 mm = 9 mm ≈ 2 film spacings), so the
    # transferred particles (5 mm apart) see each other and the bulk surface tension pulls them
    # together. A film particle carries 2ρh0·A ≈ 1e-8 kg, so the droplet is light.
    spacing: 0.004          # m
boundaries:
  - {type: circular_rim, center: [0, 0, -0.033], axis: [0, 0, 1], radius: 0.1, wire_radius: 0.0015, velocity: [0, 0, -0.015]}
  - {type: circular_rim, center: [0, 0, 0.033], axis: [0, 0, 1], radius: 0.1, wire_radius: 0.0015, velocity: [0, 0, 0.015]}
film:
  density: 1000.0
  viscosity: 1.0e-2         # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
bulk:
  # ρ0 of the bulk: a transferred particle carries 2m = 2ρ h0 A ≈ 1.0e-8 kg, at rest density for
  # ρ0 = 2m/Δx_b³ = 0.16 kg/m³ at the bulk spacing. With ρ0 = 1000 the droplet's SPH density stays
  # 10⁴ below rest, the (clamped) pressure and the cohesion vanish, and the particles, arriving at
  # the axis at ≈1.5 m/s, fly through it and scatter. The droplet has the neck's mass at the film's
  # resolution (its volume is ρ/ρ0 too large).
  density: 0.16             # kg/m³
  sound_speed: 5.0          # m/s: ≈3× the collapse speed at the axis
  viscosity: 8.0e-4         # Pa·s: ν = μ/ρ0 = 5e-3 m²/s damps the colliding inflow within H²/ν ≈ 17 ms
  surface_tension: 1.0e-5   # N/m, the film's
  kernel_radius: 2.3
transitions:
  enabled: true
  film_to_bulk: true
  bulk_to_film: false       # the droplet must not fall back into the halves
  # κ0: |2κ_c| of a fold of radius 1 cm (2 spacings), which the film cannot resolve; the catenoid
  # (κ = 0) and its oscillation about it stay far below, the collapsing neck reaches it.
  curvature_threshold: 200.0  # 1/m
  min_neighbors: 2          # the paper's n_i < 2: the scattered particles at the axis
