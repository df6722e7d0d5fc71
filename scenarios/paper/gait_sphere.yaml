# Finger gait about any axis (issue 10): the sphere of Fig. 8 (r 2.5 cm, 50 g) turned 2 pi about
# a commanded palm axis at a commanded mean rate, with 0.5 cm vision noise. The task is given in
# the user's terms, {type: rotate, axis, angle, rate}; the controller derives the step, the
# order in which the fingers explore and each finger's comfortable contact from the axis
# (core/task/gait_plan.h), on the one gait grasp of gait_controller.yaml. Other axes:
#   ./inhand run scenarios/paper/gait_sphere.yaml --set 'controller.tasks[1].axis=[0,-1,0]'
# Acceptance (ground truth): >= 2 pi about the commanded axis, no drop, off-axis drift <= 0.1 rad.
include: [../common/hand.yaml, gait_controller.yaml]
name: gait_sphere
description: the sphere turned 2 pi about a commanded axis by the derived finger gait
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
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.005, 0.0001]
  position: [0.08, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
noise:
  vision: {position_sigma: 0.005, orientation_sigma: 0.0, rate: 30}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - {type: rotate, axis: [1, 0, 0], angle: 6.4, rate: 0.5}
    - {type: hold, duration: 1.0}
