# Local manipulation, translation: the sphere (r 2.5 cm) is grasped from the human, then moved
# 3 mm along the palm x, y and z axes in turn and back each time, noise-free.
# Acceptance (ground truth): position tracking (position.rms_drift_m) <= 1 mm, orientation
# RMS <= 0.02 rad, no drop.
include: [../common/hand.yaml, local_controller.yaml]
name: local_translate
description: local manipulation, sphere moved 3 mm along x, y, z and back
seed: 1
duration: 11.0
object:
  shape: sphere
  radius: 0.025
  mass: 0.05
  friction: [1.0, 0.0, 0.0001]
  position: [0.085, 0.0, 0.055]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 1.0}
    - type: manipulate
      name: 3 mm along x, y, z and back
      fingers: [T, F, M, R]
      interpolation: min_jerk
      motion:
        - {translation: [0.003, 0.0, 0.0], duration: 1.0}
        - {translation: [0.0, 0.0, 0.0], duration: 1.0}
        - {translation: [0.0, 0.003, 0.0], duration: 1.0}
        - {translation: [0.0, 0.0, 0.0], duration: 1.0}
        - {translation: [0.0, 0.0, 0.003], duration: 1.0}
        - {translation: [0.0, 0.0, 0.0], duration: 1.0}
      settle: 1.0
