# Paper Fig. 5, the human-robot hand interaction statechart end to end in one run: the human
# holds the sphere (object fixed) -> the fingers approach their set points (finger position
# control) -> touch (each switches to composite control on contact) -> all composite, stable
# grasp -> release requested, the human lets go -> the hand holds it at the set pose -> small
# scale manipulation (object-centred composite action, 0.2 rad about x and back) -> finger
# regrasp (one R, M, F, T role-switching period) -> large-scale manipulation (two more regrasp
# cycles) -> end (holding). Phases in the trace's task/phase: 1 approach, 2 contact, 3 grasp,
# 4 release requested, 5 hold, 6 task, 7 end.
# Acceptance (ground truth): every phase visited in order, no drop, the regrasp states
# S1 S2 S1 S3 S1 S4 S1 S5 S1 per cycle, cumulative rotation about x >= 12 x 10 deg.
include: [../common/hand.yaml, gait_controller.yaml]
name: statechart_sphere
description: Fig. 5 from the human handover to the task end, with small- and large-scale tasks
seed: 1
duration: 40.0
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
controller:
  tasks:
    - {type: hold, name: hold at the set pose, duration: 0.5}
    - type: manipulate
      name: small-scale manipulation, 0.2 rad about x and back
      fingers: [T, F, M, R]
      interpolation: min_jerk
      motion:
        - {rotation: [0.2, 0.0, 0.0], duration: 1.5}
        - {rotation: [0.0, 0.0, 0.0], duration: 1.5}
      settle: 0.5
    - type: regrasp
      name: finger regrasp, one role-switching period
      cycles: 1
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - type: regrasp
      name: large-scale manipulation, two more cycles
      cycles: 2
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - {type: hold, name: hold before the end, duration: 0.5}
