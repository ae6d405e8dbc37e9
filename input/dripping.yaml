# Dripping from a rim (Fig. 14): the lower hemisphere of a sphere of film, R = 0.1 m, hangs from a
# circular rim on its equator (rim particles fixed to the wire) under gravity 0.98 m/s² (the
# authors' 0.1 g). Open film: no gas pressure. Gravity drains the liquid down the film into the
# bottom, where it thickens; a film particle whose half-thickness passes 2.5 h0 leaves the film as a
# bulk particle (transitions.max_half_thickness, the authors' "dripping" mode), so drops detach
# from the bottom and the bulk surface tension pulls them together. The rim reseeds the film
# (§7.3) as it drains, the only mass source; the transfers keep mass and momentum exactly
# (diagnostics transfer_mass_error_kg). docs/scenes.md (dripping).
#   960 free + 80 rim particles (Δx ≈ 7.9 mm; the authors: ≈5 000).
#   mpirun -n 2 build/tfsph input/dripping.yaml
schema_version: 1
run:
  end_time: 2.5             # s
  frame_interval: 0.05      # s
  seed: 13
scene:
  type: hanging_hemisphere
  radius: 0.1               # m
  center: [0, 0, 0]         # the rim's centre
  axis: [0, 0, 1]           # up: the film hangs along −z
  film_particles: 1000
  bulk:
    # 4 mm ≈ the spacing of the film particles where they leave (Δx/√2.5 = 5 mm at h = 2.5 h0), so
    # the bulk kernel (2.3 × 4 mm) sees the detached particles together.
    spacing: 0.004          # m
boundaries:
  - {type: circular_rim, center: [0, 0, 0], axis: [0, 0, 1], radius: 0.1, wire_radius: 0.0015}
film:
  density: 1000.0           # kg/m³
  viscosity: 1.0e-3         # Pa·s
  # γ0 = 4e-5 N/m: the hemisphere's tension support 4γ0/R = 1.6e-3 Pa is just below the film's
  # weight per area 2ρh0 g = 2e-3 Pa, so the film sags a little (to z ≈ −0.12 m) and holds while
  # the liquid drains into the bottom. γ0 = 1e-4 snaps the open film flat (an open film spanning a
  # rim has no gas to hold it out) and flings the bottom up; γ0 = 2e-5 lets the whole sack fall.
  gamma0: 4.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 1.0e-6   # m: 2h0 = 2 µm (the authors' heights ×10)
  advected_height_blend_rate: 1.0  # 1/s: relaxes the colour height ĥ to h over ~1 s (docs/colour.md)
  gravity: [0, 0, -0.98]    # m/s²
  # Reseeding (§7.3, the authors' replenish: every 1 ms, probability 1, gap > 2 Δx): the rim
  # feeds the film as it drains; without it the film slides off the wire by t = 0.2 s and falls.
  # It adds mass (the only source: the transfers keep it exactly, transfer_mass_error_kg = 0).
  reseeding:
    enabled: true
    threshold: 2.0          # spacings
    probability: 1.0
    interval: 1.0e-3        # s
bulk:
  # ρ0 of the bulk: a transferred particle carries 2m = 2ρ h0 Δx² ≈ 1.3e-7 kg; at the bulk spacing
  # it is at rest density for ρ0 = 2m/Δx_b³ ≈ 2 kg/m³. The drop has the drained mass at the film's
  # resolution (its volume is ρ/ρ0 too large, as a 4 mm bulk lattice cannot hold a 1e-7 kg drop).
  density: 2.0              # kg/m³
  sound_speed: 0.5          # m/s: 2.5× the film's membrane wave speed √(γ0/(ρh0)) = 0.2 m/s
  viscosity: 1.0e-3         # Pa·s
  surface_tension: 4.0e-5   # N/m, the film's
  kernel_radius: 2.3
  gravity: [0, 0, -0.98]    # m/s²
transitions:
  enabled: true
  film_to_bulk: true
  bulk_to_film: false       # a detached drop must not merge back into the film above it
  # h > 2.5 h0 (the authors' H > 2.5e-6 m): the drained bottom passes it at t ≈ 0.35 s; a higher
  # threshold lets the film tear first and the torn, bunched-up edge is what leaves.
  max_half_thickness: 2.5e-6  # m
  curvature_threshold: 0.0  # off: the thickness criterion marks the drop
  min_neighbors: 2          # the paper's n_i < 2: a particle left alone below the film
