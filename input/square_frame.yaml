# Square frame with a rotating pull (Fig. 8): a square film of side 1 m in a square wire frame
# (film plane xy), the outer row held as rim particles. The periodic force of §9,
# F = β[(cos α, sin α, 0) + (0, cos 2α, sin 2α)], α = 2πt/T, pulls in the plane and out of it in
# turn; 20 random vortices and a Perlin-noise perturbation of the volumes (±20%) and masses
# (±20%) seed the colour pattern. Δx = 0.025 m (1613 fluid + 160 rim particles; the paper:
# 241² on 1.2 m), T = 10 s, γ0 = 1e-5 N/m, c² = γ0/(ρh0) = 0.04 m²/s².
# β = 0.02 m/s²: an in-plane pull β drains the film across the frame by Δh/h0 ≈ βL/(2c²)
# (0.25 here; β = 0.05 gave 0.63 and, with T near the film's sloshing period 2L/√(2c²) ≈ 7 s,
# h fell to 0.14 h0 by 5.6 s and the film tore at the frame). The four side planes, as in the
# authors' scene, keep the liquid inside the frame when the film bulges out of its plane (the
# wire alone lets a particle slide round it). Runs 9 s without tearing (docs/scenes.md).
#   mpirun -n 2 build/tfsph input/square_frame.yaml
schema_version: 1
run:
  end_time: 9.0             # s
  frame_interval: 0.2       # s
  seed: 10
scene:
  type: square_frame
  size: 1.0                 # m, the frame's side (centre lines of the wires)
  center: [0, 0, 0]
  axis: [0, 0, 1]
  edge_direction: [1, 0, 0]
  spacing: 0.025            # m
  lattice: hexagonal
  perlin:
    volume_amplitude: 0.2
    density_amplitude: 0.2
    frequency: 3.0          # 1/m
boundaries:
  - {type: square_frame, center: [0, 0, 0], axis: [0, 0, 1], edge_direction: [1, 0, 0], radius: 0.5, wire_radius: 0.005}
  # walls for the fluid only: φ = distance inside the frame's square, however far the film bulges
  - {type: plane, center: [-0.5, 0, 0], axis: [1, 0, 0]}
  - {type: plane, center: [0.5, 0, 0], axis: [-1, 0, 0]}
  - {type: plane, center: [0, -0.5, 0], axis: [0, 1, 0]}
  - {type: plane, center: [0, 0.5, 0], axis: [0, -1, 0]}
film:
  density: 1000.0
  viscosity: 0.05           # Pa·s
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  advected_height_blend_rate: 1.0  # 1/s: relaxes the colour height ĥ to h over ~1 s (docs/colour.md)
  vorticity_confinement: 1.0
  vortices:
    count: 20
    strength: 2.0           # 1/s
    radius: 0.1             # m
  periodic_force:
    amplitude: 0.02         # m/s²
    period: 10.0            # s
