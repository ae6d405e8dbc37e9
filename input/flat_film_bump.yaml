# A flat square film at rest with a Gaussian bump in its thickness (20% higher at the centre,
# 5 cm wide): the bump spreads and decays (the sign check of decisions.md item 2). The edges are
# free (rims come with the boundary issue).
schema_version: 1
run:
  end_time: 2.0
  frame_interval: 0.05
scene:
  type: flat_film
  size: 0.4                 # m
  spacing: 0.005            # m
  jitter: 0.0
  bump_amplitude: 0.2
  bump_width: 0.05          # m
film:
  gamma0: 1.0e-5
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
