# The irregular bubble of Fig. 4 (lower): a closed triangle mesh (made by tools/make_bubble_obj.py)
# sampled at an even spacing; no impulse: surface tension and the enclosed gas round it off while
# ten vortices stir the film.
#   mpirun -n 2 build/tfsph input/irregular_bubble.yaml
schema_version: 1
run:
  end_time: 6.0
  frame_interval: 0.02
  cfl: 0.1
  seed: 7
scene:
  type: mesh_bubble
  mesh_file: meshes/irregular_bubble.obj   # relative to this deck
  spacing: 0.012            # m
film:
  gamma0: 1.0e-5
  gamma_a: 0.0
  rest_half_thickness: 250.0e-9
  advected_height_blend_rate: 1.0  # 1/s: relaxes the colour height ĥ to h over ~1 s (docs/colour.md)
  kernel_radius: 4.0
  closed_bubble: true
  vorticity_confinement: 1.0
  vortices:
    count: 10
    strength: 2.0
    radius: 0.08
checkpoint:
  time_interval: 1.0
