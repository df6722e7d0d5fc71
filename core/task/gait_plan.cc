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

// the exploration order in opposite pairs (GaitLimits::pair_order): the fingers paired by
// their contacts' directions from the centre (the pairing whose partners are the most nearly
// antipodal), each pair explored in consecutive periods, starting with R; of the other pair
// the finger further along `down` (under the object) first; of the two orders that leaves (R
// and its partner in turn, or around the other pair), the one that keeps more of the travel
// order's successions (which finger follows which), R's partner next on a tie
std::array<int, kNumFingers> PairOrder(const std::array<Vec3, kNumFingers>& tips,
                                       const Vec3& centre,
                                       const std::array<int, kNumFingers>& travel,
                                       const GaitLimits& l) {
  std::array<Vec3, kNumFingers> u;
  for (int i = 0; i < kNumFingers; ++i) u[i] = (tips[i] - centre).normalized();
  // the three ways to pair four fingers, {a, b} and {c, d}
  constexpr int kPairings[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};
  const int* best = kPairings[0];
  auto cost = [&](const int* p) { return u[p[0]].dot(u[p[1]]) + u[p[2]].dot(u[p[3]]); };
  for (const int* p : {kPairings[1], kPairings[2]})
    if (cost(p) < cost(best)) best = p;
  std::array<int, kNumFingers> partner{};
  for (int k = 0; k < kNumFingers; k += 2) {
    partner[best[k]] = best[k + 1];
    partner[best[k + 1]] = best[k];
  }
  const int ring = Index(Finger::kRing);
  const int mate = partner[ring];
  int first = -1;  // of the other pair, the finger under the object
  for (int i = 0; i < kNumFingers; ++i)
    if (i != ring && i != mate && (first < 0 || u[i].dot(l.down) > u[first].dot(l.down))) first = i;
  const int second = partner[first];
  const std::array<int, kNumFingers> together = {ring, mate, first, second};
  const std::array<int, kNumFingers> around = {ring, first, second, mate};
  auto kept = [&](const std::array<int, kNumFingers>& o) {
    int n = 0;
    for (int k = 0; k < kNumFingers; ++k)
      for (int j = 0; j < kNumFingers; ++j)
        if (o[k] == travel[j] && o[(k + 1) % kNumFingers] == travel[(j + 1) % kNumFingers]) ++n;
    return n;
  };
  return kept(around) > kept(together) ? around : together;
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

  // the travel order: decreasing azimuth about the axis (against the travel), starting with R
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
  // a rotate task explores the opposite pairs back to back where some contact does not go
  // round the full circle with the others (one within `circle_angle` of the plane normal to
  // the axis does; about the cross's x axis all four do). A fixed-step regrasp task keeps the
  // travel order: the paper's R, M, F, T about +x, Fig. 10
  bool circle = true;
  for (int i = 0; i < kNumFingers; ++i)
    circle = circle && std::abs((tips[i] - centre).normalized().dot(plan.axis)) <=
                           std::sin(limits.circle_angle);
  if (command.step <= 0 && limits.pair_order && !circle)
    plan.order = PairOrder(tips, centre, plan.order, limits);

  const double rate = command.rate > 0 ? command.rate : 0.3;
  plan.step_duration = std::max(limits.min_step_duration, plan.step / rate);
  plan.valid = true;
  return plan;
}

}  // namespace inhand
