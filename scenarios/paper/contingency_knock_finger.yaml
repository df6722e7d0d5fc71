# Contingency (paper §III.B, "unexpectedly finger leave the object surface"): while the hand
# holds the sphere in the gait grasp, an impulse on the object (0.025 s of 12 N along -y, 0.3 N s)
# pushes it away from F (the +y side contact) and knocks F off. (0.02 s knocked F off for less
# than replan_delay once the grip fingers stopped making way for the push,
# composite.max_retract_speed: the force law found the contact again by itself.) Auto-replan: the tactile loss
# is detected, F re-approaches its last contact along its last force direction and grips again
# while T, M and R hold; the task waits for it, then goes on with one regrasp period.
# Acceptance (ground truth): F's true force returns to its desired value (within 25 %) after the
# knock, no drop, the regrasp afterwards completes S1 S2 S1 S3 S1 S4 S1 S5 S1.
include: [../common/hand.yaml, gait_controller.yaml]
name: contingency_knock_finger
description: an impulse knocks F off; auto-replan re-approaches and re-grips while the others hold
seed: 1
duration: 16.0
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
  friction: [1.0, 0.0, 0.0001]
  position: [0.08, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
  disturbances:
    - {time: 2.5, duration: 0.025, force: [0.0, -12.0, 0.0]}
controller:
  tasks:
    - {type: hold, duration: 2.0}
    - type: regrasp
      cycles: 1
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - {type: hold, duration: 0.5}
