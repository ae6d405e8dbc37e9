# The oscillating bubble of Fig. 4 (upper): a sphere sampled evenly, pushed inward at both poles
# for the first second, with 100 random vortices. The film is soft (γ0 = 1e-5 N/m, as the paper's
# bubbles): capillary waves travel at sqrt(γ0/(ρ h0)) = 0.2 m/s, so the push sends waves across
# the bubble in a few seconds, and the colour shifts where the film thins and thickens.
#   mpirun -n 2 build/tfsph input/oscillating_bubble.yaml
schema_version: 1
run:
  end_time: 10.0            # s
  frame_interval: 0.02      # s (50 frames per second, as the paper)
  cfl: 0.1
  seed: 2021
scene:
  type: bubble
  radius: 0.5               # m
  film_particles: 10000     # the paper: 163,842
film:
  density: 1000.0           # kg/m³
  viscosity: 1.0e-3         # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0              # N/m
  rest_half_thickness: 250.0e-9   # m: 2h = 500 nm, a green film
  kernel_radius: 4.0        # particle spacings
  closed_bubble: true
  ambient_pressure: 0.0     # 0: ten times the Laplace jump 4γ0/R (a breathing period of seconds, see docs/deck.md)
  vorticity_confinement: 1.0
  vorticity_diffusivity: 1.0e-5   # m²/s
  vortices:
    count: 100
    strength: 4.0           # 1/s
    radius: 0.05            # m
  impulses:
    - {center: [0, 0, 0.5], radius: 0.125, direction: [0, 0, 0], acceleration: 0.15, start: 0.0, end: 1.0}
    - {center: [0, 0, -0.5], radius: 0.125, direction: [0, 0, 0], acceleration: 0.15, start: 0.0, end: 1.0}
checkpoint:
  time_interval: 1.0        # s
