# The grasp of the finger-gait scenarios (paper Fig. 4, Fig. 9, Fig. 10, large-scale rotation):
# the local manipulation controller of local_controller.yaml with a grasp in which ANY three
# fingers hold the object against gravity (-z), so each finger in turn may explore.
#
# The four set contacts lie on one great circle of the object in the palm's y-z plane (normals
# +-y, +-z, the "cross"): T below, M on top, F on the +y side, R on the -y side. Three contact
# points then always span a plane that contains gravity (z) and the rotation axis (x) is its
# normal, so the centroid force plan of any three grip fingers balances in that plane; with T
# exploring, F and R squeeze laterally and friction carries the weight. In the fig10 layout of
# local_controller.yaml, F, M and R all touch the top: with T at 0.1 N nothing holds the object.
#
# Workspace: a rotation step moves the three grip contacts with the object (eq. 2), the
# explorer slides back to its comfortable contact; over a cycle each finger is carried three
# steps before it slides back. The set points below are the cross itself; the controller turns
# them to the comfortable contacts of the gait task it will run (core/task/gait_plan.h: about
# +x by 10 deg steps every finger sits -15 deg about x from the cross, so it works in -15..+15
# deg around it; other axes give other contacts and finger orders).
# Object centre (0.085, 0, 0.05), contacts at r + tip radius = 0.037 m from it.
# Tip targets and postures: IK on the HandModel (scratch program, see the issue 4 note).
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
  # the contact normal and point under a noisy tactile point, weighted by the accuracy the
  # sensor states (core/control/local_controller.h, normal_rate, point_filter): at 0.5 mm the
  # gait object matrix 13 / 12 / 13 -> 14 / 15 / 15 of 17 at seeds 1-3; exact sensing: no change
  normal_rate: 1.0
  point_filter: true
  pose_filter_time: 0.03     # vision low-pass [s]
  # as local_controller.yaml: the grip contacts carry the pose between vision frames, vision
  # pulls the position back slowly (0.5 cm noise: 7 gait cycles before the S4 drop vs 1 with a
  # plain 0.3 s low-pass). Unlike it, the sensed contact points carry the pose (rolling:
  # false) and exact vision is low-passed 0.03 s; the orientation noise model of before
  # (d 0.03, no drift detection) stays with them. With the local controller's estimator
  # (rolling fingertips, vision taken at once) contingency_push_far dropped the sphere until
  # composite.max_retract_speed; now it holds (18 of 18 perturbed runs); the gait matrices
  # with it are not measured yet
  estimator:
    {tactile: true, position_time: 1.0, orientation_time: 0.03, rolling: false,
     orientation_drift: 0.03, innovation_time: 0}
  auto_replan: true
  position:
    max_step_rotation: 0.004     # rad per cycle
    max_step_translation: 0.0005 # m per cycle
    # share of the orientation error corrected per cycle. 0.04 would halve the gait runs'
    # orientation error (Fig. 10 RMS 0.023 -> 0.013 rad) and the z gait's drift off its axis
    # (+z seeds 1-2: 0.173, 0.147 -> 0.087, 0.087 rad; (1,1,0) seed 1 0.099 -> 0.074), and
    # contingency_push_far holds at it now (composite.max_retract_speed), but the 150 g
    # sphere and the ellipsoid of the gait object matrix drop (0.03: the 150 g sphere drops,
    # +z drift 0.100, 0.096; 0.02: both hold, +z drift 0.122, 0.111)
    rotation_gain: 0.01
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
    # free motion and re-approach (0.08: contingency_push_far dropped until max_retract_speed;
    # holds now, 18 of 18 perturbed runs; the gait matrices with it are not measured)
    max_speed: 0.04
    # the force channel backs a grip finger off at most 0.1 m/s: contingency_push_far's push
    # pressed R and T with 6-8 N against 1.5 N and the integral (0.08 m/(N s)) backed them off
    # at ~0.4 m/s, 1.2 cm in the 30 ms push; the sphere went 3 cm, took F and M off and the
    # two left (T below, R beside it) held it by chance: 4 of 18 perturbed runs (rotation_gain
    # 0.005-0.04 x push at 2.4/2.5/2.6 s) held, 18 of 18 with this bound (0.04 too; 0.2: 15)
    max_retract_speed: 0.1
    # the explorer slides back ~2 cm per period: at 3/s and 4 cm/s that alone took 0.75 s, the
    # longest part of a period (gait_sphere about +x at 0.3 rad/s: 0.12 -> 0.25 rad/s with
    # these and the rotate task's 0.05 s guard dwell)
    tangent_gain: 10.0
    slide_speed: 0.08
  # rotate tasks: the guards (explorer let go, re-grip settled) hold 0.03 s (the forces settle
  # within ~0.03 s of a switch, gait_sphere traces), and the others turn once the explorer is
  # within 0.15 N of its 0.1 N (core/task/gait_plan.h, GaitLimits)
  # gait.off_axis_gain (0: off) would correct the orientation error OFF the commanded axis (a
  # regrip's push rolls the object a few degrees) faster than rotation_gain's 0.01. At 0.07 the
  # sphere's axis matrix tilts <= 0.099 rad (+z 0.17 without), but the 150 g sphere and the
  # ellipsoid then drop (at 0.04 too) and the 9 cm cylinder drops at noise seed 4: left off
  # grip_stall_time: a re-grip whose force has stopped rising for 0.2 s (at >= min_force) has
  # settled as far as it will: large_scale_cylinder_x's thumb pressed 2.3 of its planned 3.4 N
  # (the composite law's force offset at its bound) and A12 waited for the 3 s action timeout
  # rotate tasks explore the opposite fingers (T-M, F-R) in consecutive periods, T before M,
  # about axes where the four contacts do not all go round one circle (gait.pair_order, on;
  # gait.circle_angle 30 deg, gait.down the weight's palm direction, -z): +z's travel order
  # R F M T tilted the sphere 0.14-0.17 rad off its axis (M's re-grip and T's let-go rolling
  # it the same way within 0.2 s), R F T M 0.08-0.10. About x the travel order stays (R M F T):
  # there every pair order drops the 150 g sphere
  # transition_off_axis_gain: during a let-go or a re-grip (the actions where the force plan's
  # directions jump as the grip set changes and the sphere rolls) the error off the commanded
  # axis is corrected at 0.03 per cycle instead of rotation_gain's 0.01; the rotate actions
  # keep 0.01. With the pair order above, the axis matrix's worst tilt (+x, -x, -z: 0.103-0.114)
  # falls to 0.049-0.091 rad over the 35 runs at 0.36-0.41 rad/s, the gait object matrix holds
  # 17 of 17; at 0.05 the 6 cm capsule along y and the 9 cm cylinder's noise seed 2 drop
  gait: {guard_dwell: 0.03, release_band: 0.15, off_axis_gain: 0, grip_stall_time: 0.2,
         transition_off_axis_gain: 0.03}
  ik: {damping: 0.01, max_iterations: 8, null_gain: 0.05, max_joint_step: 0.2}
  convergence: {position_tolerance: 0.002, force_tolerance: 0.25, dwell: 0.1}
  grasp:
    # fingertip centres where the set contacts are expected (palm frame) [m]
    points:
      T: [0.0937, 0.000932, 0.010501]
      F: [0.0694, 0.035838, 0.051014]
      M: [0.0855, 0.000980, 0.081429]
      R: [0.0694, -0.033950, 0.051056]
    standoff: 0.015
    overshoot: 0.015
    stable_time: 0.3
    release_wait: 0.4
    posture:
      T: [-0.090, 0.198, 0.370, 1.100]
      F: [0.193, 0.363, 1.214, 1.107]
      M: [-0.117, 0.578, 0.308, 0.873]
      R: [-0.188, 0.131, 1.369, 0.523]
