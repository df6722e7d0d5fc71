#include <gtest/gtest.h>

#include <random>

#include "core/control/finger_ik.h"
#include "tests/controller/test_util.h"

namespace inhand {
namespace {

using testing::Hand;

FingerJoints RandomWithin(std::mt19937* rng, const FingerJoints& lo, const FingerJoints& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  FingerJoints q;
  for (int j = 0; j < kJointsPerFinger; ++j) q[j] = lo[j] + u(*rng) * (hi[j] - lo[j]);
  return q;
}

// an IK that iterates to `tolerance` without the per-tick joint-step bound
FingerIk Converging(double tolerance) {
  IkConfig c;
  c.max_iterations = 60;
  c.max_joint_step = 10.0;
  c.tolerance = tolerance;
  return FingerIk(Hand(), c);
}

TEST(FingerIk, ReachesReachableTargets) {
  const FingerIk ik = Converging(1e-6);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.15);
  int solved = 0, total = 0;
  for (Finger f : kAllFingers) {
    const FingerJoints lo = Hand().Lower(f), hi = Hand().Upper(f);
    for (int trial = 0; trial < 100; ++trial) {
      // a target the finger reaches from inside its limits, and a nearby seed
      const FingerJoints q_goal = RandomWithin(&rng, 0.9 * lo, 0.9 * hi);
      const Vec3 target = Hand().TipPosition(f, q_goal);
      FingerJoints seed = q_goal;
      for (int j = 0; j < kJointsPerFinger; ++j) seed[j] += n(rng);
      const IkResult r = ik.Solve(f, target, seed, q_goal);
      ++total;
      if (r.residual < 1e-4) ++solved;
      EXPECT_TRUE((r.q.array() >= lo.array()).all() && (r.q.array() <= hi.array()).all());
    }
  }
  // near-singular straight fingers may converge slowly; nearly all must be within 0.1 mm
  EXPECT_GE(solved, total * 97 / 100) << solved << " of " << total;
}

// link_target (FingerIk::Solve): the null space places the distal joint; the tip target keeps
// priority. A posture q_goal near the seed q0 gives a tip and a distal-joint target the finger
// reaches together: with the link target the IK finds both, with the posture pull (towards
// q0) the tip only, its distal joint never nearer
TEST(FingerIk, ALinkTargetPlacesTheDistalJointTheTipKeepsPriority) {
  const FingerIk ik = Converging(1e-9);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 0.1);
  int placed = 0, total = 0;
  for (Finger f : kAllFingers) {
    const FingerJoints lo = Hand().Lower(f), hi = Hand().Upper(f);
    for (int trial = 0; trial < 40; ++trial) {
      const FingerJoints q0 = RandomWithin(&rng, 0.6 * lo, 0.6 * hi);
      FingerJoints q_goal = q0;
      for (int j = 0; j < kJointsPerFinger; ++j) q_goal[j] += n(rng) * 0.3;
      q_goal = q_goal.cwiseMax(0.6 * lo).cwiseMin(0.6 * hi);
      const Vec3 tip = Hand().TipPosition(f, q_goal);
      const Vec3 link = ik.DistalJoint(f, q_goal);
      const IkResult with = ik.Solve(f, tip, q0, q0, &link);
      const IkResult without = ik.Solve(f, tip, q0, q0);
      ++total;
      // the tip first, either way
      EXPECT_LT(with.residual, 1e-4) << Letter(f) << " " << trial;
      const double d_with = (ik.DistalJoint(f, with.q) - link).norm();
      const double d_without = (ik.DistalJoint(f, without.q) - link).norm();
      EXPECT_LE(d_with, d_without + 1e-6) << Letter(f) << " " << trial;
      if (with.residual < 1e-4 && d_with < 1e-4) ++placed;
    }
  }
  // the target pair comes from one posture: nearly always both are met
  EXPECT_GE(placed, total * 9 / 10) << placed << " of " << total;
}

// IkResult::distal is the distal joint at the solution (the controller reuses it as the next
// tick's link-target base instead of another chain pass): exactly DistalJoint(f, q)
TEST(FingerIk, TheResultCarriesTheDistalJointOfItsSolution) {
  IkConfig c;  // the shipped ik block: 8 iterations, a 0.2 rad step bound
  const FingerIk ik(Hand(), c);
  std::mt19937 rng(11);
  for (Finger f : kAllFingers) {
    const FingerJoints lo = Hand().Lower(f), hi = Hand().Upper(f);
    for (int trial = 0; trial < 20; ++trial) {
      const FingerJoints q0 = RandomWithin(&rng, 0.8 * lo, 0.8 * hi);
      const FingerJoints q1 = RandomWithin(&rng, 0.8 * lo, 0.8 * hi);
      const Vec3 tip = Hand().TipPosition(f, q1);
      const Vec3 link = ik.DistalJoint(f, q1);
      for (const Vec3* l : {static_cast<const Vec3*>(nullptr), &link}) {
        const IkResult r = ik.Solve(f, tip, q0, q0, l);
        EXPECT_TRUE(r.distal == ik.DistalJoint(f, r.q)) << Letter(f) << " " << trial;
      }
    }
  }
}

TEST(FingerIk, NeverLeavesJointLimits) {
  const FingerIk ik(Hand(), IkConfig{});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (Finger f : kAllFingers) {
    const FingerJoints lo = Hand().Lower(f), hi = Hand().Upper(f);
    FingerJoints q = 0.5 * (lo + hi);
    for (int k = 0; k < 300; ++k) {
      // far, mostly unreachable targets
      const Vec3 target(u(rng), u(rng), u(rng));
      q = ik.Solve(f, target, q, 0.5 * (lo + hi)).q;
      ASSERT_TRUE((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all())
          << Letter(f) << " " << q.transpose();
    }
  }
}

TEST(FingerIk, BoundsTheJointStepPerCall) {
  IkConfig c;
  c.max_joint_step = 0.05;
  const FingerIk ik(Hand(), c);
  const FingerJoints seed(0, 0.3, 0.3, 0.3);
  const Vec3 far = Hand().TipPosition(Finger::kFore, FingerJoints(0.3, 1.2, 1.0, 0.8));
  const IkResult r = ik.Solve(Finger::kFore, far, seed, seed);
  EXPECT_LE((r.q - seed).cwiseAbs().maxCoeff(), 0.05 + 1e-12);
  EXPECT_FALSE(r.converged);
}

}  // namespace
}  // namespace inhand
