# Newton thickness profile (Fig. 11): a planar disk film in a vertical circular rim (film plane
# xz, normal along y) under gravity −z. The liquid drains down until the height pressure of
# eq. (20) holds it: the thickness then decreases with height, which shows as horizontal colour
# stripes. tools/newton_profile.py bins η = 2h by height and compares the decay length with
# Couder's η(z) = η* exp(−ρ g η* z / (2(σ0 − σ*))) and with this model's own prediction
# (docs/validation/rims.md). Parameters:
#   R = 0.2 m, Δx = 0.01 m (1303 fluid + 126 rim particles), η* = 2 h0 = 387.875 nm (the paper's);
#   g = 0.04 m/s² (the paper scales gravity down too, to 0.0108 m/s²);
#   α_h γ0 = 0.2 × 1e-5 N/m = 2e-6 N/m = (σ0 − σ*)/2 with σ0 − σ* = 4e-6 N/m (the paper's
#   σ* read as 71.996 mN/m against σ0 = 72 mN/m), so both predict a decay length of ≈ 0.53 m;
#   μ = 2 Pa·s (ν = 2e-3 m²/s; the paper uses ν ≈ 8e-3) damps the sloshing in a few seconds.
#   mpirun -n 2 build/tfsph input/newton_profile.yaml
schema_version: 1
run:
  end_time: 12.0            # s
  frame_interval: 0.5       # s
  seed: 52
scene:
  type: rim_disk
  radius: 0.2               # m, the rim's centre line
  center: [0, 0, 0]
  axis: [0, 1, 0]           # film normal: the film stands in the vertical xz plane
  edge_direction: [1, 0, 0] # lattice rows horizontal
  spacing: 0.01             # m
  jitter: 0.1
boundaries:
  - {type: circular_rim, center: [0, 0, 0], axis: [0, 1, 0], radius: 0.2, wire_radius: 0.003}
film:
  density: 1000.0           # kg/m³
  viscosity: 2.0            # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 193.9375e-9   # m: η* = 2 h0 = 387.875 nm
  alpha_h: 0.2              # α_h γ0 = (σ0 − σ*)/2
  gravity: [0, 0, -0.04]    # m/s²
  reseeding:
    enabled: true
