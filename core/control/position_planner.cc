#include "core/control/position_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inhand {

Pose PositionPlanner::ObjectMotion(const Pose& O, const Pose& O_target) {
  return O.inverse() * O_target;
}

Vec3 PositionPlanner::MovedContact(const Pose& O, const Pose& M, const Vec3& p) {
  return O * (M * (O.inverse() * p));
}

Pose PositionPlanner::LimitStep(const Pose& M) const {
  Vec3 r = RotationVector(M.linear());
  Vec3 t = M.translation();
  const double rn = r.norm(), tn = t.norm();
  if (rn > config_.max_step_rotation) r *= config_.max_step_rotation / rn;
  if (tn > config_.max_step_translation) t *= config_.max_step_translation / tn;
  Pose out = Pose::Identity();
  out.linear() = RotationFromVector(r);
  out.translation() = t;
  return out;
}

Pose PositionPlanner::Scale(const Pose& M, double kr, double kt) {
  Pose out = Pose::Identity();
  out.linear() = RotationFromVector(kr * RotationVector(M.linear()));
  out.translation() = kt * M.translation();
  return out;
}

Pose PositionPlanner::Feedback(const Pose& O, const Pose& O_target, const Vec3& axis,
                               double off_axis_gain) const {
  const Pose error = ObjectMotion(O, O_target);
  Pose m = Scale(error, config_.rotation_gain, config_.translation_gain);
  if (!axis.isZero()) {
    // O^-1 O' is in the object frame: the axis there is O^-1 axis
    const Vec3 a = O.linear().transpose() * axis.normalized();
    const Vec3 e = RotationVector(error.linear());
    const Vec3 along = a * a.dot(e);
    m.linear() = RotationFromVector(config_.rotation_gain * along + off_axis_gain * (e - along));
  }
  return LimitStep(m);
}

std::vector<Vec3> PositionPlanner::Plan(const Pose& O, const Pose& O_target,
                                        const std::vector<Vec3>& contacts) const {
  const Pose M = LimitStep(ObjectMotion(O, O_target));
  std::vector<Vec3> dp;
  dp.reserve(contacts.size());
  for (const Vec3& p : contacts) dp.push_back(Displacement(O, M, p));
  return dp;
}

ObjectMotionProfile::ObjectMotionProfile(std::vector<MotionWaypoint> waypoints,
                                         Interpolation interpolation)
    : waypoints_(std::move(waypoints)), interpolation_(interpolation) {
  for (const MotionWaypoint& w : waypoints_)
    if (!(w.duration > 0)) throw std::invalid_argument("motion waypoint duration must be > 0");
}

double ObjectMotionProfile::duration() const {
  double d = 0;
  for (const MotionWaypoint& w : waypoints_) d += w.duration;
  return d;
}

void ObjectMotionProfile::Sample(double elapsed, Vec3* rotation, Vec3* translation) const {
  Vec3 r0 = Vec3::Zero(), t0 = Vec3::Zero();
  double start = 0;
  for (const MotionWaypoint& w : waypoints_) {
    if (elapsed < start + w.duration) {
      double s = std::clamp((elapsed - start) / w.duration, 0.0, 1.0);
      if (interpolation_ == Interpolation::kMinimumJerk)
        s = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
      *rotation = r0 + s * (w.rotation - r0);
      *translation = t0 + s * (w.translation - t0);
      return;
    }
    start += w.duration;
    r0 = w.rotation;
    t0 = w.translation;
  }
  *rotation = r0;
  *translation = t0;
}

Pose ObjectMotionProfile::Apply(const Pose& O0, const Vec3& rotation, const Vec3& translation) {
  Pose out = Pose::Identity();
  out.linear() = RotationFromVector(rotation) * O0.linear();
  out.translation() = O0.translation() + translation;
  return out;
}

}  // namespace inhand
