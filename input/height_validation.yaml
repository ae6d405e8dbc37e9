# Numerical against advected height (Fig. 19): a disk film whose middle starts moving towards the
# centre (u = −0.3 (x − c) within 0.7 R); the thickness gathers there and relaxes. h (eq. 11) and
# ĥ (eq. 12) should stay within 5% of each other on average for 100 frames.
schema_version: 1
run:
  end_time: 10.0
  frame_interval: 0.1
scene:
  type: disk_film
  radius: 0.2
  film_particles: 5000
  centripetal_rate: 0.3     # 1/s
  centripetal_radius: 0.7
film:
  gamma0: 1.0e-5
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
