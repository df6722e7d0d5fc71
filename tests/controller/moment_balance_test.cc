#include "core/control/moment_balance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inhand {
namespace {

const Vec3 kCentre(0.085, 0.0, 0.055);

struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();  // about kCentre
};

// the wrench of forces along u_i whose normal components are a_i (the normal force is what
// the finger regulates)
Wrench Of(const std::vector<BalanceContact>& c, const std::vector<Vec3>& u) {
  Wrench w;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3 f = u[i] * (c[i].force / u[i].dot(c[i].normal));
    w.force += f;
    w.moment += (c[i].point - kCentre).cross(f);
  }
  return w;
}

// the local grasp on a box 4.6 cm high: the thumb under it 2 cm further from the palm (+x) than
// the middle finger above it, F and R on the top face beside M; normals +-z
std::vector<BalanceContact> BoxGrasp() {
  return {{kCentre + Vec3(0.012, 0, -0.023), Vec3::UnitZ(), 2.0},
          {kCentre + Vec3(-0.004, 0.022, 0.023), -Vec3::UnitZ(), 0.7},
          {kCentre + Vec3(-0.009, 0, 0.023), -Vec3::UnitZ(), 0.6},
          {kCentre + Vec3(-0.004, -0.022, 0.023), -Vec3::UnitZ(), 0.7}};
}

TEST(MomentBalance, NormalsThroughTheCentreStayNormals) {
  // a sphere: every normal points at its centre, the normal forces have no moment about it
  const double r = 0.037;
  std::vector<BalanceContact> c;
  for (const Vec3& d :
       {Vec3(0.3, 0, -1), Vec3(-0.1, 0.6, 0.8), Vec3(-0.2, 0, 1), Vec3(-0.1, -0.6, 0.8)})
    c.push_back({kCentre + r * d.normalized(), -d.normalized(), 1.0});
  const std::vector<Vec3> u = BalanceMoments(c, kCentre, 0.27);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LT((u[i] - c[i].normal).norm(), 1e-9);
}

TEST(MomentBalance, CancelsTheCoupleOfOffsetContactsOnParallelFaces) {
  const std::vector<BalanceContact> c = BoxGrasp();
  std::vector<Vec3> n;
  for (const BalanceContact& b : c) n.push_back(b.normal);
  // along the normals: a couple about y of about 0.03 N m
  EXPECT_GT(std::abs(Of(c, n).moment.y()), 0.02);
  const std::vector<Vec3> u = BalanceMoments(c, kCentre, 1.0);
  const Wrench w = Of(c, u), w0 = Of(c, n);
  EXPECT_LT(w.moment.norm(), 1e-4);
  // the resultant is the normal forces' (the tangential parts sum to zero, up to the damping:
  // under a milli-newton of 4 N)
  EXPECT_LT((w.force - w0.force).norm(), 1e-3);
  for (const Vec3& d : u) EXPECT_NEAR(d.norm(), 1.0, 1e-12);
}

TEST(MomentBalance, StaysInsideTheAssumedFrictionCone) {
  const std::vector<BalanceContact> c = BoxGrasp();
  const double cap = 0.4 / 1.5;
  const std::vector<Vec3> u = BalanceMoments(c, kCentre, cap);
  std::vector<Vec3> n;
  for (const BalanceContact& b : c) n.push_back(b.normal);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double cos = u[i].dot(c[i].normal);
    ASSERT_GT(cos, 0.0);
    EXPECT_LE(std::sqrt(1 - cos * cos) / cos, cap + 1e-9);
  }
  // capped, the couple is still reduced
  EXPECT_LT(Of(c, u).moment.norm(), 0.5 * Of(c, n).moment.norm());
}

TEST(MomentBalance, FixedContactsAddMomentButKeepTheirNormal) {
  std::vector<BalanceContact> c = BoxGrasp();
  c[3].adjustable = false;  // R explores at a set force
  c[3].force = 0.1;
  const std::vector<Vec3> u = BalanceMoments(c, kCentre, 1.0);
  EXPECT_TRUE(u[3].isApprox(c[3].normal));
  EXPECT_LT(Of(c, u).moment.norm(), 1e-4);
  // one adjustable contact cannot balance anything: the normals come back
  for (int i = 1; i < 4; ++i) c[i].adjustable = false;
  const std::vector<Vec3> one = BalanceMoments(c, kCentre, 1.0);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_TRUE(one[i].isApprox(c[i].normal));
}

// the Fig. 8 grasp on a sphere (r 3.7 cm to the tip centres' contact points): the thumb under
// it, its normal tilted off the vertical, F, M, R above
std::vector<BalanceContact> SphereGrasp() {
  const double r = 0.037;
  std::vector<BalanceContact> c;
  for (const Vec3& d :
       {Vec3(0.33, 0, -0.94), Vec3(-0.1, 0.59, 0.8), Vec3(-0.24, 0, 0.97), Vec3(-0.1, -0.59, 0.8)})
    c.push_back({kCentre + r * d.normalized(), -d.normalized(), 1.0});
  c[0].force = 2.0;
  return c;
}

TEST(MomentBalance, TangentialPartsCarryTheLoadTheNormalsMiss) {
  // the normal forces of the sphere grasp miss a resultant: their own net force (the thumb's
  // sideways push, the three fingers' downward one) and 0.5 N up the planner asks for; the
  // tangential parts carry it (the friction load of the force planner's G1), still without a
  // moment about the centre
  const std::vector<BalanceContact> c = SphereGrasp();
  std::vector<Vec3> n;
  for (const BalanceContact& b : c) n.push_back(b.normal);
  const Wrench w0 = Of(c, n);
  const Vec3 load = Vec3(0, 0, 0.5) - w0.force;
  const std::vector<Vec3> u = BalanceMoments(c, kCentre, 1.0, load);
  const Wrench w = Of(c, u);
  EXPECT_LT((w.force - Vec3(0, 0, 0.5)).norm(), 2e-3);
  EXPECT_LT(w.moment.norm(), 1e-4);
  // inside the assumed cone the load is carried in part, in its direction
  const double cap = 0.4 / 1.5;
  const std::vector<Vec3> capped = BalanceMoments(c, kCentre, cap, load);
  const Vec3 carried = Of(c, capped).force - w0.force;
  EXPECT_GT(carried.dot(load.normalized()), 0.2 * load.norm());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double cos = capped[i].dot(c[i].normal);
    EXPECT_LE(std::sqrt(1 - cos * cos) / cos, cap + 1e-9);
  }
  // no load: the sphere's normals stay normals
  const std::vector<Vec3> none = BalanceMoments(c, kCentre, cap);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LT((none[i] - c[i].normal).norm(), 1e-9);
}

}  // namespace
}  // namespace inhand
