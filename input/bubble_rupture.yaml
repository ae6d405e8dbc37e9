# Bubble rupture (Fig. 5, §7.1): the soft bubble of input/oscillating_bubble.yaml (R = 0.5 m,
# γ0 = 1e-5 N/m, 2h0 = 500 nm) at rest, punctured at t = 0.05 s at its +x pole: the film particles
# within 6 cm go to the bulk solver with an inward push, the gas pressure switches off
# (FilmSolver::open_bubbles), and the hole's edge retracts; particles whose |2κ_c| exceeds κ0 or
# that lose their film neighbours follow into the bulk, and so do the hole's edge particles at
# random (transitions.edge_erosion_speed), so the torn film becomes bulk that tears (its tension
# limited, bulk.tensile_pressure_limit; its viscosity scaled to the film liquid's Ohnesorge number) into
# round drops and threads that join into networks as the bubble contracts. Taylor–Culick predicts an edge speed v_TC =
# √(2γ0/(ρ·2h0)) = 0.2 m/s (docs/validation/rupture.md; film.edge_tension adds the free-edge
# pull the paper's model lacks; Perlin noise makes the film uneven).
# NOT Taylor–Culick: with the erosion the edge moves at 1.7–2.4 v_TC (retraction plus erosion);
# -set transitions.edge_erosion_speed=0 turns it off and recovers the earlier 0.46–0.66 v_TC
# (4000 particles; 0.50–0.66 v_TC at 10,000; 0.70–0.75 v_TC at 40,000 and 160,000, where the
# hole stays open and its rim sheds ropes and drops; docs/validation/rupture.md). Measure:
#   /usr/bin/python3 tools/rupture_speed.py out/bubble_rupture --refit
#   /usr/bin/python3 tools/rupture_structures.py out/bubble_rupture   (filaments and droplets)
#   mpirun -n 2 build/tfsph input/bubble_rupture.yaml   (10,000 film particles, 2244 steps: 68 s at 2 ranks on the idle 2-core machine)
# Four times the particles (40,000; 1.0 s in 379 s on 2 ranks; 3–4× the droplets; μ = 1e-3 (ρ0/ρ)^⅓):
#   -set scene.film_particles=40000 -set scene.bulk.spacing=0.00635 -set bulk.density=0.1534 -set bulk.viscosity=5.35e-5
# The paper's resolution (160,000; 1.0 s in 44 min on 2 ranks; a spray of hundreds of round drops):
#   -set scene.film_particles=160000 -set scene.bulk.spacing=0.003175 -set bulk.density=0.3068 -set bulk.viscosity=6.75e-5
# Holes nucleating over the film (a tfsph addition, off here): holes open all over the bubble and
# their rims merge into a web (docs/validation/rupture.md, "Perforation"):
#   -set transitions.perforation.rate=15 -set transitions.perforation.radius=0.05 -set transitions.perforation.time=0.05
schema_version: 1
run:
  end_time: 1.6             # s: the edge travels 0.3 m at the Taylor–Culick speed
  frame_interval: 0.02      # s
  cfl: 0.1
  seed: 2021
scene:
  type: bubble
  radius: 0.5               # m
  film_particles: 10000     # spacing 1.8 cm (4000, 2.8 cm, before the edge erosion: docs/validation/rupture.md)
  # Uneven film (the authors' sphere scene uses Perlin noise too, docs/validation/rupture.md
  # "Thickness noise and filaments"): V × (1 + 0.3 n_V), m × (1 + 0.6 n_ρ), noise cells of 25 cm.
  # The mass noise makes the Taylor–Culick speed √(2γ/(ρh)) uneven without raising h (the rim
  # criterion below fires on h/h̄, and V noise above ~0.3 sheds thick patches far from the hole).
  perlin:
    volume_amplitude: 0.3
    density_amplitude: 0.6
    frequency: 4.0          # 1/m
  bulk:
    # Bulk spacing: sets the bulk kernel radius 2.3 × 12.7 mm = 2.9 cm ≈ 1.6 film spacings, so a
    # torn patch of film particles, turned bulk side by side, sees itself as one sheet whose
    # cohesion draws it into threads (at H_b ≈ 1 film spacing the shed particles barely interact).
    spacing: 0.0127         # m
film:
  density: 1000.0           # kg/m³
  viscosity: 1.0e-3         # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0              # N/m
  rest_half_thickness: 250.0e-9   # m: 2h = 500 nm, a green film
  kernel_radius: 4.0        # particle spacings
  # α_h: the height pressure p = α_h (γ0/h0)(h/h0) (no "−1", film/pressure.hpp) pushes a free
  # edge outward and closes the hole (docs/validation/rupture.md); 0.1 keeps the film even
  # while the edge tension wins.
  alpha_h: 0.1
  closed_bubble: true
  ambient_pressure: 0.0     # 0: ten times the Laplace jump
  vorticity_confinement: 1.0
  vorticity_diffusivity: 1.0e-5   # m²/s
  vortices:
    count: 20
    strength: 2.0           # 1/s
    radius: 0.05            # m
  edge_tension: true        # the free-edge pull 2γ (Taylor–Culick), not in the paper; false: the paper's model
bulk:
  # ρ0 = 2m/Δx_b³ (docs/validation/bulk.md, the coupled decks' convention): a film particle
  # carries 2m = 2ρh0·4πR²/N = 1.57e-7 kg, which fills one bulk lattice cell of 12.7 mm at
  # 0.0767 kg/m³. With 1000 kg/m³ the fragments' cohesion (∝ 1/(ρ0 ρ)) vanishes and they fly apart singly.
  density: 0.0767           # kg/m³
  # Sound speed: the fastest bulk particles move at 1.2–1.5 m/s (frame maxima), Mach ≤ 0.5; at
  # 1 m/s (the deck before, whose 23.5× viscosity held them to 0.5–0.65 m/s) they would be
  # transonic (docs/validation/rupture.md, "The bulk's viscosity").
  sound_speed: 3.0          # m/s
  # A sheet of bulk one particle thick has a density deficit; with negative pressures kept
  # (no clamp, like the authors' state equation (n/n0)^5 − 1 ≥ −1) it tears into threads and
  # drops; clamped, only Akinci's surface tension pulls it, into networks of worm-like bands.
  clamp_negative_pressure: false
  # The tension limited to τρ0c² = 0.0115 Pa (a tfsph addition; 0.15 at c = 1 m/s before): the
  # full tension pulls the torn sheet into thick clumps, 0.1–0.2 ρ0c² at c = 1 m/s tears it into
  # threads along the hole's edge (docs/validation/rupture.md, "The tension limit").
  tensile_pressure_limit: 0.0167
  # The film liquid's Ohnesorge number: this bulk stands in for the film's liquid (ρ = 1000 kg/m³,
  # μ = 1e-3 Pa·s, γ = γ0) at ρ0/ρ = 7.7e-5, so its drops are λ = (ρ/ρ0)^⅓ = 23.5× the real ones of
  # the same mass; their capillary time is the real one, their Oh = μ/√(ρ0 γ L) only at
  # μ = 1e-3 (ρ0/ρ)^⅓ = 4.25e-5 Pa·s (for γ alone: the tension floor adds a cohesion of ~17γ). At 1e-3 (the deck
  # before) the bulk was 23.5× too viscous and its torn pieces stayed flat platelets; now they
  # round up into drops and threads (tests/bulk/test_bulk_thin_patches.cpp).
  viscosity: 4.25e-5        # Pa·s
  surface_tension: 1.0e-5   # N/m, the film's
  kernel_radius: 2.3
transitions:
  enabled: true
  film_to_bulk: true
  bulk_to_film: false       # the fragments must not fall back into the retracting film
  # κ0: 10× the sphere's 2κ_c = 2/R = 4 1/m, i.e. a fold of radius 5 cm (2.8 spacings); the
  # undisturbed film never reaches it, the hole's curled edge does (docs/validation/rupture.md).
  curvature_threshold: 40.0 # 1/m
  min_neighbors: 2
  # The rim: with edge tension the edge gathers the film it sweeps into a thicker rim, h up to
  # 1.4–1.6× the film's mean h by 0.8–1 s, while the whole opened film also thickens as it contracts
  # (mean h 1.36 h0 at 1 s, 2.2 h0 at 1.5 s), so an absolute h limit (max_half_thickness) would take
  # the whole film at once. 1.25× the mean (at 4000 particles without erosion: shedding from 0.54 s,
  # 163 rim particles by 1.6 s).
  max_thickness_ratio: 1.25
  # The torn film (a tfsph addition): a free-edge particle (the film.edge_tension detector) goes to
  # the bulk at the rate w v_e/ℓ, particle by particle at random times. v_e is a rate scale, not
  # the front speed: a straight edge's front moves at 0.8–0.9 v_e on a static lattice, and in this
  # run the eroded front moves at ≈ 0.5 v_e relative to the film (eroded area per time / hole
  # perimeter), so 1 m/s is ≈ 2.5 v_TC of erosion. It opens the bubble within the run into bulk
  # clusters (threads along the edge, droplets, clumps); at v_e = 0.2 m/s (full tension) the
  # bulk gathers into a ring of arcs around the hole (docs/validation/rupture.md, "The torn film"). 0: off.
  edge_erosion_speed: 1.0   # m/s
  puncture:
    time: 0.05              # s
    center: [0.5, 0.0, 0.0] # m, the +x pole
    radius: 0.06            # m
    speed: 0.2              # m/s, inward
checkpoint:
  time_interval: 0.5        # s
