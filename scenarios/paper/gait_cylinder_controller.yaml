# The gait grasp of gait_controller.yaml moved to the near end of a cylinder (r 2.5 cm) whose
# axis lies along the palm normal x (large_scale_cylinder_x.yaml): the same cross of contact
# angles (T below, M on top, F +y side, R -y side; the controller turns them to the gait's
# comfortable contacts, -15 deg about x), all tips at x = 0.075.
# Contacts along the body do not work: the cylinder's top is flat along x and M's middle link
# lands on the near top edge before the tip touches. All four contacts then lie in one plane,
# so only friction resists the weight's pitch torque when a finger explores: the scenario's
# cylinder is short (5 cm) and its limit with the 9 cm one is stated there. Tips from HandModel
# IK; the cylinder's centre is at (0.091, 0, 0.045).
include: gait_controller.yaml
controller:
  grasp:
    # fingertip centres where the set contacts are expected (palm frame) [m]
    points:
      T: [0.0750, 0.000796, 0.007917]
      F: [0.0750, 0.037302, 0.051343]
      M: [0.0750, 0.000866, 0.081854]
      R: [0.0750, -0.035565, 0.051285]
    posture:
      T: [-0.119, 0.204, 0.494, 1.500]
      F: [0.158, 0.296, 1.581, 0.254]
      M: [-0.118, 0.206, 1.149, 0.070]
      R: [-0.163, 0.199, 1.416, 0.190]
