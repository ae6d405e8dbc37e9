# Marangoni droplets (Fig. 15, §7.1 bulk → film): four small drops of soap solution (surfactant
# Γ_d = 1) fall onto a horizontal disk film with no surfactant. Each drop particle that reaches
# the film (within transitions.merge_distance of its nearest film particle's plane, moving
# towards it) becomes a film particle carrying its surfactant amount, which lowers the film's
# tension there (γ = γ0 − γa Γ); the tension gradient at the rim of each spot pulls the film
# outward (Marangoni flow), thickening it in a ring, which the colour shows.
# A free disk edge is not stable in this model (the height pressure pushes it out; with
# film.edge_tension it retracts at the Taylor–Culick speed), so the outer 4 cm band of the disk is
# pinned (scene.pinned_band_width, a stand-in for the rims of §7.3, which land with the rim work);
# the film has no gravity, the drops do. Total surfactant (film Σ(V/h)Γ + bulk amounts) is conserved through every transfer
# (diagnostics column transfer_surfactant_error_m2; tests/transitions).
#   mpirun -n 2 build/tfsph input/marangoni_droplets.yaml
schema_version: 1
run:
  end_time: 0.4             # s
  frame_interval: 0.01      # s
  cfl: 0.1
  seed: 2021
scene:
  type: disk_film
  radius: 0.14              # m: a free film of radius 0.1 m inside the pinned band
  spacing: 0.005            # m: about 2450 film particles
  pinned_band_width: 0.04   # m: 2H = 8 spacings, so the free film's neighbours are all there
  center: [0, 0, 0]
  bulk:
    spacing: 2.5e-3         # m: half the film spacing
  drops:
    # A resolved drop would outweigh the whole film (a 2 mm drop holds 4e-9 m³; the film 1.6e-8 m³
    # over 0.03 m²) and one bulk particle at the film's spacing weighs 10⁴ film particles, which
    # the film cannot absorb. So a "drop" here is a cluster of light particles, each a quarter of
    # a film particle's mass 2ρh0Δx_f² = 1.25e-8 kg: it falls nearly ballistically (its SPH
    # density is far below ρ0, so no pressure). With whole film-particle masses the merged spots
    # are twice as dense as the film, and the pressure wave they send out (at the height-pressure
    # speed, 0.9 m/s) squeezes film particles through the pinned band; a quarter keeps it gentle.
    count: 4
    radius: 5.0e-3          # m: 2 bulk spacings, 33 particles per drop
    height: 8.0e-3          # m above the film
    ring_radius: 0.04       # m
    speed: 0.1              # m/s downward
    particle_mass: 3.125e-9 # kg
    surfactant: 1.0         # Γ_d: γ = γ0 − γa = 5e-5 N/m where the film takes it up at h0
film:
  density: 1000.0           # kg/m³
  viscosity: 1.0e-3         # Pa·s
  gamma0: 1.0e-4            # N/m (soft, as the paper's films)
  gamma_a: 5.0e-5           # N/m: a spot with Γ = 1 halves the tension
  rest_half_thickness: 250.0e-9   # m
  kernel_radius: 4.0
  surfactant_diffusivity: 1.0e-5  # m²/s: a spot of 5 mm spreads by diffusion over ~2 s
bulk:
  density: 1000.0           # kg/m³
  sound_speed: 1.0          # m/s: 7× the drops' speed at impact
  viscosity: 1.0e-3         # Pa·s
  surface_tension: 0.0      # N/m: the light drop particles carry no cohesion worth modelling
  gravity: [0, 0, -1.0]     # m/s²
  kernel_radius: 2.3
transitions:
  enabled: true
  film_to_bulk: false       # the free disk's edge must stay film
  bulk_to_film: true
  # The nearest film particle is up to ~0.7 film spacings (3.5 mm) away horizontally, so the
  # merge radius is 2 bulk spacings (5 mm); the film's ghost layer reaches H_f(1 + s/2) − s H_b/2
  # ≈ 21 mm (at parallel.skin 0.1), so the query is complete.
  merge_radius: 2.0         # bulk spacings
  merge_distance: 0.5       # bulk spacings (1.25 mm): a drop particle moves < 0.1 mm per step
checkpoint:
  time_interval: 0.1        # s
