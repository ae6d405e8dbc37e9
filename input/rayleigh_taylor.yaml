# Rayleigh–Taylor instability on a circular rim (Fig. 9): a disk film in a vertical circular rim
# (film plane xz, gravity −z). The upper half carries 4× the mass (density), the lower half 1.5×
# the volume (height), so it is thicker and shows another colour. The interface between them is
# seeded with one cosine mode (n = 4: wavelength 2R/4 = 0.1 m, rms 0.02 m, phase from run.seed);
# the heavy top sinks into the light bottom as fingers while light columns rise (docs/scenes.md).
#   R = 0.2 m, Δx = 0.01 m (1303 fluid + 126 rim particles; the paper: 126 k on R = 1 m),
#   g = 0.025 m/s², β = 0.006 m/s², T = 5 s, γ0 = 1e-5 N/m, μ = 0.1 Pa·s.
# Why these: the height pressure holds a column of the heavy half up only if h falls with height by
# Δh/h0 = S = (ρ_u/ρ) g R/(2c²), c² = γ0/(ρh0) = 0.04 m²/s². At g = 0.1 m/s², S = 1: the top
# drained to 0.2 h0 by 2.8 s and the film tore at the top rim; g = 0.025 m/s² gives S = 0.25. The
# periodic force of §9 is kept at β ≈ g/4 so that the net pull stays downward. A viscous interface
# grows fastest at λ ≈ 4π(ν²/(A g))^(1/3): at μ = 0.02 Pa·s that is 2–4 cm (2–5 Δx) and the
# halves mix particle by particle; μ = 0.1 Pa·s (ν = μ/ρ_i = 2.5e-5–1e-4 m²/s) moves it to
# 5–12 cm, about the seeded wavelength.
#   mpirun -n 2 build/tfsph input/rayleigh_taylor.yaml
schema_version: 1
run:
  end_time: 8.0             # s
  frame_interval: 0.5       # s
  seed: 42
scene:
  type: rim_disk
  radius: 0.2               # m
  center: [0, 0, 0]
  axis: [0, 1, 0]
  edge_direction: [1, 0, 0]
  spacing: 0.01             # m
  jitter: 0.05
  up: [0, 0, 1]
  upper_density_factor: 4.0
  lower_height_factor: 1.5
  interface_amplitude: 0.02 # m, rms
  interface_mode_min: 4
  interface_mode_max: 4
boundaries:
  - {type: circular_rim, center: [0, 0, 0], axis: [0, 1, 0], radius: 0.2, wire_radius: 0.002}
film:
  density: 1000.0
  viscosity: 0.1            # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  advected_height_blend_rate: 1.0  # 1/s: relaxes the colour height ĥ to h over ~1 s (docs/colour.md)
  gravity: [0, 0, -0.025]   # m/s²
  periodic_force:
    amplitude: 0.006        # m/s²
    period: 5.0             # s
