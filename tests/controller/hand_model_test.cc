#include "core/model/hand_model.h"

#include <gtest/gtest.h>

#include "tests/controller/test_util.h"

namespace inhand {
namespace {

using testing::Hand;

TEST(HandModel, CanonicalJointNamesAndLimits) {
  const HandModel& h = Hand();
  EXPECT_EQ(h.JointName(0), "T_j0");
  EXPECT_EQ(h.JointName(5), "F_j1");
  EXPECT_EQ(h.JointName(15), "R_j3");
  EXPECT_DOUBLE_EQ(h.Lower(Finger::kFore)[1], -0.196);
  EXPECT_DOUBLE_EQ(h.Upper(Finger::kThumb)[1], 1.40);
  EXPECT_DOUBLE_EQ(h.tip_radius(Finger::kMiddle), 0.012);
}

TEST(HandModel, StraightFingersPointAlongZ) {
  // links 0.0164 + 0.054 + 0.0384 + 0.0267 along z from the finger bases
  const double len = 0.0164 + 0.054 + 0.0384 + 0.0267;
  const FingerJoints zero = FingerJoints::Zero();
  EXPECT_TRUE(Hand().TipPosition(Finger::kFore, zero).isApprox(Vec3(0, 0.0435, len), 1e-12));
  EXPECT_TRUE(Hand().TipPosition(Finger::kRing, zero).isApprox(Vec3(0, -0.0435, len), 1e-12));
  // the thumb base at (-0.005, 0, -0.046) points along +x
  EXPECT_LT((Hand().TipPosition(Finger::kThumb, zero) - Vec3(-0.005 + len, 0, -0.046)).norm(),
            1e-12);
}

TEST(HandModel, FlexionCurlsFingersTowardsPalmNormal) {
  // j1 = pi/2: the finger beyond j1 points along +x
  FingerJoints q = FingerJoints::Zero();
  q[1] = M_PI / 2;
  const Vec3 p = Hand().TipPosition(Finger::kMiddle, q);
  EXPECT_NEAR(p.x(), 0.054 + 0.0384 + 0.0267, 1e-12);
  EXPECT_NEAR(p.z(), 0.0164, 1e-12);
  // thumb flexion lifts it towards +z
  EXPECT_GT(Hand().TipPosition(Finger::kThumb, q).z(), 0.0);
}

TEST(HandModel, JacobianMatchesFiniteDifferences) {
  for (Finger f : kAllFingers) {
    const FingerJoints q = FingerJoints(0.2, 0.7, 0.5, 0.3);
    const TipJacobian J = Hand().Jacobian(f, q);
    for (int j = 0; j < kJointsPerFinger; ++j) {
      FingerJoints a = q, b = q;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      const Vec3 d = (Hand().TipPosition(f, a) - Hand().TipPosition(f, b)) / 2e-6;
      EXPECT_LT((d - J.col(j)).norm(), 1e-8) << Letter(f) << j;
    }
  }
}

TEST(HandModel, FramesEndAtTheTip) {
  const FingerJoints q(0.1, 0.4, 0.3, 0.2);
  const HandModel::LinkFrames fr = Hand().Frames(Finger::kFore, q);
  EXPECT_TRUE(fr.back().translation().isApprox(Hand().TipPosition(Finger::kFore, q)));
  // the distal link frame is 0.0267 from the tip
  EXPECT_NEAR((fr[3].translation() - fr[4].translation()).norm(), 0.0267, 1e-12);
}

// the IK's one-pass kinematics (stop 26) replaced Frames + Jacobian + PointJacobian on the
// link path and must give the very same numbers: the traces are compared byte for byte
TEST(HandModel, OnePassTipAndDistalKinematicsAreTheFramesOnesBitForBit) {
  for (Finger f : kAllFingers) {
    for (const FingerJoints& q :
         {FingerJoints(0.1, 0.4, 0.3, 0.2), FingerJoints(-0.2, 0.9, 1.1, 0.7),
          FingerJoints(0.3, 0.05, 0.6, 1.0)}) {
      Vec3 p, d, p2;
      TipJacobian J, Jd, J2;
      Hand().TipAndDistalJacobians(f, q, &p, &J, &d, &Jd);
      const HandModel::LinkFrames fr = Hand().Frames(f, q);
      EXPECT_TRUE(p == fr[kJointsPerFinger].translation()) << Letter(f);
      EXPECT_TRUE(d == fr[kJointsPerFinger - 1].translation()) << Letter(f);
      EXPECT_TRUE(J == Hand().Jacobian(f, fr)) << Letter(f);
      EXPECT_TRUE(Jd == Hand().PointJacobian(f, fr, d)) << Letter(f);
      Hand().TipPositionAndJacobian(f, q, &p2, &J2);
      EXPECT_TRUE(p2 == p && J2 == J) << Letter(f);
    }
  }
}

TEST(HandModel, RejectsAHandWithoutTips) {
  const std::string xml = R"(<robot name="x"><link name="palm"/></robot>)";
  EXPECT_THROW(HandModel::FromUrdfString(xml, "x.urdf"), std::runtime_error);
  try {
    HandModel::FromUrdfString(xml, "x.urdf");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.urdf: no link 'T_tip'"), std::string::npos);
  }
}

}  // namespace
}  // namespace inhand
