// LocalManipulationController: the low level of the paper (Fig. 3). One tick takes the
// sensed frame, the object pose estimate O, the target O' and a law per finger, and returns
// joint servo targets:
//
//   position planner (eqs. 1-2) ─ Δp_ff (the desired motion of this cycle), Δp_fb (share of O⁻¹O')
//   force planner (Fig. 2)      ─ force direction and magnitude per grip contact, around the
//                                 resultant a PI on the position error asks for (unknown weight)
//   composite / hybrid / position law per finger ─ fingertip command x_cmd
//   damped-least-squares IK per finger, joint limits ─ q_desired
//
// inputs: SensorFrame (q, tactile), O estimate, O' (this and last cycle), FingerAssignment per
// finger. outputs: LocalOutput (q_desired, desired force, force direction, x_cmd per finger).
// Uses the HandModel and the sensed frame only: no object geometry, mass or friction.
#pragma once

#include <array>

#include "core/control/composite_controller.h"
#include "core/control/finger_bound.h"
#include "core/control/finger_ik.h"
#include "core/control/force_planner.h"
#include "core/control/grip_solver.h"
#include "core/control/pose_estimator.h"
#include "core/control/position_planner.h"
#include "core/control/resultant_reach.h"
#include "core/control/servo_force.h"
#include "core/model/hand_model.h"

namespace inhand {

// The hand's own joint servo (the robot's parameters, from the scenario's `hand:`, not the
// object's): each joint is driven by tau = kp (q_des - q) against its damping and its rotor's
// reflected inertia (armature). The tip sees the servo as the stiffness K = kp (J J^T)^-1,
// strongly anisotropic (~200 N/m along the thumb's contact normal, ~900 N/m along the
// others'), and the damping and inertia through the same (J J^T)^-1.
//  - release (`servo_release`): a grip finger turning explorer drops its force to the set
//    force by the depth (f - f_des) / (kp n^T (J J^T)^-1 n) (CompositeController::StartForce).
//  - feedforward (`servo_feedforward`): the hybrid law's tangential reference motion (v_ref,
//    a_ref; with CompositeConfig::slide_accel) is given the torques it needs,
//        q_des = IK(x_cmd) + (damping J+ v_ref + armature J+ a_ref) / kp,
//    so the servo's torque about its IK target is left to the force channel.
// kp 0: unknown, both off.
struct ServoModel {
  double kp = 0.0;        // [N m / rad]
  double damping = 0.0;   // [N m s / rad]
  double armature = 0.0;  // [kg m^2]
};

struct LocalControllerConfig {
  PositionPlannerConfig position;
  ForcePlannerConfig force;
  CompositeConfig composite;
  IkConfig ik;
  PoseEstimatorConfig estimator;
  // the object's weight is unknown: a PI on the vision position error asks the force planner
  // for a resultant force that holds the object where it should be
  double resultant_p = 100.0;   // [N/m]
  double resultant_i = 1000.0;  // [N/(m s)]
  // the bound on |resultant| adapts to the inferred load L (the integral, low-passed with
  // load_time): max(max_resultant, resultant_margin |L|), at most the finger's max_force (one
  // finger alone may have to oppose the load). An integral pressing on the bound raises it by
  // the margin per load_time, so a released weight is taken up within a few load_time.
  double max_resultant = 1.5;     // [N]
  double resultant_margin = 0.0;  // [-]; 0: the bound stays max_resultant
  double load_time = 0.02;        // [s]
  // Load take-up (the release hands the unknown weight over in one step; the vision PI needs
  // ~0.3 s to see it, a 250 g sphere falls 3 cm in 0.1 s). The grip tips' sensed motion (joint
  // angles, every tick) less the motion each was commanded is the object's unexpected velocity
  // v (rigid contacts: the tips move with it); the resultant opposes it, R_d = -resultant_d v,
  // and the integral takes that force over as load within uptake_time:
  //     dI/dt = resultant_i e + R_d / uptake_time,
  // so the damping catches a released weight within a few ticks and the integral holds it
  // once the object stops. v is an EMA over velocity_time. 0 gains: off (the paper's PI).
  double resultant_d = 0.0;     // [N s/m]
  double uptake_time = 0.0;     // [s]; 0: the integral does not take the damping over
  double velocity_time = 0.01;  // [s]
  // Anti-windup by the normals' reach (core/control/resultant_reach.h states the law): the
  // integral (and the resultant) keep, along a direction the grip contacts' sensed normals do
  // not reach, only the friction the grip presses for (span_friction x μ Σ ν_i, μ the assumed
  // cone); along a direction they reach, the whole bound. resultant_span κ: a direction whose
  // share of the normals' scatter is below κ x the main direction's counts as partly reached
  // (w = share / κ). 0: off.
  double resultant_span = 0.0;  // κ [-]
  double span_friction = 1.0;   // φ [-]
  // Noise deadband of the translation feedback. Two loops correct the same position error
  // e = O'.t - O.t on the vision-fed estimate: the force PI above and the position channel's
  // translation feedback (position.translation_gain: the contacts move by that share of e per
  // cycle, ~15/s). What vision's noise leaves in the estimate (σ_e, the estimator's
  // position_noise(): ~0.65 mm per axis at 0.5 cm, 30 Hz, τ 1 s) is a slow wander the
  // feedback follows and the fingers then carry into the object, a translation within the grasp
  // that rolls and turns it (measured with the take-up set on the 0.5 cm noise rows: the
  // integral winds 0.5-0.7 N off its noise-free value, 0.006-0.009 rad RMS against 0.003 noise
  // free; translation_gain 0.01 instead of 0.03 gives 0.004 but drops 250 g). The feedback's
  // translation is scaled by |e|² / (|e|² + (c |σ_e|)²), c = noise_deadband: an error within
  // the noise is corrected slowly (the PI still holds the load), a sag of a released weight
  // (millimetres) at once; exact vision (σ_e = 0) changes nothing. 0: off.
  double noise_deadband = 0.0;  // c [-]
  // Slip (force_planner.h, s_i of G1-G2). A grip contact that sticks stays where it is on the
  // fingertip: the composite law moves the tip with its contact (eq. 2), and the object rolling
  // on the tip moves the point slowly (the rotation's share, ~1 mm/s in the Fig. 8 task). A
  // contact point that runs over the fingertip (the tip link's frame, from the joint angles)
  // faster than slip_speed is sliding on the object: the friction cone of the true µ was left.
  // While it slides its s_i rises at slip_rise per second (at most max_slip), raising that
  // contact's minimum force and the grip level; it relaxes back to 1 with slip_relax_time.
  // The speed is an EMA over slip_filter_time. slip_speed 0: off (s_i = 1).
  double slip_speed = 0.0;         // [m/s]
  double slip_rise = 4.0;          // [1/s]
  double max_slip = 2.0;           // [-]
  double slip_relax_time = 2.0;    // [s]
  double slip_filter_time = 0.02;  // [s]
  // slip_relative: the speed is the contact's slide on the object instead, the gap between
  // where the fingertip's material point at the contact went (joint angles) and where the
  // object's went by the motion the other grip contacts fit (core/control/contact_slip.h): a
  // tip rolling over a sphere moves its contact over the pad without sliding, and a pad sliding
  // along a flat face or an edge keeps its contact where it is on the pad. Needs four grip
  // contacts (fewer: no slip seen). With the grip solver and load_floor the floor is
  // min_force max(s_i, ρ^e) (two reasons for the same floor). Measured in the Fig. 8 task with
  // scenarios/sweeps/grip_solver_heavy.yaml's set: speed 0.0006-0.0008, max 1.3-1.5 keep the
  // rounded box's F off the floor it slid at (grip error 0.213 -> 0.06) and 150-250 g in bounds;
  // the sharp box stays out (/work/helpers/slip_findings.md).
  bool slip_relative = false;
  double normal_filter = 0.2;  // EMA weight of a new contact-normal sample per tick [-]
  // The normal estimate under a noisy tactile point (the sensor states its accuracy σ,
  // TactileReading::point_sigma): the EMA weight is at most the steady-state Kalman gain of a
  // normal that turns on the pad as a random walk of normal_rate [rad/s] seen through samples
  // of angular noise σ / R_tip (R_tip the pad radius): w = (-q + sqrt(q² + 4 q r)) / (2 r),
  // q = (normal_rate dt)², r = (σ / R_tip)². Why: at σ 0.5 mm a sample's normal is off by 2.4°
  // and the weight 0.2 passes most of it; the grip plan follows the noisy normals (the capsule
  // along z never released, M's desired force 0.83-1.18 N) and the lean of a last link reads
  // noise. Exact sensing (σ = 0) leaves normal_filter as it is. 0: off.
  double normal_rate = 0.0;
  // The contact point under the same noise (point_filter, with normal_rate > 0): the point the
  // planners read (the grip's centroid and moments, the finger force bound, the tangential
  // loop, the point the object motion moves) is the sample low-passed in the fingertip frame,
  // where the contact moves only as the pad rolls on the object: the same random walk as the
  // normal's (normal_rate R_tip dt per tick) seen through samples of noise σ, so the same gain
  // (PadWalkGain), uncapped: 1 (the sample) where the sensor is exact. Why: at σ 0.5 mm the
  // grip solver's plan follows the raw points; the capsule along z's desired thumb force jumps
  // 1.5 -> 3.1 N from one tick to the next, the forces never all settle and it is never
  // released.
  bool point_filter = false;
  // The grip solver's moment under uncertain contact points (moment_band; grip_solver.h, S2'):
  // the moment rows hold to within b = g Σ σ_i (g the grip level, σ_i how well contact i's point
  // is known: the stated tactile accuracy, through the point filter's σ sqrt(k / (2 - k)) where
  // it filters with gain k), not exactly. Why: on the capsule along z under 0.5 mm of noise the
  // plan swings between the level and 2-3 times it as the points move by their noise (T's
  // desired force 1.5 <-> 3.5 N from one tick to the next), so the grasp's forces settle late or
  // never. Exact sensing: b = 0, the LP as before.
  bool moment_band = false;
  // ... and among equally good plans (GripSolverConfig's (S1) has many optima where the grasp
  // can put the extra force over its floors on any of several fingers) the one that keeps it
  // where the last plan put it: contact i's cost per newton is 1 - grip_stick f_i / max_force
  // (f_i its last planned force; GripContact::stick). Why: under 0.5 mm of noise the extra
  // 0.3 N of an ellipsoid's grasp hopped between F, M and R from one tick to the next, no
  // finger's force settled and the grasp never released. A tie-breaker, far below the cost of
  // a newton (0.01); like moment_band only where the contact points are uncertain. 0: off.
  double grip_stick = 0.0;
  // grip forces towards the contact centroid (the paper) or along the contact-normal estimate
  bool normal_directions = false;
  // with normal directions: tilt them inside the assumed friction cone (force.mu_min /
  // force.friction_margin) so the grip has no moment about the object centre estimate
  // (core/control/moment_balance.h: flat faces, edges, cylinders)
  bool balance_moments = false;
  // with balance_moments: the tangential parts also carry the resultant the normal forces miss
  // (moment_balance.h, load rows)
  bool balance_load = false;
  double max_lost_time = 0.5;  // a lost contact's last point stays in the force plan [s]
  // Force feedforward. The hand's joint servo gain [N m/rad] (0: unknown, no feedforward).
  // The IK turns a tip step d into the least-norm joint step Jᵀ(J Jᵀ)⁻¹ d, whose servo torque
  // kp Jᵀ(J Jᵀ)⁻¹ d is balanced by the tip force kp (J Jᵀ)⁻¹ d: the tip compliance is
  // J Jᵀ / kp, along the force direction u  c = |Jᵀu|² / kp (contact compliance comes on top,
  // the integral covers it). The composite law's force channel moves its depth by c Δf_des
  // when the desired force changes (CompositeController::ForceChannel): a weight the release
  // hands over, the thumb's 1.9 -> 4.5 N, is then followed in ticks instead of the ~80 ms of
  // the integral against a ~150 N/m finger (Ki 0.08 m/(N s)).
  double servo_kp = 0.0;
  // the same servo as the hand states it (app MakeController), not the block: servo_release,
  // servo_feedforward (ServoModel)
  ServoModel servo;
  bool servo_release = false;      // see ServoModel
  bool servo_feedforward = false;  // see ServoModel
  // The force channel presses through the finger's stiffness. A depth d along u moves the
  // servo targets so that a sticking tip pushes with K u d, K = kp (J Jᵀ)⁻¹ the tip stiffness
  // (the IK's least-norm joint step): not along u where the finger is stiffer one way than
  // another; the sensor reads only the normal part, the rest is friction nobody planned
  // (measured before the release in the Fig. 8 grasp: the thumb's friction 1.7 of 1.85 N,
  // 0.7 with the full correction). The command moves along p = u + s (J Jᵀ u / (uᵀ J Jᵀ u) - u)
  // (the same depth along u); s = 1 gives a force along u for that stiffness model, s the share
  // applied (the IK's damping and null-space pull make the real stiffness differ); 0: off.
  double stiffness_push = 0.0;  // [-]
  // Rolling-aware contact motion. Eq. (2) moves the contact point p as a material point of the
  // object and the tip centre c by the same displacement, so c - p stays fixed in the palm
  // frame while the object turns by R: on a face the tip rolls, the contact runs over the face
  // by about r θ (r the tip radius); on an edge the contact stays and the tip pivots about it,
  // its normal turning by θ against the object. With k = rolling_motion the planner moves the
  // point p + k (c - p) instead of p: at k = 1 the tip centre moves as a material point of the
  // object, c' = p' - r R n (n the sensed normal, tip -> contact), so on a face the contact
  // keeps its place on the object (at an edge that asks the pad to slide round it; measured on
  // the Fig. 8 box, F on the +y top edge, it does not: the tip still pivots). Hand knowledge
  // only (the tip centre from the joint angles); no object geometry. k = 1 is the law, 0: off
  // (the paper's eq. (2) on the contact point).
  double rolling_motion = 0.0;  // k [-]
  // The finger's redundant degree of freedom moves with the object too. The IK places the tip
  // centre and pulls the one joint left over towards the grasp posture, so as the object turns
  // the last link pitches against it (measured on the Fig. 8 box: F's distal link lies along the
  // top edge F holds, 2.1 mm above it; the edge lifts F's tip 3.6 mm at 0.15 rad while the
  // distal joint stays, and the link touches the box at 0.146 rad). With link_motion, while a
  // grip finger manipulates, the IK's null space moves the distal joint (the last link's hinge,
  // hand knowledge: forward kinematics) as a material point of the object, by the same eq. (2)
  // motion as its contact, from where the last command put it: the last link keeps its place
  // against the object as far as the tip target and the finger's reach let it. On the box the
  // near-stretched F (PIP ~straight) cannot lift its distal joint with the edge: with
  // rolling_motion 1 the link's touch comes at the rotation's turning point instead of mid-way
  // (a margin, not a cure). Off: the posture pull.
  bool link_motion = false;
  // Link reaction: a grip finger whose link skin (SensorFrame::link_tactile) senses the object
  // while it manipulates moves from then on, until its manipulation ends, as if fixed to the
  // object: its tip centre and its distal joint as material points of the object (the laws of
  // rolling_motion at k = 1 and of link_motion above, for that finger only). Why: eq. (2) moves
  // the tip without turning it, so the object turns by θ against the finger's last link; where
  // that link lies close along the object (a flat top, an edge: F on the Fig. 8 rounded box,
  // 8 mm edges, its distal link touching at the rotation's peak) the object turns into it, the
  // pad unloads and the grip error grows (0.213 of desired). Moving that finger with the object
  // keeps the link where it was against it (the rounded box: grip error 0.063, RMS 0.0035 rad).
  // It is not the default for every finger: where nothing touches a link (spheres, cylinders),
  // the tip rolls as the paper's eq. (2) says, and fixing it to the object asks it to slide
  // (both keys for every finger: the Fig. 8 cylinder 0.0062 -> 0.0193 rad). Sensed only: the link
  // skin's contact flag. false: off.
  bool link_reaction = false;
  // Link lean: the link reaction's latch taken before any touch, from the grasp as sensed.
  // When the grasp starts carrying the object (no grip finger carried it the tick before) and a
  // grip finger's last link leans over its contact's tangent plane (the distal joint d no
  // farther from that plane than the tip centre c: (c - d)·n < 0, n the sensed normal into the
  // object), every grip finger moves as if fixed to the object (link_reaction's law) until its
  // manipulation ends. Why: the plane through the
  // contact normal to n separates the pad from a convex object, so a link parallel to it keeps
  // only the pad's margin over the link (R_tip - r_link, 2.5 mm on this hand) wherever the
  // surface runs flat along the finger; eq. (2) then moves the tip with the object and leaves
  // the distal joint where the posture pull keeps it, and the object turns into the link (F on
  // the sharp box's edge: -0.3 mm at the grasp, its link touching at 0.14 rad, the run stuck at
  // 0.228 rad RMS). A surface flat along the finger does not roll under the pad as eq. (2)
  // assumes, so the grasp is carried as one rigid body: every finger, not only the leaning one
  // (F and R alone, at the edge of their reach, cannot follow: 0.074 rad RMS, the links
  // touching; all four: 0.0027). A finger pointing into the object keeps eq. (2) (at the grasp:
  // the spheres +1.1..+3.8 mm, the Fig. 8 cylinder +0.8, the 8 mm rounded box +0.3). A finger
  // rejoining a carrying grasp (after a replan) is not judged: its lean then comes from the
  // failure being recovered (-4.4 mm on the 6 mm rounded box lost about y; latching there
  // turned three out-of-bounds rows of the axis matrix into drops). Sensed only: the tactile
  // point, the joint angles, the hand's own kinematics. false: off.
  bool link_lean = false;
  // The grip by friction feasibility (core/control/grip_solver.h): each grip contact's full
  // force vector from the LP (S1)-(S5) on the sensed normals, the resultant R above and the
  // load's moment (ô - c) x R about the contacts' centroid (ô the object centre estimate: the
  // unknown load acts at the object), inside the assumed cone force.mu_min /
  // force.friction_margin, normal parts in [min_force s_i, max_force], mean >= grip_force x
  // the mean s_i. The finger presses along f_i / |f_i| until its sensed (normal) force reads
  // n_i·f_i. A grasp the cones cannot balance is `saturated` (the least-residual forces).
  // Replaces directions, moment/load balance and magnitudes of the force planner; off: the
  // planner (G1-G2).
  bool grip_solver = false;
  int grip_edges = 4;  // sides of the friction pyramid [-]
  // The tangential force loop (core/control/servo_force.h states the law): a grip contact's
  // planned force f_i = ν_i u_i / (u_i·n_i) (the grip solver: the full vector inside the
  // assumed cone) is delivered in full. The force channel presses along the sensed normal n_i
  // to the tactile reading ν_i, and the friction part (I - n nᵀ) f_i is closed on the joint
  // servo's force estimate (J_c J_cᵀ)⁻¹ J_c kp (q_s - q) by a tangential offset of the command,
  // at tangential_gain [1/s] through the tip compliance J Jᵀ / kp, bounded by
  // tangential_max_offset. The weight the plan puts on friction is then commanded friction, not
  // the position channel's lead through the stiffness. Needs the hand's servo gain (servo.kp);
  // 0: off (the tangential part is whatever the position channel presses).
  // Not the default: screened on the Fig. 8 object rows with the grip solver and its load
  // take-up (scenarios/sweeps/grip_solver_heavy.yaml's set), the best part (internal, gain 20)
  // holds 50, 150 and 250 g and the capsule along x within the matrix's bounds but drops 200 g
  // and leaves the box and rounded box turned (RMS 0.12 / 0.06 rad: the set's own failure at
  // the rotation's peak, the thumb asked its cap for a 50 g box); closing everything (all)
  // holds 200 g at gain 1 but drops 250 g; at gain 20 it tracks the 50 g sphere at 0.16 rad.
  double tangential_gain = 0.0;         // k_t [1/s]
  double tangential_max_offset = 0.01;  // [m]
  // what the loop closes of the tangential errors (servo_force.h): by default the resultant
  // and the squeeze, the moment about the object centre estimate left to the stiffness
  TangentialPart tangential_part = TangentialPart::kForce;
  // When the loop runs. The release relief (`tangential_grasp_only`): only while the hand has
  // no object target yet (the approach and the grasp, the human holding the object; the target
  // comes with the release request, or with the hold), then each finger's offset δ stays and
  // fades with tangential_hold_time (0: at the loop's own rate, 1/tangential_gain).
  // Why: before the release the fingers press the object against the human's hold with forces
  // nobody planned, and the release lets them go (the jump along +x). Measured in the Fig. 8
  // grasp (150 g, the grip_solver_heavy set, true pad forces): the four pads' net force on the
  // object before the release is +0.42 N along x, the thumb's friction +0.77 N (its cone 0.40),
  // which is mostly that net force and a moment about the centre (the thumb's friction at the
  // bottom of the sphere), not a squeeze: closing the errors during the grasp leaves the
  // thumb's 0.68 N with `internal`, 0.31 N with `force` and 0.01 N with `all`. It is held in
  // the command, not in the pads: stopping the loop at the release request brings the thumb
  // back to 0.67 N within 20 ms (the offset fading at the loop's 50 ms). So the relief is only
  // a relief if the offset stays. Not a default: the rows it was screened on
  // (scenarios/sweeps/grip_solver_heavy.yaml's set, /work/helpers/anchor_findings.md).
  bool tangential_grasp_only = false;
  double tangential_hold_time = 0.0;  // [s]
  // The solver's floor follows the sensed load. The solver plans each contact's friction
  // inside the assumed cone, but a finger is closed on its sensed (normal) force only: the
  // friction a contact really carries is set by the fingers' stiffness and the position
  // channel's leads, not by the plan, and a contact the plan leaves at its floor while the load
  // grows is the first to reach the object's true cone (measured at 200 g in the Fig. 8 grasp:
  // F, M and R at 0.6 N each carried 0.58-0.60 N of friction, µ 1.0, slid, and the sphere
  // began to rock about y on the way back). The inferred load L (the resultant integral,
  // low-passed) is compared with the friction the light grip carries in the assumed cone,
  // C = μ n g (μ = force.mu_min / force.friction_margin, n the planned grip contacts,
  // g = force.grip_force): ρ = |L| / C, and each contact's floor becomes
  //     min_force s_i max(1, ρ)^e,        e = load_floor.
  // ρ <= 1 (the light grip's friction can hold the load: every light object) changes nothing.
  // e is a measured compromise, not a derived one: in this grasp each newton an upper finger
  // presses adds 0.8-0.97 N downward that only the thumb's capped normal force lifts, so a
  // floor proportional to the load (e = 1) drops 250 g (F, M, R at 1.5 N against the thumb's
  // 4.35 N), e = 0 leaves 200 g sliding, e = 0.5 holds 150, 200 and 250 g (gate findings).
  // 0: off (the floor is min_force s_i).
  double load_floor = 0.0;  // [-]
  // Never ask a finger more than it can deliver (core/control/finger_bound.h states the law).
  // Each grip contact's normal force is bounded by what its finger can press in its present
  // posture: the servos' effort limit (the hand's spec, the URDF's `effort`) through the contact
  // point's Jacobian, and the force channel's deepest command (composite.max_force_offset)
  // through the servo's tip stiffness (servo.kp), each along the sensed normal with the assumed
  // cone's friction (force.mu_min / force.friction_margin); finger_bound is the share of that
  // bound planned (0: off, every finger bounded by force.max_force alone). The force planner's
  // bounded least squares and the grip solver's (S4) take it per contact, so a finger at its
  // bound leaves the rest of the resultant to the others.
  // Measured before (Fig. 8 task on a 6 x 5 x 4.4 cm ellipsoid): the planner asked the thumb
  // 3.5 N from the release on, it delivered 2.34 N (grip error 0.335), the depth at its bound.
  double finger_bound = 0.0;  // [-]
  // Anti-windup of the resultant PI for a finger at its bound: while a finger's bound limits
  // the plan, the part E of the resultant the bounds leave undelivered (ForcePlan::undelivered,
  // the grip solver's R - Σ f_i or the planner's friction load beyond μ Σ f_i, against the same
  // plan without the bounds) is not integrated further (the integral's step along E is dropped)
  // and is taken back out of the integral within finger_bound_windup [s] (back-calculation:
  // dI/dt = K_i e - E / finger_bound_windup), so the resultant asked for stays one the bounded
  // fingers can press. What the assumed cone alone cannot deliver is left to the integral: the
  // object's true friction carries more (measured: taking that out too drops the 250 g sphere
  // under the grip solver's set, its plan saturated at the thumb's cap). 0: no anti-windup.
  // Only with finger_bound.
  double finger_bound_windup = 0.05;  // [s]
};

// the law of a finger is the DMPL primitive driving it (PrimitiveKind, core/common/types.h)
struct FingerAssignment {
  PrimitiveKind law = PrimitiveKind::kNone;
  Vec3 goal = Vec3::Zero();   // position and hybrid laws: fingertip centre goal, palm frame
  double force = -1.0;        // composite: < 0 planned, else fixed; hybrid: the set force [N]
  bool manipulating = false;  // the object motion moves this finger's contact
};

// The EMA weight of a new contact-normal sample (LocalControllerConfig::normal_rate):
// normal_filter, or below it the steady-state Kalman gain of the normal's random walk
// (normal_rate dt per tick) seen through a sample's angular noise point_sigma / tip_radius;
// normal_filter where the sensor is exact (point_sigma 0) or normal_rate is 0.
double NormalFilterWeight(double normal_filter, double normal_rate, double point_sigma,
                          double tip_radius, double dt);
// The steady-state Kalman gain of a contact that walks over the pad at normal_rate [rad/s]
// (normal_rate tip_radius dt per tick) seen through samples of noise point_sigma:
// (-q + sqrt(q² + 4 q r)) / (2 r), q = (normal_rate dt)², r = (point_sigma / tip_radius)²;
// 1 where the sensor is exact or normal_rate is 0.
double PadWalkGain(double normal_rate, double point_sigma, double tip_radius, double dt);

struct ObjectTarget {
  bool active = false;
  Pose estimate = Pose::Identity();  // O
  Pose target = Pose::Identity();    // O'(t)
  Pose previous = Pose::Identity();  // O'(t - dt): the feedforward step is previous⁻¹ target
  // a rotation about `axis` (unit, palm frame; zero: none): the orientation error off it is
  // corrected with `off_axis_gain` (PositionPlanner::Feedback)
  Vec3 axis = Vec3::Zero();
  double off_axis_gain = 0.0;
  // the grip fingers' direction carry (CompositeConfig::direction_time) this tick; < 0: the
  // composite config's
  double direction_time = -1.0;
};

struct FingerOutput {
  PrimitiveKind law = PrimitiveKind::kNone;
  Vec3 x_cmd = Vec3::Zero();
  Vec3 direction = Vec3::Zero();  // force direction on the object (composite, hybrid)
  double force_desired = 0.0;
  double ik_residual = 0.0;
};

struct LocalOutput {
  JointVector q_desired = JointVector::Zero();
  std::array<FingerOutput, kNumFingers> finger{};
  ForcePlan plan;
};

class LocalManipulationController {
 public:
  // keeps its own copy of the model
  LocalManipulationController(const HandModel& model, const LocalControllerConfig& config);
  LocalManipulationController(const LocalManipulationController&) = delete;
  LocalManipulationController& operator=(const LocalManipulationController&) = delete;

  // starts from the sensed posture: q_desired = q, every law in hold
  void Reset(const SensorFrame& frame);
  // the posture the IK null space pulls towards (a comfortable grasp)
  void SetPosture(const JointVector& q) { posture_ = q; }
  // the object pose estimate from this frame: vision fused with the contacts of the fingers
  // that were in composite (grip) control last tick. Call before Step; false until vision
  // has given a first pose.
  bool UpdateEstimate(const SensorFrame& frame);
  const Pose& estimate() const { return estimator_.pose(); }
  const PoseEstimator& estimator() const { return estimator_; }
  // @pre frame.t >= the previous frame's t
  LocalOutput Step(const SensorFrame& frame, const ObjectTarget& object,
                   const std::array<FingerAssignment, kNumFingers>& assignment);

  // measured fingertip centre and the best known contact point of a finger
  const Vec3& tip(Finger f) const { return tip_[Index(f)]; }
  const Vec3& contact_point(Finger f) const { return contact_[Index(f)]; }
  bool has_contact_point(Finger f) const { return contact_time_[Index(f)] > -1e299; }
  const Vec3& normal(Finger f) const { return normal_[Index(f)]; }
  const FingerLawState& law_state(Finger f) const { return state_[Index(f)]; }
  // s_i of the grip law (1: no slip seen) and the contact's speed over the fingertip [m/s]
  double slip(Finger f) const { return slip_[Index(f)]; }
  double slip_speed(Finger f) const { return slip_speed_[Index(f)]; }
  // ρ = |L| / (μ n g) of the load floor (LocalControllerConfig::load_floor; 0 when off)
  double load_ratio() const { return load_ratio_; }
  // the resultant PI's integral (the inferred load) [N]
  const Vec3& resultant_integral() const { return resultant_integral_; }
  // the tangential loop's offset δ of a finger (servo_force.h) [m]
  const Vec3& tangent_offset(Finger f) const { return tangent_offset_[Index(f)]; }
  // the last plan's bound on a grip finger's normal force (finger_bound; < 0: none) [N] and the
  // part of the resultant its bounds left undelivered (finger_bound_windup) [N]
  double force_bound(Finger f) const { return force_bound_[Index(f)]; }
  const Vec3& undelivered() const { return undelivered_; }
  const LocalControllerConfig& config() const { return config_; }
  const HandModel& model() const { return model_; }

 private:
  // the fingers' link frames and tip Jacobians at the sensed joint angles q: one forward
  // kinematics pass per reading, shared by the estimator, the contacts, the slip detector and
  // the force channel (UpdateEstimate and Step see the same frame)
  void UpdateKinematics(const JointVector& q);
  void UpdateContacts(const SensorFrame& frame, double dt);
  void UpdateSlip(const SensorFrame& frame, double dt);
  bool LinkLeans(const SensorFrame& frame, int i) const;  // link_lean's test (the .cc states it)
  void UpdateVelocity(const SensorFrame& frame,
                      const std::array<FingerAssignment, kNumFingers>& assignment, double dt);
  // the tangential loop's contacts and their errors (servo_force.h), this tick's plan
  void TangentialErrors(const SensorFrame& frame,
                        const std::array<FingerAssignment, kNumFingers>& assignment,
                        const ForcePlan& plan, const std::array<int, kNumFingers>& slot,
                        std::array<bool, kNumFingers>* active,
                        std::array<Vec3, kNumFingers>* error) const;
  // the joint servo's tip stiffness along unit u, kp u^T (J J^T)^-1 u, J the tip Jacobian
  // [N/m]; 0 unknown
  double ServoStiffness(const TipJacobian& J, const Vec3& u) const;
  ForcePlan PlanForces(const SensorFrame& frame,
                       const std::array<FingerAssignment, kNumFingers>& assignment,
                       const Vec3& resultant, std::array<int, kNumFingers>* slot);
  // the plan of these contacts (grip solver, moment balance, force planner)
  ForcePlan PlanContacts(std::vector<PlannedContact> contacts, const Vec3& resultant,
                         const std::array<int, kNumFingers>& slot) const;
  // what finger f can press on its contact now (finger_bound), < 0 unknown [N]
  double ForceBound(Finger f, const SensorFrame& frame) const;
  // the plan of `contacts` by the grip solver (grip_solver); invalid with < 2 adjustable
  ForcePlan SolveGrip(const std::vector<PlannedContact>& contacts, const Vec3& resultant) const;
  // the bounds of the resultant by the grip normals' reach (resultant_span)
  ResultantReach Reach(const SensorFrame& frame,
                       const std::array<FingerAssignment, kNumFingers>& assignment) const;
  // ρ of the load floor from the load L and this tick's grip contacts
  void UpdateLoadRatio(const SensorFrame& frame,
                       const std::array<FingerAssignment, kNumFingers>& assignment);

  const HandModel model_;
  LocalControllerConfig config_;
  PositionPlanner position_planner_;
  ForcePlanner force_planner_;
  GripSolver grip_solver_;
  CompositeController composite_;
  FingerIk ik_;
  PoseEstimator estimator_;

  JointVector q_des_ = JointVector::Zero();
  JointVector posture_ = JointVector::Zero();
  // the distal joint at q_des_'s finger slice distal_q_ (the last IK solve's, FingerIk's
  // IkResult::distal), for the link target: no chain pass while the command is the IK's own
  std::array<Vec3, kNumFingers> distal_{};
  std::array<FingerJoints, kNumFingers> distal_q_{};
  std::array<bool, kNumFingers> distal_valid_{};
  std::array<FingerLawState, kNumFingers> state_{};
  std::array<PrimitiveKind, kNumFingers> law_{};
  std::array<Vec3, kNumFingers> tip_{}, contact_{}, normal_{}, direction_{};
  // UpdateKinematics: the sensed link frames and tip Jacobians, and the q they are for
  std::array<HandModel::LinkFrames, kNumFingers> frames_{};
  std::array<TipJacobian, kNumFingers> jacobian_{};
  JointVector kinematics_q_ = JointVector::Zero();
  bool kinematics_valid_ = false;
  std::array<double, kNumFingers> contact_time_{};
  // point_filter: the filtered contact point in the fingertip frame, and whether it has one
  std::array<Vec3, kNumFingers> pad_point_{};
  std::array<bool, kNumFingers> pad_point_valid_{};
  std::array<double, kNumFingers> contact_sigma_{};  // how well contact_ is known [m]
  std::array<double, kNumFingers> planned_force_{};  // last plan's magnitude per finger [N]
  Vec3 resultant_integral_ = Vec3::Zero();
  Vec3 load_ = Vec3::Zero();  // the inferred load L
  double load_ratio_ = 0.0;   // ρ
  std::array<double, kNumFingers> force_bound_{};
  Vec3 undelivered_ = Vec3::Zero();        // E of the last plan
  Vec3 bound_undelivered_ = Vec3::Zero();  // ... of this tick's, while planning
  // load take-up: last tick's tips of the grip fingers in contact, the displacement each was
  // commanded, and the object's unexpected velocity v (EMA)
  std::array<Vec3, kNumFingers> tip_last_{}, commanded_{};
  std::array<bool, kNumFingers> gripping_{};
  // link_lean: the finger's last link leaned as it started carrying; it carried last tick
  std::array<bool, kNumFingers> leans_{}, was_carrying_{};
  std::array<bool, kNumFingers> rigid_{};  // link_reaction's latch
  int grip_set_ = 0;  // bit i: finger i under the composite law (a grip role) last tick
  Vec3 velocity_ = Vec3::Zero();
  // slip: the contact point in the tip link's frame last tick, its speed there (EMA), s_i
  std::array<Vec3, kNumFingers> tip_point_{};
  std::array<Vec3, kNumFingers> slip_point_{};  // and in the palm frame
  std::array<bool, kNumFingers> tip_point_valid_{};
  std::array<double, kNumFingers> slip_speed_{}, slip_{};
  // tangential force loop: the servo targets sent last tick (q_s) and each finger's offset δ
  JointVector q_servo_ = JointVector::Zero();
  std::array<Vec3, kNumFingers> tangent_offset_{};
  double last_t_ = 0.0;
};

}  // namespace inhand
