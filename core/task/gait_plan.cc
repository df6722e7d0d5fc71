#include "core/task/gait_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/control/finger_ik.h"

namespace inhand {
namespace {

// how far from the grasp (0) the tip stays reachable, searching in direction `sign`
double Reach(const HandModel& model, const FingerIk& ik, Finger f, const Vec3& tip,
             const Vec3& centre, const Vec3& axis, const FingerJoints& posture, double sign,
             const GaitLimits& l) {
  const FingerJoints lower = model.Lower(f).array() + l.joint_margin;
  const FingerJoints upper = model.Upper(f).array() - l.joint_margin;
  FingerJoints seed = posture.cwiseMax(model.Lower(f)).cwiseMin(model.Upper(f));
  double reach = 0.0;
  for (double a = l.resolution; a <= l.search + 1e-12; a += l.resolution) {
    const Vec3 target = RotateAbout(tip, centre, axis, sign * a);
    const IkResult r = ik.Solve(f, target, seed, posture);
    const bool inside =
        (r.q.array() >= lower.array()).all() && (r.q.array() <= upper.array()).all();
    if (r.residual > l.ik_tolerance || !inside) break;
    // the contact stays on the pad, clear of the distal link
    const Vec3 tip_at = model.TipPosition(f, r.q);
    const Vec3 back = model.Frames(f, r.q)[kJointsPerFinger - 1].translation() - tip_at;
    const Vec3 normal = centre - tip_at;
    if (back.normalized().dot(normal.normalized()) > std::cos(l.min_pad_angle)) break;
    seed = r.q;
    reach = a;
  }
  return reach;
}

}  // namespace

Vec3 RotateAbout(const Vec3& p, const Vec3& centre, const Vec3& axis, double angle) {
  return centre + Eigen::AngleAxisd(angle, axis) * (p - centre);
}

RotationCommand CommandOfSteps(const Vec3& step_rotation, int cycles, double step_duration) {
  RotationCommand c;
  const double step = step_rotation.norm();
  c.axis = step > 0 ? Vec3(step_rotation / step) : Vec3::UnitX();
  c.angle = step * kNumFingers * cycles;
  c.rate = step_duration > 0 ? step / step_duration : 0.0;
  c.step = step;
  return c;
}

GaitPlan PlanGait(const HandModel& model, const std::array<Vec3, kNumFingers>& tips,
                  const Vec3& centre, const JointVector& posture, const RotationCommand& command,
                  const GaitLimits& limits) {
  GaitPlan plan;
  const double n = command.axis.norm();
  if (!(n > 0) || !(std::abs(command.angle) > 0)) return plan;
  // a negative angle is the same rotation about the opposite axis
  plan.axis = command.axis / n * (command.angle < 0 ? -1.0 : 1.0);
  plan.angle = std::abs(command.angle);

  // each finger's reachable range about the axis; full IK steps, the search is offline
  IkConfig config;
  config.max_iterations = 60;
  config.max_joint_step = 3.0;
  config.null_gain = 0.0;
  const FingerIk ik(model, config);
  double narrowest = 2 * limits.search;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const FingerJoints q0 = HandModel::Slice(posture, f);
    plan.lo[i] = -Reach(model, ik, f, tips[i], centre, plan.axis, q0, -1.0, limits);
    plan.hi[i] = Reach(model, ik, f, tips[i], centre, plan.axis, q0, 1.0, limits);
    narrowest = std::min(narrowest, plan.hi[i] - plan.lo[i]);
  }
  // every finger sweeps three steps between two explorations
  const double step = command.step > 0 ? command.step : std::min(limits.max_step, narrowest / 3.0);
  if (command.step <= 0 && step < limits.min_step) return plan;
  plan.steps = static_cast<int>(std::ceil(plan.angle / step - 1e-9));
  plan.step = plan.angle / plan.steps;
  for (int i = 0; i < kNumFingers; ++i) {
    const double sweep = 3 * plan.step;
    // the sweep centred on the grasp, moved inside the reach where that ends first
    const double centred = -0.5 * sweep;
    plan.offset[i] = plan.hi[i] - plan.lo[i] >= sweep
                         ? std::clamp(centred, plan.lo[i], plan.hi[i] - sweep)
                         : centred;
  }

  // order: decreasing azimuth about the axis (against the travel), starting with R
  const Vec3 e1 = plan.axis.unitOrthogonal();
  const Vec3 e2 = plan.axis.cross(e1);
  std::array<double, kNumFingers> azimuth{};
  for (int i = 0; i < kNumFingers; ++i) {
    const Vec3 d = tips[i] - centre;
    azimuth[i] = std::atan2(d.dot(e2), d.dot(e1));
  }
  const int ring = Index(Finger::kRing);
  for (int i = 0; i < kNumFingers; ++i)  // measured from R, going down: (0, 2 pi]
    azimuth[i] = std::fmod(azimuth[ring] - azimuth[i] + 4 * M_PI, 2 * M_PI);
  std::iota(plan.order.begin(), plan.order.end(), 0);
  std::sort(plan.order.begin(), plan.order.end(),
            [&](int a, int b) { return azimuth[a] < azimuth[b]; });

  const double rate = command.rate > 0 ? command.rate : 0.3;
  plan.step_duration = std::max(limits.min_step_duration, plan.step / rate);
  plan.valid = true;
  return plan;
}

}  // namespace inhand
