// The per-finger force bound (core/control/finger_bound.h, `controller.finger_bound`): what a
// finger can press in its posture, the planners holding each finger to it, and the resultant
// PI's anti-windup while the plan cannot deliver what it asks.
#include "core/control/finger_bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/control/force_planner.h"
#include "core/control/grip_solver.h"
#include "core/control/local_controller.h"
#include "tests/controller/test_util.h"

namespace inhand {
namespace {

using testing::GraspPosture;
using testing::Hand;

constexpr Finger kT = Finger::kThumb;
constexpr Finger kM = Finger::kMiddle;

// a contact on finger f's tip sphere, facing `target` (the object's side), and its normal
struct TipContact {
  Vec3 point, normal;
};
TipContact ContactTowards(Finger f, const JointVector& q, const Vec3& target) {
  const Vec3 tip = Hand().TipPosition(f, HandModel::Slice(q, f));
  const Vec3 n = (target - tip).normalized();
  return {tip + Hand().tip_radius(f) * n, n};
}

TEST(HandModel, ReadsTheServosEffortLimitFromTheUrdf) {
  for (Finger f : kAllFingers)
    for (int j = 0; j < kJointsPerFinger; ++j) EXPECT_DOUBLE_EQ(Hand().Effort(f)[j], 0.7);
}

// (E): at ν_E every force of the assumed cone is within every joint's effort, and the worst
// one puts a joint exactly at it
TEST(FingerBound, EffortBoundIsTheLargestNormalForceEveryJointHoldsInTheCone) {
  const JointVector q = GraspPosture();
  const TipContact c = ContactTowards(kT, q, Vec3(0.085, 0, 0.055));
  const FingerJoints qf = HandModel::Slice(q, kT);
  const TipJacobian Jc = Hand().PointJacobian(kT, qf, c.point);
  for (double mu : {0.0, 0.27}) {
    const FingerBound b = FingerForceBound(Hand(), kT, qf, c.point, c.normal, mu, 0.0, 0.0);
    ASSERT_TRUE(std::isfinite(b.effort));
    EXPECT_GT(b.effort, 0.5);
    EXPECT_TRUE(std::isinf(b.offset));  // no servo gain: no offset bound
    const Vec3 a = std::abs(c.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 t1 = (a - a.dot(c.normal) * c.normal).normalized(), t2 = c.normal.cross(t1);
    double worst = 0.0;
    for (int k = 0; k < 720; ++k) {
      const double th = M_PI * k / 360.0;
      const Vec3 f = b.effort * (c.normal + mu * (std::cos(th) * t1 + std::sin(th) * t2));
      const FingerJoints tau = Jc.transpose() * f;
      worst = std::max(worst, tau.cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 0.7 * (1 + 1e-9));
    EXPECT_GT(worst, 0.7 * 0.999);
  }
  // the cone's friction costs effort
  EXPECT_LT(FingerForceBound(Hand(), kT, qf, c.point, c.normal, 0.27, 0, 0).effort,
            FingerForceBound(Hand(), kT, qf, c.point, c.normal, 0.0, 0, 0).effort);
}

// (O): the deepest command d presses d / c, c = nᵀ J Jᵀ n / kp the finger's compliance along n
TEST(FingerBound, OffsetBoundIsTheDeepestCommandThroughTheServoCompliance) {
  const JointVector q = GraspPosture();
  const TipContact c = ContactTowards(kT, q, Vec3(0.085, 0, 0.055));
  const FingerJoints qf = HandModel::Slice(q, kT);
  const TipJacobian J = Hand().Jacobian(kT, qf);
  const double kp = 2.0, d = 0.02;
  const FingerBound b = FingerForceBound(Hand(), kT, qf, c.point, c.normal, 0.27, kp, d);
  // a force ν along n on the tip, held by the servo: the joints give kp Δq = Jᵀ ν n, the tip
  // moves J Δq; its part along n is d at ν = ν_O
  const FingerJoints dq = J.transpose() * (b.offset * c.normal) / kp;
  EXPECT_NEAR(c.normal.dot(J * dq), d, 1e-12);
  // twice the depth or the gain, twice the bound; the effort bound depends on neither
  const FingerBound deeper = FingerForceBound(Hand(), kT, qf, c.point, c.normal, 0.27, kp, 2 * d);
  const FingerBound stiffer = FingerForceBound(Hand(), kT, qf, c.point, c.normal, 0.27, 2 * kp, d);
  EXPECT_NEAR(deeper.offset, 2 * b.offset, 1e-9);
  EXPECT_NEAR(stiffer.offset, 2 * b.offset, 1e-9);
  EXPECT_DOUBLE_EQ(deeper.effort, b.effort);
  EXPECT_DOUBLE_EQ(b.Value(0.9), 0.9 * std::min(b.effort, b.offset));
}

// a thumb below pushing up, two fingers above pushing down (the planner's and the solver's
// contacts: `normal` is the member holding the force direction)
template <class Contact>
std::vector<Contact> ThumbUnderTwo(Vec3 Contact::*normal) {
  std::vector<Contact> c(3);
  c[0].point = Vec3(0.09, 0, 0.03);
  c[1].point = Vec3(0.09, 0.02, 0.08);
  c[2].point = Vec3(0.09, -0.02, 0.08);
  c[0].*normal = Vec3::UnitZ();
  c[1].*normal = c[2].*normal = -Vec3::UnitZ();
  return c;
}

// the force planner holds a bounded finger to its bound and the others take the share; what
// no finger can press is the plan's undelivered part
TEST(FingerBound, ForcePlannerKeepsABoundedFingerAtItsBound) {
  ForcePlannerConfig c;
  c.grip_force = 0.3;  // the level (a mean of 0.3 N) does not bind here
  c.min_force = 0.3;
  c.regularization = 0.01;
  c.max_force = 6.0;
  const ForcePlanner planner(c);
  // a thumb below pushing up, two fingers above pushing down: 3 N up asked
  std::vector<PlannedContact> p = ThumbUnderTwo(&PlannedContact::direction);
  const Vec3 R(0, 0, 3.0);
  const ForcePlan free = planner.Plan(p, R);
  ASSERT_TRUE(free.valid);
  EXPECT_GT(free.magnitude[0], 3.0);
  EXPECT_NEAR(free.resultant_force.z(), 3.0, 0.1);
  EXPECT_LT(free.undelivered.norm(), 1e-9);
  // the thumb can press 2.2 N: the others come down to deliver as much as they can
  p[0].max_force = 2.2;
  const ForcePlan bounded = planner.Plan(p, R);
  EXPECT_LE(bounded.magnitude[0], 2.2 + 1e-9);
  EXPECT_GE(bounded.magnitude[0], 2.2 - 1e-6);
  EXPECT_TRUE(bounded.saturated);
  // the normals deliver less than the 3 N; what friction of the assumed cone cannot carry at
  // these forces is undelivered, upwards
  double total = 0.0;
  for (double m : bounded.magnitude) total += m;
  const Vec3 r = bounded.friction_load;
  EXPECT_GT(r.z(), 1.0);
  EXPECT_NEAR((bounded.undelivered - r * (1.0 - 0.4 / 1.5 * total / r.norm())).norm(), 0.0, 1e-9);
  EXPECT_GT(bounded.undelivered.z(), 0.3);
  // a bound above what the plan asks changes nothing
  p[0].max_force = 5.9;
  const ForcePlan loose = planner.Plan(p, R);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(loose.magnitude[k], free.magnitude[k], 1e-12);
}

TEST(FingerBound, GripSolverKeepsABoundedFingerAtItsBound) {
  const GripSolver solver({.mu = 0.4 / 1.5, .edges = 8, .min_force = 0.3, .max_force = 6.0});
  std::vector<GripContact> c = ThumbUnderTwo(&GripContact::normal);
  const Vec3 centroid = GripSolver::Centroid(c);
  const Vec3 centre(0.09, 0, 0.055), R(0, 0, 1.5);
  const Vec3 M = (centre - centroid).cross(R);
  const GripSolution free = solver.Solve(c, R, M, 1.0);
  ASSERT_TRUE(free.feasible);
  EXPECT_GT(free.normal[0], 2.0);
  c[0].max_normal = 1.0;
  const GripSolution bounded = solver.Solve(c, R, M, 1.0);
  EXPECT_LE(bounded.normal[0], 1.0 + 1e-9);
  EXPECT_FALSE(bounded.feasible);  // 1.5 N up past two 0.3 N floors: not with 1 N
  EXPECT_GT(bounded.residual_force, 0.1);
  // a floor above the bound comes down to it
  c[0].min_force = 1.5;
  EXPECT_LE(solver.Solve(c, R, M, 1.0).normal[0], 1.0 + 1e-9);
}

// the local controller with the bound: thumb and middle finger on an object, the target 2 mm
// above the estimate so the resultant integral asks ever more lift; the thumb's force channel
// may go 2 mm deep, so it can press well under 1 N. Without the anti-windup the integral runs
// to max_resultant and the plan leaves most of it undelivered; with it, the resultant asked for
// stays near what the plan can press.
TEST(FingerBound, ResultantDoesNotWindUpOnWhatABoundedFingerCannotPress) {
  const JointVector q = GraspPosture();
  const Finger fingers[2] = {kT, kM};
  const Vec3 centre = 0.5 * (Hand().TipPosition(kT, HandModel::Slice(q, kT)) +
                             Hand().TipPosition(kM, HandModel::Slice(q, kM)));
  SensorFrame frame;
  frame.q = q;
  for (Finger f : fingers) {
    TactileReading& tac = frame.tactile[Index(f)];
    tac.in_contact = true;
    tac.force = 0.5;
    tac.point = ContactTowards(f, q, centre).point;
  }
  frame.object.valid = true;
  frame.object.pose = Pose::Identity();
  frame.object.pose.translation() = centre;
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) a[Index(f)].law = PrimitiveKind::kComposite;
  struct Result {
    double bound, thumb, undelivered;
  };
  auto run = [&](double share, double windup) {
    LocalControllerConfig config;
    config.normal_directions = true;
    config.force.min_force = 0.3;
    config.force.max_force = 6.0;
    config.max_resultant = 4.0;
    config.composite.max_force_offset = 0.002;
    config.servo.kp = 2.0;
    config.finger_bound = share;
    config.finger_bound_windup = windup;
    LocalManipulationController local(Hand(), config);
    local.Reset(frame);
    ObjectTarget object;
    object.active = true;
    object.estimate = frame.object.pose;
    object.target = object.estimate;
    // along the thumb's normal: the thumb must press it there
    object.target.translation() += 0.002 * ContactTowards(kT, q, centre).normal;
    object.previous = object.target;
    Result r{};
    for (double t = 0; t < 1.0; t += 0.002) {
      frame.t = t;
      local.UpdateEstimate(frame);
      const LocalOutput out = local.Step(frame, object, a);
      if (!out.plan.valid) continue;
      r.bound = local.force_bound(kT);
      r.thumb = out.finger[Index(kT)].force_desired;
      r.undelivered = out.plan.undelivered.norm();
    }
    return r;
  };
  const Result off = run(0.0, 0.05);
  EXPECT_LT(off.bound, 0.0);  // no bound computed
  const Result held = run(1.0, 0.05);
  ASSERT_GT(held.bound, 0.0);
  EXPECT_LT(held.bound, 1.0);
  EXPECT_LE(held.thumb, held.bound + 1e-9);
  EXPECT_GT(off.thumb, 1.5 * held.bound);  // unbounded, the plan asks the thumb more
  const Result wound = run(1.0, 0.0);
  EXPECT_LE(wound.thumb, wound.bound + 1e-9);
  EXPECT_GT(wound.undelivered, 1.0);
  EXPECT_LT(held.undelivered, 0.1 * wound.undelivered);
}

}  // namespace
}  // namespace inhand
