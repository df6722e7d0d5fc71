// ResultantReach (core/control/resultant_reach.h): the anti-windup bound of the resultant by
// what the grip contacts' normals reach
#include "core/control/resultant_reach.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inhand {
namespace {

constexpr double kMu = 0.4 / 1.5;

// a box between the thumb (below, +z) and three fingers (above, -z): every normal is ±z, so
// the normals reach nothing along x and y, and a resultant there is friction only
TEST(ResultantReach, FlatFacesKeepOnlyTheGripsFrictionAcrossTheirNormals) {
  const std::vector<Vec3> n = {Vec3::UnitZ(), -Vec3::UnitZ(), -Vec3::UnitZ(), -Vec3::UnitZ()};
  const std::vector<double> f = {2.0, 0.6, 0.6, 0.6};  // 3.8 N pressed
  const ResultantReach r = NormalReach(n, f, kMu, 0.1, 1.0);
  const Vec3 c = r.Clamp(Vec3(-2.0, 0.5, 1.5));
  EXPECT_NEAR(c.z(), 1.5, 1e-9);                     // along the normals: all of it
  EXPECT_NEAR(c.head<2>().norm(), kMu * 3.8, 1e-9);  // across: μ Σν
  EXPECT_NEAR(c.x() / c.y(), -4.0, 1e-9);            // in the asked direction
  EXPECT_LT((r.Clamp(Vec3(0.3, -0.2, -1)) - Vec3(0.3, -0.2, -1)).norm(), 1e-12);  // under it
  // none of the friction (φ = 0): nothing across the normals
  const Vec3 c0 = NormalReach(n, f, kMu, 0.1, 0.0).Clamp(Vec3(-2.0, 0.5, 1.5));
  EXPECT_LT((c0 - Vec3(0, 0, 1.5)).norm(), 1e-9);
}

// normals meeting at a centre from directions that span space (a sphere gripped from four
// sides): every direction is reached, the resultant is left as it is
TEST(ResultantReach, NormalsThatSpanSpaceLeaveTheResultant) {
  std::vector<Vec3> n = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  for (Vec3& v : n) v.normalize();
  const ResultantReach r = NormalReach(n, {1, 1, 1, 1}, kMu, 0.5, 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.reach[k], 1.0, 1e-9);
  const Vec3 v(-3.0, 1.0, 2.0);
  EXPECT_LT((r.Clamp(v) - v).norm(), 1e-12);
}

// frame-free: the same grasp turned (no gravity axis, no palm axis in the law) gives the same
// bound along the turned directions
TEST(ResultantReach, TheBoundTurnsWithTheGrasp) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  // a cylinder's side: normals perpendicular to its axis (x)
  const std::vector<Vec3> n = {Vec3(0, 0, 1), Vec3(0, 0.6, -0.8), Vec3(0, -0.6, -0.8)};
  const std::vector<double> f = {2.0, 1.0, 1.0};
  std::vector<Vec3> turned;
  for (const Vec3& v : n) turned.push_back(R * v);
  const ResultantReach a = NormalReach(n, f, kMu, 0.1, 0.5);
  const ResultantReach b = NormalReach(turned, f, kMu, 0.1, 0.5);
  const Vec3 v(-1.5, 0.7, 3.0);
  EXPECT_LT((R * a.Clamp(v) - b.Clamp(R * v)).norm(), 1e-9);
  // along the axis: half the grip's friction; the rest of v untouched
  EXPECT_LT((a.Clamp(v) - Vec3(-0.5 * kMu * 4.0, 0.7, 3.0)).norm(), 1e-9);
}

// partly reached: a direction with a small share of the normals' scatter keeps share / κ of
// its component (and, above it, only the friction)
TEST(ResultantReach, APartlyReachedDirectionKeepsItsShare) {
  // normals tilted ±0.1 rad about y out of ±z: the scatter's x share is tan² 0.1 of z's
  const double a = 0.1, s = std::sin(a), c = std::cos(a);
  const std::vector<Vec3> n = {Vec3(s, 0, c), Vec3(-s, 0, c), Vec3(s, 0, -c), Vec3(-s, 0, -c)};
  const std::vector<double> f = {1, 1, 1, 1};
  const double share = std::pow(std::tan(a), 2);
  const double kappa = 0.1;
  EXPECT_NEAR(NormalReach(n, f, kMu, kappa, 0.0).Clamp(Vec3(-4, 0, 0)).x(), -4.0 * share / kappa,
              1e-9);
  EXPECT_NEAR(NormalReach(n, f, kMu, kappa, 1.0).Clamp(Vec3(-4, 0, 0)).x(),
              -4.0 * share / kappa - kMu * 4.0, 1e-9);
  // a κ below the share counts it as reached
  EXPECT_NEAR(NormalReach(n, f, kMu, share / 2, 0.0).Clamp(Vec3(-4, 0, 0)).x(), -4.0, 1e-9);
}

TEST(ResultantReach, OneContactOrOffBoundsNothing) {
  const Vec3 v(-5.0, 2.0, 1.0);
  EXPECT_EQ(NormalReach({Vec3::UnitZ()}, {1.0}, kMu, 0.1, 0.0).Clamp(v), v);
  EXPECT_EQ(NormalReach({Vec3::UnitZ(), -Vec3::UnitZ()}, {1, 1}, kMu, 0.0, 0.0).Clamp(v), v);
}

}  // namespace
}  // namespace inhand
