# Half bubble on a plane (Fig. 7): a hemisphere of film, R = 0.25 m, standing on the plane z = 0,
# its bottom edge held as rim particles. The gas inside is closed (§7.2): the bubble is closed
# below the plane by a fixed mirror hemisphere (scene.mirror_closure), so the pyramid volume sum
# is the plane-closed volume plus a constant and the initial Laplace jump is 4γ0/R. A push
# towards the centre at the top right (45° from the pole, radius R/4, 0.15 m/s² for 1 s) starts a
# surface-tension oscillation; 50 vortices with vorticity confinement stir the colours.
#   1500 free particles on the hemisphere (≈1500 more fixed below the plane; the paper: 86 k).
#   mpirun -n 2 build/tfsph input/half_bubble.yaml
schema_version: 1
run:
  end_time: 3.0             # s
  frame_interval: 0.1       # s
  seed: 18
scene:
  type: half_bubble
  radius: 0.25              # m
  center: [0, 0, 0]         # on the plane
  axis: [0, 0, 1]           # plane normal; the bubble stands on the + side
  film_particles: 1500
  mirror_closure: true
boundaries:
  - {type: plane, center: [0, 0, 0], axis: [0, 0, 1]}
film:
  density: 1000.0
  viscosity: 1.0e-3
  gamma0: 1.0e-5            # N/m
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  advected_height_blend_rate: 1.0  # 1/s: relaxes the colour height ĥ to h over ~1 s (docs/colour.md)
  closed_bubble: true
  vorticity_confinement: 1.0
  vorticity_diffusivity: 1.0e-5   # m²/s
  vortices:
    count: 50
    strength: 4.0           # 1/s
    radius: 0.05            # m
  impulses:
    - {center: [0.1768, 0, 0.1768], radius: 0.0625, direction: [0, 0, 0], acceleration: 0.15, start: 0.0, end: 1.0}
