# The local manipulation controller and the grasp of the paper's set-ups (Fig. 3, Fig. 5),
# shared by the fig* scenarios: set contact points around the place the human holds the object
# (centre (0.085, 0, 0.055)), gains and limits. Scenarios include this file and add tasks.
controller:
  type: manipulation
  grip_force: 1.0            # mean planned grip force [N]
  force_direction: normal    # along the tip-geometry contact normal (centroid: the paper's)
  # the normals tilted inside the assumed cone (mu_min / friction_margin) so the grip has no
  # moment about the object centre (core/control/moment_balance.h): on flat faces the normals
  # do not meet (box, capsule along x: RMS 0.026 / 0.037 rad without, 0.0025 / 0.0034 with)
  moment_balance: true
  force_regularization: 0.01
  # grip law (core/control/force_planner.h, G1-G2): the friction coefficient assumed for any
  # object, the margin on its cone, the most a finger is asked to press [N]
  mu_min: 0.4
  friction_margin: 1.5
  max_force: 4.5
  # the grip by friction feasibility (core/control/grip_solver.h): each grip contact's full
  # force inside the assumed cone, the forces summing to the resultant the position PI asks
  # for (the unknown load) with no moment about the object centre estimate; the thumb carries a
  # weight and F, M, R stay near their floor. The floor follows the sensed load (load_floor e:
  # min_force max(1, rho)^e, core/control/local_controller.h); the force channel moves the
  # command along the finger's stiffness (stiffness_push) and by its compliance times the
  # desired force's change (servo_kp, the hand's 2 N m/rad). With the take-up below it holds
  # 150-250 g (the planner of the paper's G1-G2 dropped them: docs/status.md, "the heavy rows")
  grip_solver: true
  load_floor: 0.5
  stiffness_push: 1
  servo_kp: 2
  # no grip contact below this [N]: light contacts slip first (stick-slip chatter on the
  # side fingers) and give the least torque about the thumb-middle axis
  min_force: 0.6
  explore_force: 0.1         # exploration finger's contact force [N]
  # the contact-normal estimate under a noisy tactile point (core/control/local_controller.h,
  # normal_rate): the EMA weight is the Kalman gain of a normal turning on the pad at 1 rad/s
  # (five times the Fig. 8 task's peak rate) seen through the point accuracy the sensor states;
  # at 0.5 mm the local matrix 27 -> 29 / 31 (2 rad/s: 28); exact sensing: no change
  normal_rate: 1.0
  # the contact point the planners read, low-passed on the pad with the same gain
  # (local_controller.h, point_filter): at 0.5 mm the local matrix 29 -> 31 / 31 (the capsule
  # along z released, the box held); exact sensing: the sample itself, no change
  point_filter: true
  # where the points are uncertain the grip solver balances the moment only to within what
  # they tell (moment_band) and keeps the extra force where it was among equally good plans
  # (grip_stick, a tie-breaker; both in local_controller.h): the plan stops swinging with the
  # noise. At 0.5 mm the local matrix over seeds 1-3 92 / 93 rows (91 with the filter alone);
  # exact sensing: no change
  moment_band: true
  grip_stick: 0.01
  # a grip finger whose link skin touches the object while it manipulates moves with the
  # object from then on (core/control/local_controller.h, link_reaction): the object turning
  # into a finger's last link (F on the rounded box: grip error 0.213) no longer unloads its pad
  # (0.063); where no link touches (every paper scenario) nothing changes
  link_reaction: true
  # a grip finger that starts manipulating with its last link leaning over its contact's
  # tangent plane (the distal joint no farther from it than the tip centre: a surface flat
  # along the finger, F and R on the sharp box's edges) carries the whole grasp as fixed to the
  # object from the start (local_controller.h, link_lean): the sharp box stuck at 0.228 rad RMS
  # -> 0.0027; every finger that points into its object (spheres, cylinders, the rounded box)
  # keeps eq. (2)
  link_lean: true
  # object pose estimate (core/control/pose_estimator.h): the rolling fingertips carry it
  # between vision frames; vision pulls the position back slowly (1 s: vision's noise is
  # position noise) and the orientation by a per-axis Kalman gain on the accuracy vision states
  # (orientation_sigma here would override it); the share of a rotation the contacts miss (the
  # object spinning about the thumb's and M's normals, ~0.3 rad about z per rad about x) is
  # learned as the carry bias G (prior 0.2 per entry), the drift grows with the rotation the
  # contacts carry (0.05 of it) over a random walk of 0.002 rad/sqrt(s), the innovation's mean
  # over 0.3 s checked at 3 sigma; exact vision is taken at once (none of this runs)
  estimator:
    {tactile: true, rolling: true, position_time: 1.0, orientation_time: 0.0,
     orientation_drift: 0.002, innovation_time: 0.3, innovation_bound: 3.0,
     carry_bias: 0.2, carry_drift: 0.05}
  auto_replan: true
  position:
    max_step_rotation: 0.004     # rad per cycle
    max_step_translation: 0.0005 # m per cycle
    rotation_gain: 0.08          # share of the orientation error corrected per cycle
    translation_gain: 0.03
    resultant_p: 100             # N/m: position error -> desired resultant force
    resultant_i: 1000            # N/(m s)
    max_resultant: 4             # N
    # load take-up: the resultant also opposes the object's unexpected motion seen at the grip
    # tips (N s/m, over uptake_time), so a weight the human hands over is taken in ticks
    resultant_d: 20
    uptake_time: 0.05
    # translation feedback scaled by |e|^2 / (|e|^2 + (c sigma_e)^2), sigma_e the noise the
    # estimator states vision leaves in its position: with the take-up the feedback otherwise
    # follows the 0.5 cm noise's wander (the noisy Fig. 8 sphere 0.0060 rad RMS, with it 0.0035);
    # exact vision: no change
    noise_deadband: 2
  composite:
    # mostly integral: the P term turns contact bounces into command steps (0.002 / 0.04: the
    # cylinder's M grip-force error 0.22 of desired; 0.0005 / 0.08: 0.12)
    force_p: 0.0005
    force_i: 0.08
    max_force_offset: 0.06       # m: how deep the force channel may press (the heavy grip's thumb)
    max_lead: 0.008
    tangent_gain: 3.0
    max_speed: 0.04
  ik: {damping: 0.01, max_iterations: 8, null_gain: 0.05, max_joint_step: 0.2}
  convergence: {position_tolerance: 0.002, force_tolerance: 0.25, dwell: 0.1}
  grasp:
    # fingertip centres where the set contacts are expected (palm frame) [m]
    points:
      T: [0.0972, 0.0, 0.0201]
      F: [0.0813, 0.0221, 0.0845]
      M: [0.0760, 0.0, 0.0909]
      R: [0.0813, -0.0221, 0.0845]
    standoff: 0.015
    overshoot: 0.015
    stable_time: 0.3
    release_wait: 0.4
    # the position feedback takes up the weight from the release request on (a 100 g sphere
    # sagged 2.5 cm at the release and tracked with 0.019 rad RMS; held from the request 0.003)
    hold_from_request: true
    posture:
      T: [0.0, 0.356, 0.460, 0.505]
      F: [0.314, 0.430, 0.598, 0.632]
      M: [0.0, 0.355, 0.653, 0.691]
      R: [-0.314, 0.430, 0.598, 0.632]
