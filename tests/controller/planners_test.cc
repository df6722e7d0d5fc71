#include <gtest/gtest.h>

#include <random>

#include "core/control/force_planner.h"
#include "core/control/position_planner.h"

namespace inhand {
namespace {

Pose Make(const Vec3& t, double angle, const Vec3& axis) {
  Pose p = Pose::Identity();
  p.translation() = t;
  p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return p;
}

TEST(PositionPlanner, ObjectMotionIsEquationOne) {
  // O = Trans(1,2,3), O' = O Rx(pi/2): M = O^-1 O' = Rx(pi/2)
  const Pose O = Make({1, 2, 3}, 0, Vec3::UnitZ());
  const Pose Ot = O * Make({0, 0, 0}, M_PI / 2, Vec3::UnitX());
  const Pose M = PositionPlanner::ObjectMotion(O, Ot);
  EXPECT_TRUE(M.translation().isZero(1e-12));
  EXPECT_TRUE(M.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix()));
  EXPECT_TRUE((O * M).matrix().isApprox(Ot.matrix()));
}

TEST(PositionPlanner, ContactsStayFixedInTheObjectFrame) {
  // p one unit along y from O's origin; Rx(90 deg) about the object takes it to +z: (1, 2, 4)
  const Pose O = Make({1, 2, 3}, 0, Vec3::UnitZ());
  const Pose M = Make({0, 0, 0}, M_PI / 2, Vec3::UnitX());
  const Vec3 p(1, 3, 3);
  EXPECT_TRUE(PositionPlanner::MovedContact(O, M, p).isApprox(Vec3(1, 2, 4), 1e-12));
  EXPECT_TRUE(PositionPlanner::Displacement(O, M, p).isApprox(Vec3(0, -1, 1), 1e-12));
  // eq. (2) both ways: O M O^-1 p = O' p_o
  const Pose Or = Make({0.1, -0.02, 0.05}, 0.7, Vec3(1, 2, 3));
  const Pose Mr = Make({0.01, 0.0, -0.02}, 0.3, Vec3(-1, 0.5, 2));
  const Vec3 pr(0.12, 0.01, 0.06);
  const Vec3 p_obj = Or.inverse() * pr;
  EXPECT_TRUE(PositionPlanner::MovedContact(Or, Mr, pr).isApprox((Or * Mr) * p_obj, 1e-12));
}

TEST(PositionPlanner, LimitsTheStepPerCycle) {
  PositionPlanner planner({0.004, 0.0005});
  const Pose M = Make({0.01, 0, 0}, 0.1, Vec3::UnitX());
  const Pose L = planner.LimitStep(M);
  EXPECT_NEAR(Eigen::AngleAxisd(L.linear()).angle(), 0.004, 1e-12);
  EXPECT_TRUE(Eigen::AngleAxisd(L.linear()).axis().isApprox(Vec3::UnitX()));
  EXPECT_TRUE(L.translation().isApprox(Vec3(0.0005, 0, 0)));
  // small motions pass unchanged
  const Pose S = Make({0.0001, 0, 0}, 0.001, Vec3::UnitY());
  EXPECT_TRUE(planner.LimitStep(S).matrix().isApprox(S.matrix(), 1e-12));
  // Plan applies the limited step to every contact
  const Pose O = Make({0.09, 0, 0.05}, 0, Vec3::UnitX());
  const auto dp = planner.Plan(O, O * M, {Vec3(0.09, 0, 0.08)});
  ASSERT_EQ(dp.size(), 1u);
  EXPECT_NEAR(dp[0].norm(), (0.004 * Vec3(0, -0.03, 0) + Vec3(0.0005, 0, 0)).norm(), 1e-6);
}

TEST(PositionPlanner, CorrectsTheTiltOffACommandedAxisWithItsOwnGain) {
  // the object (turned 0.5 rad about z, so its frame is not the palm's) is 0.02 rad behind
  // about the commanded axis x and tilted 0.01 rad about y off it: the feedback keeps
  // rotation_gain 0.01 on the error about x and corrects the tilt with the off-axis gain 0.08
  PositionPlanner planner({1.0, 1.0, 0.01, 0.0});
  const Pose O = Make({0.09, 0, 0.05}, 0.5, Vec3::UnitZ());
  const Vec3 error_palm(0.02, 0.01, 0.0);  // rotation vector of O' O^-1, palm axes
  Pose Ot = O;
  Ot.linear() = Eigen::AngleAxisd(error_palm.norm(), error_palm.normalized()) * O.linear();
  const auto correction = [&](const Pose& M) {
    // the feedback M is in the object frame: its rotation vector in palm axes
    return Vec3(O.linear() * RotationVector(M.linear()));
  };
  const Vec3 with_axis = correction(planner.Feedback(O, Ot, Vec3::UnitX(), 0.08));
  EXPECT_NEAR(with_axis.x(), 0.01 * 0.02, 1e-7);
  EXPECT_NEAR(with_axis.y(), 0.08 * 0.01, 1e-7);
  EXPECT_NEAR(with_axis.z(), 0.0, 1e-7);
  // without an axis every component gets rotation_gain, as before
  const Vec3 plain = correction(planner.Feedback(O, Ot));
  EXPECT_TRUE(plain.isApprox(0.01 * error_palm, 1e-5)) << plain.transpose();
}

TEST(ObjectMotionProfile, InterpolatesIntoSmallSteps) {
  const ObjectMotionProfile p(
      {{Vec3(0.2, 0, 0), Vec3::Zero(), 2.0}, {Vec3::Zero(), Vec3(0, 0, 0.01), 1.0}},
      Interpolation::kLinear);
  EXPECT_DOUBLE_EQ(p.duration(), 3.0);
  Vec3 r, t;
  p.Sample(1.0, &r, &t);
  EXPECT_TRUE(r.isApprox(Vec3(0.1, 0, 0)));
  p.Sample(2.5, &r, &t);
  EXPECT_TRUE(r.isApprox(Vec3(0.1, 0, 0)));
  EXPECT_TRUE(t.isApprox(Vec3(0, 0, 0.005)));
  p.Sample(10, &r, &t);
  EXPECT_TRUE(r.isZero());
  EXPECT_TRUE(t.isApprox(Vec3(0, 0, 0.01)));
  // minimum jerk: symmetric, zero slope at the ends
  const ObjectMotionProfile mj({{Vec3(0.2, 0, 0), Vec3::Zero(), 2.0}}, Interpolation::kMinimumJerk);
  mj.Sample(1.0, &r, &t);
  EXPECT_NEAR(r.x(), 0.1, 1e-12);
  mj.Sample(0.01, &r, &t);
  EXPECT_LT(r.x(), 1e-5);
  // the target rotates about the object origin, palm axes
  const Pose O0 = Make({0.09, 0, 0.05}, 0.3, Vec3::UnitZ());
  const Pose Ot = ObjectMotionProfile::Apply(O0, Vec3(0.2, 0, 0), Vec3(0, 0, 0.01));
  EXPECT_TRUE(Ot.translation().isApprox(Vec3(0.09, 0, 0.06)));
  EXPECT_TRUE(Ot.linear().isApprox(Eigen::AngleAxisd(0.2, Vec3::UnitX()) * O0.linear()));
}

std::vector<PlannedContact> RandomContacts(std::mt19937* rng, int n) {
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<PlannedContact> c(n);
  for (auto& p : c) p.point = Vec3(0.09 + u(*rng), u(*rng), 0.05 + u(*rng));
  return c;
}

TEST(ForcePlanner, ZeroResultantForRandomContactSets) {
  std::mt19937 rng(7);
  const ForcePlanner planner({1.0, 0.3, 0.05});
  for (int n = 2; n <= 4; ++n) {
    for (int trial = 0; trial < 200; ++trial) {
      const ForcePlan plan = planner.Plan(RandomContacts(&rng, n));
      ASSERT_TRUE(plan.valid);
      EXPECT_LT(plan.resultant_force.norm(), 1e-9) << n;
      EXPECT_LT(plan.resultant_moment.norm(), 1e-9) << n;
      double mean = 0;
      for (int i = 0; i < n; ++i) {
        EXPECT_GE(plan.magnitude[i], 0.3 - 1e-12);
        EXPECT_NEAR(plan.direction[i].norm(), 1.0, 1e-12);
        mean += plan.magnitude[i] / n;
      }
      EXPECT_GE(mean, 1.0 - 1e-9);
    }
  }
}

TEST(ForcePlanner, TwoContactsSqueezeEqually) {
  const ForcePlanner planner({1.5, 0.3, 0.05});
  std::vector<PlannedContact> c(2);
  c[0].point = Vec3(0.09, 0.0, 0.087);
  c[1].point = Vec3(0.09, 0.0, 0.013);
  const ForcePlan plan = planner.Plan(c);
  EXPECT_NEAR(plan.magnitude[0], 1.5, 1e-12);
  EXPECT_NEAR(plan.magnitude[1], 1.5, 1e-12);
  EXPECT_TRUE(plan.direction[0].isApprox(-Vec3::UnitZ()));
  EXPECT_TRUE(plan.centroid.isApprox(Vec3(0.09, 0, 0.05)));
}

TEST(ForcePlanner, OthersBalanceAFixedExplorationForce) {
  std::mt19937 rng(11);
  const ForcePlanner planner({1.0, 0.3, 1e-4});
  for (int trial = 0; trial < 100; ++trial) {
    auto c = RandomContacts(&rng, 4);
    // the explorer in the plane of the three balancing contacts: fully balanced
    c[3].point = c[0].point + 0.4 * (c[1].point - c[0].point) + 0.3 * (c[2].point - c[0].point);
    c[3].fixed_force = 0.1;
    const ForcePlan plan = planner.Plan(c);
    ASSERT_TRUE(plan.valid);
    EXPECT_DOUBLE_EQ(plan.magnitude[3], 0.1);
    EXPECT_LT(plan.resultant_moment.norm(), 1e-9);
    EXPECT_LT(plan.resultant_force.norm(), 2e-3);
  }
  // out of that plane only its in-plane part can be balanced; the moment stays zero
  auto c = RandomContacts(&rng, 4);
  c[3].fixed_force = 0.1;
  const ForcePlan plan = planner.Plan(c);
  EXPECT_LT(plan.resultant_moment.norm(), 1e-9);
  EXPECT_LE(plan.resultant_force.norm(), 0.1 + 1e-9);
}

TEST(ForcePlanner, NeedsTwoBalancingContacts) {
  const ForcePlanner planner;
  std::vector<PlannedContact> c(2);
  c[1].fixed_force = 0.1;
  EXPECT_FALSE(planner.Plan(c).valid);
}

// two contacts 3.5 cm either side of (0.09, 0, 0.055) along `axis`, pushing towards each other
std::vector<PlannedContact> Opposed(const Vec3& axis) {
  std::vector<PlannedContact> p(2);
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1.0 : -1.0;
    p[i].point = Vec3(0.09, 0, 0.055) + side * 0.035 * axis;
    p[i].direction = -side * axis;
  }
  return p;
}

// the grip law (G1-G2): a resultant the normals cannot deliver must be carried by friction of
// the assumed mu_min with the margin, so the level rises; a light load keeps grip_force
TEST(ForcePlanner, GripLevelFollowsTheLoadFrictionMustCarry) {
  ForcePlannerConfig c;
  c.grip_force = 1.0;
  c.min_force = 0.3;
  c.regularization = 0.01;
  c.mu_min = 0.5;
  c.friction_margin = 1.5;
  c.max_force = 10.0;
  const ForcePlanner planner(c);
  // two fingers pinching along y: their normals cannot carry a load along z
  const auto p = Opposed(Vec3::UnitY());
  const ForcePlan light = planner.Plan(p, Vec3(0, 0, 0.1));
  EXPECT_NEAR(light.grip_level, 1.0, 1e-9);
  const ForcePlan heavy = planner.Plan(p, Vec3(0, 0, 2.0));
  ASSERT_TRUE(heavy.valid);
  // Σ f >= m_f |r| / mu_min = 1.5 * 2 / 0.5 = 6 N: 3 N per finger
  EXPECT_NEAR(heavy.friction_load.norm(), 2.0, 1e-6);
  EXPECT_NEAR(heavy.magnitude[0] + heavy.magnitude[1], 6.0, 1e-3);
  EXPECT_FALSE(heavy.saturated);
  // beyond the finger's maximum force the plan says so
  c.max_force = 2.0;
  const ForcePlan capped = ForcePlanner(c).Plan(p, Vec3(0, 0, 2.0));
  EXPECT_LE(capped.magnitude[0], 2.0 + 1e-9);
  EXPECT_TRUE(capped.saturated);
}

// a load the normals can carry (a thumb under the object) is not a compromise with the level:
// the resultant rows get it, the level is only the floor
TEST(ForcePlanner, GripLevelIsAFloorNotACompromiseWithTheResultant) {
  const ForcePlanner planner({1.0, 0.3, 0.01});
  const auto p = Opposed(-Vec3::UnitZ());
  const ForcePlan plan = planner.Plan(p, Vec3(0, 0, 2.0));
  EXPECT_NEAR(plan.resultant_force.z(), 2.0, 0.05);
  EXPECT_GE(plan.magnitude[1], 0.3 - 1e-9);
}

}  // namespace
}  // namespace inhand
