#include "core/task/primitives.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inhand {
namespace {

std::string Fmt(const Vec3& v) {
  std::ostringstream os;
  os.precision(3);
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

}  // namespace

void FingerPrimitive::Track(bool condition, double t) {
  if (!condition) {
    since_ = -1.0;
    converged_ = false;
    return;
  }
  if (since_ < 0) since_ = t;
  converged_ = t - since_ >= convergence_.dwell;
}

bool FingerPrimitive::ForceSettled(const FingerView& v) const {
  if (!v.tactile.in_contact) return false;
  const double band =
      std::max(convergence_.force_tolerance * v.force_desired, convergence_.force_tolerance_abs);
  return std::abs(v.tactile.force - v.force_desired) <= band;
}

std::string FingerPositionControl::Describe() const { return "position to " + Fmt(goal_); }

FingerAssignment FingerPositionControl::Assign(const FingerView& v) {
  Track(stop_on_contact_ ? v.tactile.in_contact
                         : (v.tip - goal_).norm() <= convergence_.position_tolerance,
        v.t);
  FingerAssignment a;
  a.law = PrimitiveKind::kPosition;
  a.goal = goal_;
  return a;
}

FingerCompositeControl::FingerCompositeControl(const Vec3& point, const Vec3& approach,
                                               double overshoot, double force, bool manipulating,
                                               const ConvergenceConfig& c)
    : FingerPrimitive(c),
      force_(force),
      manipulating_(manipulating),
      has_point_(true),
      touched_(false) {
  const Vec3 dir = approach.norm() > 1e-12 ? Vec3(approach.normalized()) : Vec3::Zero();
  point_ = point + overshoot * dir;
}

std::string FingerCompositeControl::Describe() const {
  std::string s =
      force_ < 0 ? "composite, planned force" : "composite, " + std::to_string(force_) + " N";
  if (has_point_ && !touched_) s += ", approaching " + Fmt(point_);
  return s;
}

FingerAssignment FingerCompositeControl::Assign(const FingerView& v) {
  touched_ = touched_ || v.tactile.in_contact;
  FingerAssignment a;
  if (!touched_) {
    Track(false, v.t);
    a.law = PrimitiveKind::kPosition;
    a.goal = point_;
    return a;
  }
  Track(ForceSettled(v), v.t);
  a.law = PrimitiveKind::kComposite;
  a.force = force_;
  a.manipulating = manipulating_;
  return a;
}

std::string FingerHybridControl::Describe() const {
  return "hybrid, " + std::to_string(force_) + " N, sliding to " + Fmt(goal_);
}

double FingerHybridControl::ForceAt(double t) const {
  if (ramp_ <= 0 || start_t_ < 0) return force_;
  const double s = std::clamp((t - start_t_) / ramp_, 0.0, 1.0);
  const double w = s * s * (3.0 - 2.0 * s);
  return start_force_ + w * (force_ - start_force_);
}

FingerAssignment FingerHybridControl::Assign(const FingerView& v) {
  if (start_t_ < 0) {
    start_t_ = v.t;
    start_force_ = v.force_desired > force_ ? v.force_desired : force_;
    if (start_force_ <= force_) ramp_ = 0.0;  // nothing to come down from
    filtered_ = v.tactile.in_contact ? v.tactile.force : 0.0;
  }
  // settled on the low-passed force, once the ramp is done
  const double f = v.tactile.in_contact ? v.tactile.force : 0.0;
  const double tau = convergence_.explore_force_filter;
  const double dt = last_t_ < 0 ? 0.0 : std::max(0.0, v.t - last_t_);
  filtered_ += (tau > 0 ? std::min(1.0, dt / tau) : 1.0) * (f - filtered_);
  last_t_ = v.t;
  const double f_set = ForceAt(v.t);
  const double band =
      std::max(convergence_.force_tolerance * f_set, convergence_.force_tolerance_abs);
  const bool settled = v.t - start_t_ >= ramp_ && std::abs(filtered_ - f_set) <= band;
  const bool released =
      v.t - start_t_ >= ramp_ && filtered_ <= f_set + std::max(band, convergence_.release_band);
  if (!released)
    released_since_ = -1.0;
  else if (released_since_ < 0)
    released_since_ = v.t;
  // at the goal in the tangent plane (the normal offset is the surface's business)
  Vec3 d = goal_ - v.tip;
  if (!v.direction.isZero()) d -= v.direction * v.direction.dot(d);
  const bool at_position = d.norm() <= convergence_.position_tolerance;
  Track(settled && at_position, v.t);
  at_goal_ = at_position && filtered_ >= 0.5 * f_set;
  FingerAssignment a;
  a.law = PrimitiveKind::kHybrid;
  a.goal = goal_;
  a.force = f_set;
  return a;
}

std::string ObjectCompositeManipulation::Describe() const {
  std::string s = "object motion by ";
  for (Finger f : fingers_) s += Letter(f);
  return s;
}

void ObjectCompositeManipulation::Start(const Pose& O0, double t) {
  O0_ = O0;
  last_target_ = O0;
  last_t_ = t;
  elapsed_ = 0.0;
  started_ = true;
}

ObjectTarget ObjectCompositeManipulation::Target(const Pose& estimate, double t, bool paused) {
  if (!paused) elapsed_ += std::max(0.0, t - last_t_);
  last_t_ = t;
  Vec3 r, p;
  profile_.Sample(elapsed_, &r, &p);
  ObjectTarget out;
  out.active = true;
  out.estimate = estimate;
  out.previous = last_target_;
  out.target = ObjectMotionProfile::Apply(O0_, r, p);
  last_target_ = out.target;
  return out;
}

void ObjectCompositeManipulation::Desired(Vec3* rotation, Vec3* translation) const {
  profile_.Sample(elapsed_, rotation, translation);
}

}  // namespace inhand
