# The Fig. 8 task (fig8_sphere_rotate_x.yaml: grasp from the human, rotate 0 -> 0.2 -> 0 rad
# about x) on any object: only the object's pose, mass, friction and the human are set here, so
# a sweep (scenarios/sweeps/local_object_matrix.yaml) gives it any shape and size with --set
# (object.shape, object.radius, object.size, ...). Without them: the paper's 2.5 cm sphere.
include: [../common/hand.yaml, local_controller.yaml]
name: fig8_object
description: local manipulation, an object rotated 0 -> 0.2 -> 0 rad about x
seed: 1
duration: 9.0
object:
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.085, 0.0, 0.055]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 1.0}
    - type: manipulate
      name: rotate 0.2 rad about x and back
      fingers: [T, F, M, R]
      interpolation: min_jerk
      motion:
        - {rotation: [0.2, 0.0, 0.0], duration: 2.0}
        - {rotation: [0.0, 0.0, 0.0], duration: 2.0}
      settle: 1.0
