# The gait grasp of gait_controller.yaml moved to the near end of a cylinder (r 2.5 cm) whose
# axis lies along the palm normal x (large_scale_cylinder_x.yaml): the same cross of contact
# angles (T below, M on top, F +y side, R -y side, -15 deg about x), all tips at x = 0.075.
# Contacts along the body do not work: the cylinder's top is flat along x and M's middle link
# lands on the near top edge before the tip touches. All four contacts then lie in one plane,
# so only friction resists the weight's pitch torque when a finger explores: the scenario's
# cylinder is short (5 cm) and its limit with the 9 cm one is stated there. Tips from HandModel
# IK; the cylinder's centre is at (0.091, 0, 0.045).
controller:
  type: manipulation
  grip_force: 1.4            # mean planned grip force [N]; with a side finger exploring the
                             # opposite side finger is balanced by T/M friction only (S2, S4)
  # the paper's planner: any three contacts balance in their plane (normal directions: in S4
  # R is left alone against T/M and the resultant PI winds up)
  force_direction: centroid
  force_regularization: 0.01
  min_force: 0.6             # [N]; 0.4: M or F loses contact in S2/S4 under 0.5 cm noise
  explore_force: 0.1         # exploration finger's contact force [N]
  pose_filter_time: 0.03     # vision low-pass [s]
  # as local_controller.yaml: the grip contacts carry the pose between vision frames, vision
  # pulls the position back slowly (0.5 cm noise: 7 gait cycles before the S4 drop vs 1 with a
  # plain 0.3 s low-pass)
  estimator: {tactile: true, position_time: 1.0, orientation_time: 0.03}
  auto_replan: true
  position:
    max_step_rotation: 0.004     # rad per cycle
    max_step_translation: 0.0005 # m per cycle
    rotation_gain: 0.01          # share of the orientation error corrected per cycle
    translation_gain: 0.03
    resultant_p: 100             # N/m: position error -> desired resultant force
    resultant_i: 1000            # N/(m s)
    max_resultant: 1.5           # N
  composite:
    # the side contacts push through the abduction joint: ~900 N/m at the tip (vs ~200 on top);
    # a P term passes every contact bounce straight into the command (0.0008: the noisy
    # large-scale run dropped in S5 once contacts chattered), so mostly integral
    force_p: 0.0003
    force_i: 0.08
    max_force_offset: 0.02
    max_lead: 0.008
    tangent_gain: 3.0
    max_speed: 0.04
  ik: {damping: 0.01, max_iterations: 8, null_gain: 0.05, max_joint_step: 0.2}
  convergence: {position_tolerance: 0.002, force_tolerance: 0.25, dwell: 0.1}
  grasp:
    # fingertip centres where the set contacts are expected (palm frame) [m]
    points:
      T: [0.0750, -0.0096, 0.0093]
      F: [0.0750, 0.0369, 0.0418]
      M: [0.0750, 0.0096, 0.0807]
      R: [0.0750, -0.0335, 0.0606]
    standoff: 0.015
    overshoot: 0.015
    stable_time: 0.3
    release_wait: 0.4
    posture:
      T: [-0.119, 0.204, 0.494, 1.500]
      F: [0.158, 0.296, 1.581, 0.254]
      M: [-0.118, 0.206, 1.149, 0.070]
      R: [-0.163, 0.199, 1.416, 0.190]
