# The finger-gait task of gait_sphere.yaml (the rotate task, 2 pi about a commanded palm axis,
# 0.5 cm vision noise, gait_controller.yaml) on any object: only the object's pose, mass,
# friction and the human are set here, so a sweep (scenarios/sweeps/gait_object_matrix.yaml)
# gives it any shape and size with --set (object.shape, object.radius, object.semi_axes, ...).
# Without them: the default object, the paper's 2.5 cm sphere (gait_sphere.yaml says so).
include: [../common/hand.yaml, gait_controller.yaml]
name: gait_object
description: an object turned 2 pi about a commanded axis by the derived finger gait
seed: 1
duration: 60.0
hand:
  # fingers open 2 cm outside the gait grasp
  initial_q:
    T: [-0.128, -0.007, 0.367, 1.183]
    F: [-0.264, 0.301, 1.302, 1.185]
    M: [-0.146, 0.871, -0.081, -0.073]
    R: [0.088, 0.015, 1.368, 0.540]
object:
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.08, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - {type: rotate, axis: [1, 0, 0], angle: 6.4, rate: 0.5}
    - {type: hold, duration: 1.0}
