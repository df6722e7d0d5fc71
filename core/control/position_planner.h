// PositionPlanner: the contact-position half of the local manipulation controller (paper
// §II.A, eqs. (1)-(2), Fig. 1). From the current object pose O and the target O' it derives
// the object motion M = O^-1 O' (eq. 1), limits it to what one control cycle may do, and moves
// every contact point as if fixed in the object frame: p' = O M O^-1 p (eq. 2), Δp = p' - p.
//
// ObjectMotionProfile turns a desired object motion (rotation vector and translation in the
// palm frame, relative to the pose where the manipulation starts) into the target O'(t),
// interpolated into small steps (linear or minimum jerk).
//
// inputs: O (estimate), O' (target), contact points (palm frame). outputs: Δp per contact.
// Homogeneous transforms throughout (Pose = Eigen::Isometry3d). No object geometry.
#pragma once

#include <vector>

#include "core/common/types.h"

namespace inhand {

struct PositionPlannerConfig {
  double max_step_rotation = 0.004;      // |rotation of M| per cycle [rad]
  double max_step_translation = 0.0005;  // |translation of M| per cycle [m]
  // P on position: the share of the pose error O^-1 O' corrected per cycle [-]
  double rotation_gain = 0.05;
  double translation_gain = 0.05;
};

class PositionPlanner {
 public:
  explicit PositionPlanner(const PositionPlannerConfig& config = {}) : config_(config) {}

  // eq. (1): O' = O M  <=>  M = O^-1 O'
  static Pose ObjectMotion(const Pose& O, const Pose& O_target);
  // eq. (2): p' = O M O^-1 p (p, p' in the palm frame)
  static Vec3 MovedContact(const Pose& O, const Pose& M, const Vec3& p);
  // M scaled down (rotation and translation separately, about the object origin) so that
  // neither exceeds its per-cycle bound
  Pose LimitStep(const Pose& M) const;

  // a share of M: rotation vector times kr, translation times kt
  static Pose Scale(const Pose& M, double kr, double kt);
  // the position channel's correction this cycle: LimitStep(Scale(O^-1 O', gains)). With a
  // non-zero `axis` (unit, palm frame) the part of the orientation error about it keeps
  // rotation_gain and the part off it (the axis tilting) gets `off_axis_gain` instead
  Pose Feedback(const Pose& O, const Pose& O_target, const Vec3& axis = Vec3::Zero(),
                double off_axis_gain = 0.0) const;
  // Δp_i = O M_limited O^-1 p_i - p_i for each contact point
  std::vector<Vec3> Plan(const Pose& O, const Pose& O_target,
                         const std::vector<Vec3>& contacts) const;
  // the same for one point, given an already limited M
  static Vec3 Displacement(const Pose& O, const Pose& M, const Vec3& p) {
    return MovedContact(O, M, p) - p;
  }

  const PositionPlannerConfig& config() const { return config_; }

 private:
  PositionPlannerConfig config_;
};

// a piecewise desired object motion: waypoints of (rotation vector, translation), palm frame,
// relative to the pose at the start; segment k runs from waypoint k-1 (or zero) to k
struct MotionWaypoint {
  Vec3 rotation = Vec3::Zero();     // [rad]
  Vec3 translation = Vec3::Zero();  // [m]
  double duration = 1.0;            // to reach it from the previous one [s]
};

enum class Interpolation { kLinear, kMinimumJerk };

class ObjectMotionProfile {
 public:
  ObjectMotionProfile() = default;
  // @pre every duration > 0
  ObjectMotionProfile(std::vector<MotionWaypoint> waypoints, Interpolation interpolation);

  double duration() const;
  bool empty() const { return waypoints_.empty(); }
  // desired motion after `elapsed` seconds; holds the last waypoint afterwards
  void Sample(double elapsed, Vec3* rotation, Vec3* translation) const;
  // target O'(t) from the start pose O0: rotation about the object origin, palm axes
  static Pose Apply(const Pose& O0, const Vec3& rotation, const Vec3& translation);

 private:
  std::vector<MotionWaypoint> waypoints_;
  Interpolation interpolation_ = Interpolation::kMinimumJerk;
};

}  // namespace inhand
