# Foundation scenario: the human holds the cylinder (r 2.5 cm, h 9 cm, axis along y, across the fingers), the fingers close on it with the
# joint-space grasp, the human lets go once the grasp is stable, and the hand holds it.
# Acceptance (ground truth): moves < 1 cm after release, never drops.
include: ../common/hand.yaml
name: hold_cylinder
description: JointGrasp closes on a held cylinder; the human releases it; hold for 5 s
seed: 1
duration: 7.0
object:
  shape: cylinder
  radius: 0.025
  height: 0.09
  rpy: [1.5707963267948966, 0.0, 0.0]
  mass: 0.08
  friction: [1.0, 0.0, 0.0001]
  position: [0.085, 0.0, 0.055]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  type: joint_grasp
  # 80 g on four fingertips in true (elliptic) friction cones: 1 N lets the cylinder sag out
  # of the frozen posture at release (drop at 1.7 s); 1.5 N holds it (5.6 mm, 60 s)
  grip_force: 1.5
  close_speed: 0.8
  force_gain: 0.02
  q_close:
    T: [0.0, 0.356, 0.460, 0.505]
    F: [0.314, 0.430, 0.598, 0.632]
    M: [0.0, 0.355, 0.653, 0.691]
    R: [-0.314, 0.430, 0.598, 0.632]
