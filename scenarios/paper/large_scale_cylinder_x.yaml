# Large-scale rotation (paper §II.C, Fig. 4): 5 regrasp cycles of 4 x 10 deg on the gait grasp
# of gait_cylinder_controller.yaml (at the cylinder's near end). R, M, F and T in turn become
# the exploration finger (0.1 N), slide back to their comfortable contact while the other three
# rotate the object 10 deg about x, and grip again, so the hand's workspace never runs out.
# The cylinder has the Fig. 8 one's radius (2.5 cm) and density (453 kg/m^3), 5 cm long: 44 g,
# its centre of mass 1.6 cm beyond the plane of the four contacts (x = 0.075), its near end face
# at x = 0.066. With the end face 3 mm nearer (centre 0.088) a finger link touches its rim as
# the fingers slide back, pushes the cylinder sideways and 3 of 5 noisy seeds drop.
# Acceptance (ground truth): cumulative rotation about x >= pi, no drop.
# KNOWN LIMIT, the Fig. 8 cylinder itself (9 cm, 80 g): its centre of mass lies 3.6 cm beyond
# the contact plane, and with one finger exploring the other three hold the weight's pitch
# torque (0.028 N m) by friction alone. Noise-free it turns 3.46 rad in 5 cycles with
#   --set object.height=0.09 object.mass=0.08 "object.position=[0.111,0,0.045]"
#         controller.min_force=1.0   (or 1.2; 0.6 and 1.5 drop in the first cycle)
# but with 0.5 cm vision noise 7 of 8 runs (seeds 1-4, min_force 1.0 and 1.2) drop.
include: [../common/hand.yaml, gait_cylinder_controller.yaml]
name: large_scale_cylinder_x
description: repeated regrasp cycles rotate the cylinder by more than pi about its axis (x)
seed: 1
duration: 45.0
hand:
  # fingers open 2 cm outside the gait grasp
  initial_q:
    T: [-0.182, -0.154, 0.846, 1.5]
    F: [-0.320, 0.297, 1.581, 0.254]
    M: [-0.146, 0.378, 0.679, -0.115]
    R: [0.118, 0.188, 1.322, 0.146]
object:
  shape: cylinder
  radius: 0.025
  height: 0.05
  rpy: [0.0, 1.5707963267948966, 0.0]
  mass: 0.044
  friction: [1.0, 0.005, 0.0001]
  position: [0.091, 0.0, 0.045]
  human: {holds: true, release_on_request: true, release_delay: 0.2}
controller:
  tasks:
    - {type: hold, duration: 0.5}
    - type: regrasp
      cycles: 5
      step_rotation: [0.1745, 0.0, 0.0]
      step_duration: 1.0
      action_timeout: 2.0
    - {type: hold, duration: 1.0}
