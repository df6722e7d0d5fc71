#include <gtest/gtest.h>

#include <algorithm>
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

// the noise vision leaves in the position estimate (what the translation feedback's deadband
// scales with, LocalControllerConfig::noise_deadband): stated, and as measured
TEST(PoseEstimator, StatesThePositionNoiseItLeavesInTheEstimate) {
  PoseEstimatorConfig c;
  c.position_time = 1.0;
  PoseEstimator est(c);
  const Pose truth = At(0, Vec3(0.085, 0, 0.055));
  const Vec3 sigma(0.005, 0.002, 0.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 sq = Vec3::Zero();
  int count = 0;
  PoseEstimate held;
  for (int k = 0; k < 500 * 60; ++k) {  // 60 s at 500 Hz, vision at 25 Hz
    if (k % 20 == 0) {
      held = PoseEstimate{true, (k / 20) * 0.04, truth};
      held.pose.translation() += sigma.cwiseProduct(Vec3(n(rng), n(rng), n(rng)));
      held.position_sigma = sigma;
    }
    est.Update(held, kAllGrip, Points(truth));
    if (k > 500 * 5) {
      sq += (est.pose().translation() - truth.translation()).cwiseAbs2();
      ++count;
    }
  }
  // g = 1 - exp(-0.04): σ sqrt(g / (2 - g)) = 0.14 σ
  const double g = 1 - std::exp(-0.04);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(est.position_noise()[k], sigma[k] * std::sqrt(g / (2 - g)), 1e-12) << k;
    // the estimate's error is what it states (an EMA of the noise; the contacts hold it)
    EXPECT_NEAR(std::sqrt(sq[k] / count), est.position_noise()[k], 0.2 * sigma[k] * 0.14) << k;
  }
  EXPECT_GT(est.position_noise().x(), 6e-4);
  // exact vision states none
  PoseEstimator exact(c);
  exact.Update(PoseEstimate{true, 0.0, truth}, kAllGrip, Points(truth));
  exact.Update(PoseEstimate{true, 0.04, truth}, kAllGrip, Points(truth));
  EXPECT_TRUE(exact.position_noise().isZero());
}

TEST(PoseEstimator, WithoutGripContactsItLowPassesVision) {
  PoseEstimatorConfig c;
  c.position_time = 0.1;
  PoseEstimator est(c);
  const std::array<bool, kNumFingers> none{};
  std::array<Vec3, kNumFingers> nowhere;
  nowhere.fill(Vec3::Zero());
  EXPECT_FALSE(est.Update(PoseEstimate{}, none, nowhere));
  est.Update(PoseEstimate{true, 0.0, At(0, Vec3::Zero())}, none, nowhere);
  est.Update(PoseEstimate{true, 0.1, At(0, Vec3(0.01, 0, 0))}, none, nowhere);
  EXPECT_NEAR(est.pose().translation().x(), 0.01 * (1 - std::exp(-1.0)), 1e-12);
}

// vision frames at 30 Hz over the ticks of a 500 Hz controller: each orientation the rotation
// vector noise (σ per axis) on the truth, position exact
struct NoisyVision {
  explicit NoisyVision(double sigma, unsigned seed = 3) : sigma(sigma), rng(seed), n(0.0, 1.0) {}
  // the frame the controller sees at tick k (a new one every 1/30 s)
  const PoseEstimate& At(int k, const Pose& truth) {
    const int frame = (k * 30) / 500;
    if (frame != last) {
      last = frame;
      v.valid = true;
      v.stamp = frame / 30.0;
      v.pose = truth;
      const Vec3 r(n(rng), n(rng), n(rng));
      v.pose.linear() = RotationFromVector(sigma * r) * truth.linear();
      v.orientation_sigma = Vec3::Constant(sigma);
    }
    return v;
  }
  double sigma;
  std::mt19937 rng;
  std::normal_distribution<double> n;
  PoseEstimate v;
  int last = -1;
};

TEST(PoseEstimator, RollingFingertipsCarryTheObjectWhereTheContactPointsDoNot) {
  // the fingertips turn with the object (sticking, rolling at the contact: the tip's material
  // point at the contact moves with the object's) while the sensed contact points stay where
  // they are in the palm, as a contact that rolls over both surfaces
  PoseEstimatorConfig c;
  c.position_time = c.orientation_time = 1.0;
  const Vec3 c0(0.085, 0, 0.055);
  const PoseEstimate vision{true, 0.0, At(0, c0)};
  const std::array<Vec3, kNumFingers> points = Points(At(0, c0));
  std::array<Pose, kNumFingers> tips;
  for (int i = 0; i < kNumFingers; ++i) tips[i] = At(0, points[i] + Vec3(0, 0, 0.01));
  for (bool rolling : {true, false}) {
    c.rolling = rolling;
    PoseEstimator est(c);
    const std::array<Pose, kNumFingers> tips0 = tips;
    for (int k = 0; k <= 100; ++k) {
      const Pose motion = At(0.002 * k, c0) * At(0, c0).inverse();
      std::array<Pose, kNumFingers> moved;
      for (int i = 0; i < kNumFingers; ++i) moved[i] = motion * tips0[i];
      ASSERT_TRUE(est.Update(vision, kAllGrip, points, moved));
    }
    const double error = Angle(est.pose(), At(0.2, c0));
    if (rolling)
      EXPECT_LT(error, 1e-9);
    else
      EXPECT_NEAR(error, 0.2, 1e-9);  // the points stood still: so does the estimate
  }
}

// the RMS orientation error of the estimate over the last second of 4 s while the object turns
// at `rate` [rad/s] about x and the contacts carry `carry` of that rotation
double OrientationRms(const PoseEstimatorConfig& c, double sigma, double rate, double carry,
                      unsigned seed) {
  PoseEstimator est(c);
  NoisyVision vision(sigma, seed);
  const Vec3 c0(0.085, 0, 0.055);
  double sq = 0;
  int count = 0;
  for (int k = 0; k < 500 * 4; ++k) {
    const double angle = rate * k / 500.0;
    const Pose truth = At(angle, c0);
    est.Update(vision.At(k, truth), kAllGrip, Points(At(carry * angle, c0)));
    if (k >= 500 * 3) {
      sq += std::pow(Angle(est.pose(), truth), 2);
      ++count;
    }
  }
  return std::sqrt(sq / count);
}

TEST(PoseEstimator, AveragesOrientationNoiseWhileTheContactsHoldTheObjectStill) {
  // σ 0.05 rad per axis (0.087 rad in 3-D): the estimate of an object held still is a small
  // fraction of it (many frames averaged), and below the model of d 0.03 rad/√s without the
  // drift detection (0.0165 rad per axis in steady state)
  const PoseEstimatorConfig c;
  PoseEstimatorConfig old = c;
  old.orientation_drift = 0.03;
  old.innovation_time = 0;
  for (unsigned seed : {1u, 2u, 3u}) {
    const double rms = OrientationRms(c, 0.05, 0, 1.0, seed);
    EXPECT_LT(rms, 0.015);
    EXPECT_LT(rms, 0.8 * OrientationRms(old, 0.05, 0, 1.0, seed));
  }
}

TEST(PoseEstimator, VisionTakesOverWhereTheContactsMissPartOfTheRotation) {
  // the contacts carry only 0.7 of a 0.1 rad/s rotation (rolling): 0.03 rad/s of drift the
  // random walk of d 0.01 rad/√s does not expect; the innovation's mean shows it
  const PoseEstimatorConfig c;
  PoseEstimatorConfig blind = c;
  blind.innovation_time = 0;
  for (unsigned seed : {1u, 2u}) {
    const double rms = OrientationRms(c, 0.05, 0.1, 0.7, seed);
    EXPECT_LT(rms, 0.03);
    EXPECT_LT(rms, 0.7 * OrientationRms(blind, 0.05, 0.1, 0.7, seed));
  }
  // exact vision (σ 0) is taken as it is
  EXPECT_LT(OrientationRms(c, 0.0, 0.1, 0.7, 1), 1e-9 + 0.03 / 30);
}

// the Fig. 8 motion (0 -> 0.2 -> 0 rad about x, min-jerk, 2 s each way, then 1 s still) of an
// object that also spins about z by `spin` rad per rad about x, which the contacts do not show
// (they carry the turn about x only); the RMS orientation error of the estimate over the motion
double SpinRms(PoseEstimator& est, double sigma, double spin, unsigned seed) {
  NoisyVision vision(sigma, seed);
  const Vec3 c0(0.085, 0, 0.055);
  auto angle = [](double t) {
    const double s = std::clamp(t < 2 ? t / 2 : (4 - t) / 2, 0.0, 1.0);
    return 0.2 * s * s * s * (10 - 15 * s + 6 * s * s);
  };
  double sq = 0;
  int count = 0;
  for (int k = -500 * 2; k < 500 * 5; ++k) {  // 2 s held still first
    const double a = k < 0 ? 0.0 : angle(k / 500.0);
    Pose truth = At(a, c0);
    truth.linear() = Eigen::AngleAxisd(spin * a, Vec3::UnitZ()).toRotationMatrix() * truth.linear();
    est.Update(vision.At(k + 500 * 2, truth), kAllGrip, Points(At(a, c0)));
    if (k >= 0) {
      sq += std::pow(Angle(est.pose(), truth), 2);
      ++count;
    }
  }
  return std::sqrt(sq / count);
}
double SpinRms(const PoseEstimatorConfig& c, double sigma, double spin, unsigned seed,
               Eigen::Matrix3d* gain = nullptr) {
  PoseEstimator est(c);
  const double rms = SpinRms(est, sigma, spin, seed);
  if (gain) *gain = est.carry_gain();
  return rms;
}

// the carry bias on, with the drift terms the tests below learn it with
PoseEstimatorConfig CarryBiasOn() {
  PoseEstimatorConfig c;
  c.carry_bias = 0.3;
  c.carry_drift = 0.1;
  c.orientation_drift = 0.002;
  c.innovation_bound = 3.0;
  return c;
}

TEST(PoseEstimator, TheCarryBiasLearnsTheShareOfARotationTheContactsMiss) {
  // 0.3 rad about z per rad about x that no contact shows (the Fig. 8 grasp's spin about its
  // axis): the scalar filter lags it by what the random walk allows; the carry bias learns G_zx
  // from the innovations and turns the estimate by it as the contacts carry the turn
  const PoseEstimatorConfig off;
  PoseEstimatorConfig on = CarryBiasOn();
  double sum_on = 0, sum_off = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    Eigen::Matrix3d g;
    const double rms = SpinRms(on, 0.05, 0.3, seed, &g);
    const double rms_off = SpinRms(off, 0.05, 0.3, seed);
    sum_on += rms;
    sum_off += rms_off;
    EXPECT_GT(g(2, 0), 0.1) << seed;  // learned towards the true 0.3
    EXPECT_LT(g(2, 0), 0.5) << seed;
  }
  // measured: 0.011-0.019 against 0.015-0.026 (mean 0.75 of it), G_zx 0.18-0.39
  EXPECT_LT(sum_on, 0.8 * sum_off);
  // and with vision that is exact but weighed as 0.05 rad, G comes out as it is
  on.orientation_sigma = Vec3::Constant(0.05);
  Eigen::Matrix3d g;
  SpinRms(on, 0.0, 0.3, 1, &g);
  EXPECT_NEAR(g(2, 0), 0.3, 0.08);
  EXPECT_NEAR(g(0, 0), 0.0, 0.05);
}

TEST(PoseEstimator, ANewGraspForgetsTheCarryBiasOfTheLastOne) {
  // one grasp spins the object +0.3 rad about z per rad about x, the next (after a regrasp)
  // -0.3: forgotten at the switch, the second grasp's share is learned from its own prior;
  // kept, the first grasp's share is still most of what the estimate believes
  PoseEstimatorConfig on = CarryBiasOn();
  on.orientation_sigma = Vec3::Constant(0.05);
  PoseEstimator kept(on), forgot(on);
  SpinRms(kept, 0.0, 0.3, 1);
  SpinRms(forgot, 0.0, 0.3, 1);
  ASSERT_GT(forgot.carry_gain()(2, 0), 0.2);
  forgot.ForgetCarryBias();
  EXPECT_TRUE(forgot.carry_gain().isZero());
  // the estimate itself is kept: the pose does not jump
  EXPECT_LT(Angle(forgot.pose(), kept.pose()), 1e-12);
  const double rms_kept = SpinRms(kept, 0.0, -0.3, 1);
  const double rms_forgot = SpinRms(forgot, 0.0, -0.3, 1);
  EXPECT_LT(forgot.carry_gain()(2, 0), -0.2);
  EXPECT_GT(kept.carry_gain()(2, 0), forgot.carry_gain()(2, 0) + 0.05);
  EXPECT_LT(rms_forgot, rms_kept);
}

TEST(PoseEstimator, TheCarryBiasIsOffByDefaultAndLeavesExactVisionAsItIs) {
  EXPECT_EQ(PoseEstimatorConfig{}.carry_bias, 0.0);
  const PoseEstimatorConfig on = CarryBiasOn();
  // exact vision is taken at once either way: the same estimate, tick by tick
  PoseEstimator a(PoseEstimatorConfig{}), b(on);
  NoisyVision vision(0.0, 1);
  const Vec3 c0(0.085, 0, 0.055);
  for (int k = 0; k < 1000; ++k) {
    const Pose truth = At(0.0004 * k, c0);
    const PoseEstimate& v = vision.At(k, truth);
    a.Update(v, kAllGrip, Points(At(0.0003 * k, c0)));
    b.Update(v, kAllGrip, Points(At(0.0003 * k, c0)));
    ASSERT_LT(Angle(a.pose(), b.pose()), 1e-12) << k;
  }
  EXPECT_TRUE(b.carry_gain().isZero());
}

TEST(PoseEstimator, TheAssumedNoiseIsSetPerAxis) {
  // vision claims to be exact; the controller assumes 0.05 rad about x and y and trusts z
  PoseEstimatorConfig c;
  c.orientation_sigma = Vec3(0.05, 0.05, -1.0);
  PoseEstimator est(c);
  const Pose truth = At(0, Vec3(0.085, 0, 0.055));
  PoseEstimate v{true, 0.0, truth};
  est.Update(v, kAllGrip, Points(truth));
  // one frame 0.05 rad off about x and about z
  v.stamp = 1.0 / 30;
  v.pose.linear() = RotationFromVector(Vec3(0.05, 0, 0.05)) * truth.linear();
  est.Update(v, kAllGrip, Points(truth));
  const Vec3 r = RotationVector(est.pose().linear() * truth.linear().transpose());
  EXPECT_NEAR(r.z(), 0.05, 1e-3);  // z: the stated (exact) vision, taken at once
  EXPECT_GT(r.x(), 0.0);           // x: weighed with the assumed noise, a part of the way
  EXPECT_LT(r.x(), 0.05 * 0.9);
  EXPECT_GT(est.orientation_variance().x(), 0.0);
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
