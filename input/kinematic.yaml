# Kinematic scene: no physics, prescribed motion. Film particles on a sphere turn rigidly; bulk
# particles in a box swirl about the same axis, faster near it. Particles keep crossing rank
# boundaries, which exercises ghosts, migration and rebalancing.
#   mpirun -n 2 build/tfsph input/kinematic.yaml
schema_version: 1
run:
  end_time: 2.0            # s
  frame_interval: 0.1      # s
  cfl: 0.5
scene:
  type: kinematic
  radius: 1.0              # m, film sphere
  film_particles: 20000
  bulk_particles: 20000
kinematic:
  film_velocity: rotation
  bulk_velocity: swirl
  angular_velocity: [0.3, 0.2, 3.14159]   # rad/s
  box_min: [-1.5, -1.5, -0.5]
  box_max: [1.5, 1.5, 0.5]
  swirl_period: 2.0        # s
  support_radius: 0.06     # m
checkpoint:
  time_interval: 1.0       # s
