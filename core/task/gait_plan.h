// GaitPlan: the finger gait of the regrasp planner (paper §II.C, Fig. 4) derived from a rotation
// the user commands in the palm frame, {axis, angle, rate}, instead of one fixed layout.
//
// In one gait period a finger explores and slides back to its comfortable contact, then it is
// carried by the other fingers' rotation steps until it explores again: over a cycle of four
// periods every finger sweeps [c, c + 3 s] about the axis (c its comfortable contact angle, s
// the step). What the hand can reach about the commanded axis therefore sets the plan:
//
//   - each finger's reachable range [lo, hi] about the axis: its grasp tip rotated about the
//     grasp centre stays inside the finger's joint limits (IK on the HandModel, from the grasp
//     posture) with the contact on the pad, clear of the distal link; searched outwards from
//     the grasp;
//   - the step s: the narrowest range holds three steps, at most `max_step`;
//   - each comfortable contact c: the finger's sweep centred on its grasp contact, shifted
//     inside its reach where the reach ends sooner on one side;
//   - the finger order: against the travel about the axis (the exploring finger slides back
//     towards the finger behind it), starting with R as the paper does: about +x that is the
//     paper's R, M, F, T (S2, S3, S4, S5);
//   - the number of rotation steps and their duration from the angle and the mean rate.
//
// inputs: the HandModel, the grasp tips (palm frame), the centre they surround, the posture,
// the command. outputs: the plan. Pure kinematics: nothing about the object but the centre the
// set contacts surround; no MuJoCo.
#pragma once

#include <array>

#include "core/model/hand_model.h"

namespace inhand {

// what the user asks for: rotate `angle` about `axis` (palm frame, any direction; the sign of
// the angle or of the axis gives the sense) at a mean `rate`
struct RotationCommand {
  Vec3 axis = Vec3::UnitX();
  double angle = 2 * M_PI;  // [rad], may exceed 2 pi
  double rate = 0.3;        // mean rate over the whole rotation [rad/s]
  double step = 0.0;        // > 0: a fixed rotation step (a regrasp task's) [rad]
};

struct GaitLimits {
  double max_step = 0.1745;     // largest rotation step [rad] (the paper's 10 deg)
  double min_step = 0.02;       // below this the plan is refused [rad]
  double search = 0.8;          // the reach search looks this far either way [rad]
  double resolution = 0.01;     // ... in steps of [rad]
  double joint_margin = 0.05;   // a reachable tip keeps this far from every joint limit [rad]
  double ik_tolerance = 0.001;  // a reachable tip is solved to within [m]
  // ... and the contact (towards the centre) makes at least this angle with the distal link,
  // so it stays on the fingertip pad [rad]
  double min_pad_angle = 75 * M_PI / 180;
  double min_step_duration = 0.2;  // a rotation step takes at least [s]
  // a rotate task's guards (explorer let go, re-grip settled) hold this long instead of the
  // convergence dwell: the forces settle within ~0.05 s of a switch [s]
  double guard_dwell = 0.05;
  // ... and the others start turning the object once the explorer's low-passed force is
  // within this of its exploration force: the last of its grip force decays while they turn,
  // instead of before (a 0.1 N explorer at 0.25 N resists a step with ~0.25 N of friction,
  // against three grip contacts at ~1.4 N) [N]
  double release_band = 0.15;
  // ... and their orientation error off the commanded axis (the axis tilting: a regrip's push
  // rolls the object a few degrees) is corrected with this share per cycle instead of the
  // position planner's rotation_gain, which stays on the error about the axis; 0: rotation_gain
  double off_axis_gain = 0.0;
  // ... and during the let-go and re-grip actions (explore, grip) with this share; 0: as the
  // rotate actions
  double transition_off_axis_gain = 0.0;
  // ... and the grip fingers' direction carry (CompositeConfig::direction_time) then [s]; 0:
  // the composite config's
  double transition_direction_time = 0.0;
  // a finger link (not its pad) touching the object this long, by the link skin
  // (SensorFrame::link_tactile), is a fault the regrasp planner reacts to
  // (RegraspPlanner::React) [s]. Brief touches are not: at 0.02-0.1 s the added periods
  // dropped large_scale_cylinder_x_noisy seed 4, which holds when they are left alone
  double link_fault_time = 0.2;
  // a rotate task's re-grip has settled too once the finger presses with at least the force
  // planner's min_force and its (low-passed) force has stopped rising for this long: a finger
  // that cannot press with the planned force (its force offset at the composite law's bound:
  // the 9 cm cylinder's thumb at 2.3 N of 3.4) holds as firmly as it will, and waiting for the
  // action timeout (3 s) adds nothing [s]; 0: the grip waits for the planned force
  double grip_stall_time = 0.0;
  // a rotate task explores the fingers in opposite pairs back to back (PlanGait) where the
  // contacts do not all go round one circle about the axis (each within `circle_angle` of the
  // plane normal to it), instead of in the travel order, which puts opposite fingers two
  // periods apart. Where they all do (the cross about x), the travel order stays: there the
  // pair order drops the 150 g sphere, the ellipsoid and the 9 cm cylinder (seeds 1, 2)
  bool pair_order = true;
  double circle_angle = 30 * M_PI / 180;  // [rad]
  // the direction the object's weight pulls in the palm frame (how the hand is mounted; the
  // gait grasp of gait_controller.yaml holds against it): of a pair, the finger under the
  // object explores first
  Vec3 down = -Vec3::UnitZ();
};

struct GaitPlan {
  bool valid = false;
  Vec3 axis = Vec3::UnitX();   // unit, rotation sense (the angle is positive about it)
  double angle = 0.0;          // total [rad]
  double step = 0.0;           // per rotation action [rad]
  int steps = 0;               // rotation actions (one per gait period)
  double step_duration = 1.0;  // first estimate [s]; the controller shortens it by what it waits
  std::array<int, kNumFingers> order{};        // exploring finger per period, repeated
  std::array<double, kNumFingers> lo{}, hi{};  // reachable contact angle about the axis [rad]
  std::array<double, kNumFingers> offset{};    // comfortable contact angle from the grasp [rad]
};

// p rotated by `angle` about the line through `centre` along unit `axis`
Vec3 RotateAbout(const Vec3& p, const Vec3& centre, const Vec3& axis, double angle);

// @pre |command.axis| > 0
GaitPlan PlanGait(const HandModel& model, const std::array<Vec3, kNumFingers>& tips,
                  const Vec3& centre, const JointVector& posture, const RotationCommand& command,
                  const GaitLimits& limits = {});

// the command a fixed-step regrasp task (step_rotation per rotation action, `cycles` cycles of
// four periods) amounts to
RotationCommand CommandOfSteps(const Vec3& step_rotation, int cycles, double step_duration);

}  // namespace inhand
