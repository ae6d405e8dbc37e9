# Capillary wave on a bubble (Fig. 18): γ = 1.1e-5 N/m, 2h = 800 nm, ρ = 1000 kg/m³, R = 0.8 m,
# tangential terms off, one short inward push at the north pole. The front travels at
# sqrt(γ/(ρ h)) = 0.1658 m/s (eq. 30). tools/validate_capillary_wave.py tracks it.
schema_version: 1
run:
  end_time: 6.0
  frame_interval: 0.05
  cfl: 0.1
scene:
  type: bubble
  radius: 0.8
  film_particles: 20000
film:
  density: 1000.0
  viscosity: 0.0
  gamma0: 1.1e-5
  gamma_a: 0.0
  rest_half_thickness: 400.0e-9
  tangential_terms: false
  closed_bubble: true
  impulses:
    - {center: [0, 0, 0.8], radius: 0.08, direction: [0, 0, 0], acceleration: 0.2, start: 0.0, end: 0.1}
