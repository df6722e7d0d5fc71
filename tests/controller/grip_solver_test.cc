#include "core/control/grip_solver.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inhand {
namespace {

const Vec3 kCentre(0.085, 0.0, 0.055);
constexpr double kR = 0.025;  // sphere radius [m]

// a contact on the sphere at polar direction d (unit), its normal into the sphere
GripContact OnSphere(const Vec3& d) {
  GripContact c;
  c.point = kCentre + kR * d.normalized();
  c.normal = -d.normalized();
  return c;
}

// the Fig. 8 grasp's shape: the thumb under the sphere, F/M/R above it spread along y
std::vector<GripContact> ThreeFingerGrasp() {
  return {OnSphere(Vec3(0.2, 0.0, -1.0)), OnSphere(Vec3(-0.3, 0.5, 1.0)),
          OnSphere(Vec3(-0.3, -0.5, 1.0))};
}

void ExpectInsideCone(const GripSolution& s, const std::vector<GripContact>& c, double mu) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double nu = s.force[i].dot(c[i].normal);
    const double t = (s.force[i] - nu * c[i].normal).norm();
    EXPECT_NEAR(nu, s.normal[i], 1e-9);
    EXPECT_GT(nu, 0.0) << i;
    EXPECT_LE(t, mu * nu + 1e-9) << i;
  }
}

TEST(GripSolver, ThreeFingerSphereHoldsItsWeightInsideTheCones) {
  const GripSolverConfig config{.mu = 0.4 / 1.5, .edges = 8, .min_force = 0.3, .max_force = 4.0};
  const GripSolver solver(config);
  const std::vector<GripContact> c = ThreeFingerGrasp();
  // a 150 g sphere: the contacts must push 1.47 N up, the weight acting at the centre
  const Vec3 R(0, 0, 0.15 * 9.81);
  Vec3 centroid = Vec3::Zero();
  for (const GripContact& k : c) centroid += k.point / 3.0;
  const Vec3 M = (kCentre - centroid).cross(R);
  const GripSolution s = solver.Solve(c, R, M);
  ASSERT_TRUE(s.feasible);
  Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t i = 0; i < c.size(); ++i) {
    sum += s.force[i];
    moment += (c[i].point - kCentre).cross(s.force[i]);
  }
  // the object is in equilibrium about its own centre: the forces and the weight
  EXPECT_LT((sum - R).norm(), 1e-6);
  EXPECT_LT(moment.norm(), 1e-8);
  ExpectInsideCone(s, c, config.mu);
  for (double nu : s.normal) {
    EXPECT_GE(nu, config.min_force - 1e-9);
    EXPECT_LE(nu, config.max_force);
  }
  // the thumb under the sphere carries the weight
  EXPECT_GT(s.normal[0], s.normal[1]);
  EXPECT_GT(s.normal[0], s.normal[2]);
}

TEST(GripSolver, ANarrowConeCannotHoldASideLoadAndSaysSo) {
  // two opposed contacts along y; a load along z needs friction: with mu 0.05 and at most
  // 4 N per finger, at most 2 x 0.05 x 4 = 0.4 N can be carried, 1 N is asked
  std::vector<GripContact> c = {OnSphere(Vec3(0, 1, 0)), OnSphere(Vec3(0, -1, 0))};
  GripSolver narrow({.mu = 0.05, .edges = 8, .min_force = 0.3, .max_force = 4.0});
  const GripSolution s = narrow.Solve(c, Vec3(0, 0, 1.0), Vec3::Zero());
  EXPECT_FALSE(s.feasible);
  EXPECT_GT(s.residual_force, 0.5);
  // the least-residual answer stays inside the bounds: no runaway forces
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LE(s.force[i].norm(), 4.0 + 1e-9);
  ExpectInsideCone(s, c, 0.05);
  // the same load with mu 0.5 is carried
  GripSolver wide({.mu = 0.5, .edges = 8, .min_force = 0.3, .max_force = 4.0});
  EXPECT_TRUE(wide.Solve(c, Vec3(0, 0, 1.0), Vec3::Zero()).feasible);
}

TEST(GripSolver, TheNormalForcesAreTheLeastThatFrictionNeeds) {
  // two opposed contacts, load W along z shared by friction: each contact carries W/2
  // tangentially, so its normal force must be W / (2 mu) (a 4-sided pyramid with an edge
  // along z reaches mu exactly there); nothing more is pressed
  std::vector<GripContact> c = {OnSphere(Vec3(0, 1, 0)), OnSphere(Vec3(0, -1, 0))};
  const double mu = 0.5, W = 2.0;
  GripSolver solver({.mu = mu, .edges = 4, .min_force = 0.3, .max_force = 4.0});
  const GripSolution s = solver.Solve(c, Vec3(0, 0, W), Vec3::Zero());
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.normal[0], W / (2 * mu), 1e-6);
  EXPECT_NEAR(s.normal[1], W / (2 * mu), 1e-6);
  // no load: the minimum force each, and a grip level raises both to it
  const GripSolution idle = solver.Solve(c, Vec3::Zero(), Vec3::Zero());
  ASSERT_TRUE(idle.feasible);
  EXPECT_NEAR(idle.normal[0], 0.3, 1e-6);
  EXPECT_NEAR(idle.normal[1], 0.3, 1e-6);
  const GripSolution held = solver.Solve(c, Vec3::Zero(), Vec3::Zero(), 1.0);
  ASSERT_TRUE(held.feasible);
  EXPECT_NEAR(held.normal[0] + held.normal[1], 2.0, 1e-6);
}

TEST(GripSolver, BoundsHoldAndAnOverloadSaturates) {
  const GripSolverConfig config{.mu = 0.3, .edges = 8, .min_force = 0.5, .max_force = 2.0};
  const GripSolver solver(config);
  const std::vector<GripContact> c = ThreeFingerGrasp();
  // a light load: every contact at least min_force
  const GripSolution light = solver.Solve(c, Vec3(0, 0, 0.2), Vec3::Zero());
  ASSERT_TRUE(light.feasible);
  for (double nu : light.normal) EXPECT_GE(nu, 0.5 - 1e-9);
  // 5 N up needs more than three 2 N fingers can give: saturated, every |f| <= max_force
  const GripSolution heavy = solver.Solve(c, Vec3(0, 0, 5.0), Vec3::Zero());
  EXPECT_FALSE(heavy.feasible);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LE(heavy.force[i].norm(), 2.0 + 1e-9);
  ExpectInsideCone(heavy, c, config.mu);
}

TEST(GripSolver, AFixedContactPressesAlongItsNormalAndIsBalanced) {
  // an explorer's 0.1 N along its normal: the others balance it
  std::vector<GripContact> c = ThreeFingerGrasp();
  GripContact explorer = OnSphere(Vec3(1, 0, 0));
  explorer.fixed_force = 0.1;
  c.push_back(explorer);
  const GripSolver solver({.mu = 0.3, .edges = 8, .min_force = 0.3, .max_force = 4.0});
  const GripSolution s = solver.Solve(c, Vec3::Zero(), Vec3::Zero());
  ASSERT_TRUE(s.feasible);
  EXPECT_LT((s.force[3] - 0.1 * explorer.normal).norm(), 1e-12);
  Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t i = 0; i < c.size(); ++i) {
    sum += s.force[i];
    moment += (c[i].point - s.centroid).cross(s.force[i]);
  }
  EXPECT_LT(sum.norm(), 1e-6);
  EXPECT_LT(moment.norm(), 1e-8);
}

// (S2'): asked for a moment about the grasp's normal that only friction can give (the sphere's
// spin, 10 mN m: more than the cones carry at the level), the solver squeezes above its level to
// balance it exactly; with a band at least that large it leaves the moment to the band and keeps
// the level. A zero band is (S2) itself: the same solution, bit for bit.
TEST(GripSolver, AMomentBandLeavesAMomentWithinItUnbalancedAtTheLevel) {
  const GripSolver solver({.mu = 0.4 / 1.5, .edges = 4, .min_force = 0.3, .max_force = 4.0});
  std::vector<GripContact> c = ThreeFingerGrasp();
  c.push_back(OnSphere(Vec3(-0.3, 0.0, 1.0)));
  const Vec3 spin = 0.01 * (c[0].point - kCentre).normalized();
  const double level = 0.5, least = level * 4;
  auto total = [](const GripSolution& s) {
    double t = 0.0;
    for (double nu : s.normal) t += nu;
    return t;
  };
  const GripSolution exact = solver.Solve(c, Vec3::Zero(), spin, level);
  ASSERT_TRUE(exact.feasible);
  EXPECT_LT(exact.residual_moment, 1e-9);
  EXPECT_GT(total(exact), 1.5 * least);
  const GripSolution banded = solver.Solve(c, Vec3::Zero(), spin, level, 0.0101);
  EXPECT_TRUE(banded.feasible);
  EXPECT_NEAR(total(banded), least, 1e-9);
  EXPECT_LT(banded.residual_force, 1e-9);
  EXPECT_LE(banded.residual_moment, 0.0101 * std::sqrt(3.0));
  // half the band: half the moment is balanced, for less squeeze than the exact balance
  const GripSolution half = solver.Solve(c, Vec3::Zero(), spin, level, 0.005);
  EXPECT_TRUE(half.feasible);
  EXPECT_GT(total(half), least + 1e-6);
  EXPECT_LT(total(half), total(exact) - 1e-6);
  const GripSolution zero = solver.Solve(c, Vec3::Zero(), spin, level, 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(zero.force[i], exact.force[i]) << i;
}

// GripContact::stick: where the force the level asks over the floors (no load) may go to
// either of two mirror-image contacts (F and R) at the same cost, a small stick on one sends
// it there; the total is unchanged
TEST(GripSolver, AStickBreaksATieBetweenEquallyGoodPlansTowardsTheStickingContact) {
  const GripSolver solver({.mu = 0.4 / 1.5, .edges = 4, .min_force = 0.3, .max_force = 4.0});
  const std::vector<GripContact> base = ThreeFingerGrasp();
  auto solve = [&](int sticking) {
    std::vector<GripContact> c = base;
    if (sticking >= 0) c[sticking].stick = 0.01;
    return solver.Solve(c, Vec3::Zero(), Vec3::Zero(), 1.0);
  };
  const GripSolution f = solve(1), r = solve(2), none = solve(-1);
  ASSERT_TRUE(f.feasible && r.feasible && none.feasible);
  auto total = [](const GripSolution& s) { return s.normal[0] + s.normal[1] + s.normal[2]; };
  EXPECT_NEAR(total(f), total(none), 1e-9);
  EXPECT_NEAR(total(r), total(none), 1e-9);
  EXPECT_GT(f.normal[1], r.normal[1] + 0.05);
  EXPECT_GT(r.normal[2], f.normal[2] + 0.05);
}

}  // namespace
}  // namespace inhand
