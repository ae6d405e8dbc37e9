# A closed bubble at rest: capillary force and gas pressure balance (p_b − p_a = 4γ/R); the radius
# must stay within 1% for 10 s (validation 5 of the film issue).
schema_version: 1
run:
  end_time: 10.0
  frame_interval: 0.1
scene:
  type: bubble
  radius: 0.5
  film_particles: 4000
film:
  gamma0: 1.0e-5
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  closed_bubble: true
