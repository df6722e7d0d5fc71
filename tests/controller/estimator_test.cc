#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/control/force_planner.h"
#include "core/control/pose_estimator.h"

namespace inhand {
namespace {

// four grip contacts on a 2.5 cm sphere, object frame
const std::array<Vec3, kNumFingers> kContacts = {Vec3(0.01, 0, -0.023), Vec3(-0.002, 0.012, 0.022),
                                                 Vec3(-0.005, 0, 0.024),
                                                 Vec3(-0.002, -0.012, 0.022)};
constexpr std::array<bool, kNumFingers> kAllGrip = {true, true, true, true};

Pose At(double angle, const Vec3& t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix();
  p.translation() = t;
  return p;
}

std::array<Vec3, kNumFingers> Points(const Pose& O) {
  std::array<Vec3, kNumFingers> p;
  for (int i = 0; i < kNumFingers; ++i) p[i] = O * kContacts[i];
  return p;
}

double Angle(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(PoseEstimator, ContactsCarryThePoseBetweenVisionFrames) {
  PoseEstimatorConfig c;
  c.position_time = c.orientation_time = 1.0;
  PoseEstimator est(c);
  const Vec3 c0(0.085, 0, 0.055);
  PoseEstimate vision{true, 0.0, At(0, c0)};
  ASSERT_TRUE(est.Update(vision, kAllGrip, Points(At(0, c0))));
  // the object turns 0.2 rad and moves 3 mm while vision stays on its first (stale) frame
  for (int k = 1; k <= 100; ++k) {
    const Pose truth = At(0.002 * k, c0 + Vec3(0, 0, 3e-5 * k));
    ASSERT_TRUE(est.Update(vision, kAllGrip, Points(truth)));
  }
  const Pose truth = At(0.2, c0 + Vec3(0, 0, 0.003));
  EXPECT_EQ(est.tracking_contacts(), 4);
  EXPECT_LT((est.pose().translation() - truth.translation()).norm(), 1e-9);
  EXPECT_LT(Angle(est.pose(), truth), 1e-9);
  // two contacts: translation only, the rotation stays
  const std::array<bool, kNumFingers> two = {true, false, true, false};
  const Pose moved = At(0.2, c0 + Vec3(0.001, 0, 0.003));
  est.Update(vision, two, Points(moved));
  EXPECT_EQ(est.tracking_contacts(), 2);
  EXPECT_LT((est.pose().translation() - moved.translation()).norm(), 1e-9);
}

TEST(PoseEstimator, AveragesVisionNoiseWhileTheContactsHold) {
  PoseEstimatorConfig c;
  c.position_time = 1.0;
  c.orientation_time = 0.03;
  PoseEstimator est(c);
  const Pose truth = At(0, Vec3(0.085, 0, 0.055));
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 0.005);
  double sq = 0;
  int count = 0;
  PoseEstimate held;
  for (int k = 0; k < 500 * 10; ++k) {  // 10 s at 500 Hz, vision at 25 Hz
    PoseEstimate v{true, (k / 20) * 0.04, truth};
    if (k % 20 == 0) v.pose.translation() += Vec3(n(rng), n(rng), n(rng));
    if (k % 20 == 0) held = v;
    est.Update(held, kAllGrip, Points(truth));
    if (k > 500 * 3) {
      sq += (est.pose().translation() - truth.translation()).squaredNorm();
      ++count;
    }
  }
  // vision alone is 5 mm per axis (8.7 mm in 3-D); the fused estimate is a fraction of it
  EXPECT_LT(std::sqrt(sq / count), 0.0025);
}

TEST(PoseEstimator, WithoutGripContactsItLowPassesVision) {
  PoseEstimatorConfig c;
  c.position_time = 0.1;
  PoseEstimator est(c);
  const std::array<bool, kNumFingers> none{};
  EXPECT_FALSE(est.Update(PoseEstimate{}, none, {}));
  est.Update(PoseEstimate{true, 0.0, At(0, Vec3::Zero())}, none, {});
  est.Update(PoseEstimate{true, 0.1, At(0, Vec3(0.01, 0, 0))}, none, {});
  EXPECT_NEAR(est.pose().translation().x(), 0.01 * (1 - std::exp(-1.0)), 1e-12);
}

TEST(ForcePlanner, GivenDirectionsThatCannotBalanceKeepTheGripLevel) {
  // the thumb's normal is not opposite the fingers' (as on a cylinder): no positive forces
  // along these directions balance, which must not inflate the forces
  ForcePlannerConfig c;
  c.grip_force = 1.0;
  c.min_force = 0.6;
  c.regularization = 0.01;
  const ForcePlanner planner(c);
  std::vector<PlannedContact> contacts(4);
  const Vec3 d[4] = {Vec3(-0.33, 0, 0.94), Vec3(0.125, 0, -0.99), Vec3(0.24, 0, -0.97),
                     Vec3(0.125, 0, -0.99)};
  const Vec3 p[4] = {Vec3(0.097, 0, 0.02), Vec3(0.081, 0.022, 0.085), Vec3(0.076, 0, 0.091),
                     Vec3(0.081, -0.022, 0.085)};
  for (int i = 0; i < 4; ++i) {
    contacts[i].point = p[i];
    contacts[i].direction = d[i];
  }
  const ForcePlan plan = planner.Plan(contacts);
  ASSERT_TRUE(plan.valid);
  double mean = 0;
  for (double f : plan.magnitude) {
    EXPECT_GE(f, c.min_force - 1e-9);
    mean += f / 4;
  }
  EXPECT_NEAR(mean, c.grip_force, 0.15);
  // the least-squares best: the thumb carries the most
  EXPECT_GT(plan.magnitude[0], plan.magnitude[2]);
}

}  // namespace
}  // namespace inhand
