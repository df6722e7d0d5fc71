name: bad_controller
controller:
  type: joint_grasp
  grip_forse: 1.0
