# Foundation scenario: the human holds the sphere (r 2.5 cm), the fingers close on it with the
# joint-space grasp, the human lets go once the grasp is stable, and the hand holds it for 5 s.
# Acceptance (ground truth): moves < 1 cm after release, never drops.
include: ../common/hand.yaml
name: hold_sphere
description: JointGrasp closes on a held sphere; the human releases it; hold for 5 s
seed: 1
duration: 7.0
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.085, 0.0, 0.055]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  type: joint_grasp
  grip_force: 1.0
  close_speed: 0.8
  force_gain: 0.02
  q_close:
    T: [0.0, 0.356, 0.460, 0.505]
    F: [0.314, 0.430, 0.598, 0.632]
    M: [0.0, 0.355, 0.653, 0.691]
    R: [-0.314, 0.430, 0.598, 0.632]
