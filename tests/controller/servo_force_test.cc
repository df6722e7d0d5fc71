#include "core/control/servo_force.h"

#include <gtest/gtest.h>

#include "core/control/local_controller.h"
#include "tests/controller/test_util.h"

namespace inhand {
namespace {

using testing::GraspPosture;
using testing::Hand;

// a point on the fingertip sphere, fixed to the tip link: the tip centre plus radius x d
Vec3 OnTip(Finger f, const FingerJoints& q, const Vec3& d_local) {
  const Pose tip = Hand().Frames(f, q)[kJointsPerFinger];
  return tip * (Hand().tip_radius(f) * d_local.normalized());
}

TEST(ServoForce, PointJacobianMatchesFiniteDifferencesOfATipPoint) {
  const Vec3 d(0.3, -0.5, 0.8);
  for (Finger f : kAllFingers) {
    const FingerJoints q = HandModel::Slice(GraspPosture(), f);
    const TipJacobian J = Hand().PointJacobian(f, q, OnTip(f, q, d));
    for (int j = 0; j < kJointsPerFinger; ++j) {
      FingerJoints qp = q, qm = q;
      qp[j] += 1e-6;
      qm[j] -= 1e-6;
      const Vec3 fd = (OnTip(f, qp, d) - OnTip(f, qm, d)) / 2e-6;
      EXPECT_LT((J.col(j) - fd).norm(), 1e-6) << Letter(f) << j;
    }
    // at the tip centre it is the tip Jacobian
    EXPECT_LT((Hand().PointJacobian(f, q, Hand().TipPosition(f, q)) - Hand().Jacobian(f, q)).norm(),
              1e-12);
  }
}

TEST(ServoForce, EstimateRecoversTheForceTheServoTorquesBalance) {
  // the servo's torques kp (q_s - q) that a force f at the contact balances, tau = J_cᵀ f
  const double kp = 2.0;
  const Vec3 force(0.4, -0.3, 1.8);
  for (Finger f : kAllFingers) {
    const FingerJoints q = HandModel::Slice(GraspPosture(), f);
    const Vec3 p = OnTip(f, q, Vec3(0.2, 0.1, 1.0));
    const FingerJoints q_servo = q + Hand().PointJacobian(f, q, p).transpose() * force / kp;
    EXPECT_LT((ServoContactForce(Hand(), f, q, q_servo, kp, p) - force).norm(), 1e-9) << Letter(f);
    // no servo error: no force
    EXPECT_LT(ServoContactForce(Hand(), f, q, q, kp, p).norm(), 1e-12);
  }
}

TEST(ServoForce, TangentialErrorIsTheTangentPlanePart) {
  const Vec3 n = Vec3(0.1, -0.6, -0.8).normalized();
  const Vec3 e = TangentialError(Vec3(0.5, 0.2, -1.0), Vec3(-0.1, 0.4, 0.3), n);
  EXPECT_NEAR(e.dot(n), 0.0, 1e-12);
  EXPECT_LT(TangentialError(Vec3::Zero(), 2.0 * n, n).norm(), 1e-12);  // a normal error only
}

// four contacts on a sphere as in the Fig. 8 grasp (thumb below, F/R at the sides, M on top)
struct Sphere {
  Vec3 centre = Vec3(0.085, 0.0, 0.055);
  std::array<Vec3, kNumFingers> point{}, normal{};
  std::array<bool, kNumFingers> active{true, true, true, true};
  Sphere() {
    const std::array<Vec3, kNumFingers> d{Vec3(0.35, 0, -0.94), Vec3(-0.1, 0.6, 0.8),
                                          Vec3(-0.25, 0, 0.97), Vec3(-0.1, -0.6, 0.8)};
    for (int i = 0; i < kNumFingers; ++i) {
      normal[i] = -d[i].normalized();
      point[i] = centre - 0.025 * normal[i];
    }
  }
  Vec3 Moment(const std::array<Vec3, kNumFingers>& e) const {
    Vec3 m = Vec3::Zero();
    for (int i = 0; i < kNumFingers; ++i)
      if (active[i]) m += (point[i] - centre).cross(e[i]);
    return m;
  }
};

TEST(ServoForce, RemovingTheMomentLeavesTheResultantAndSqueezeErrors) {
  const Sphere s;
  std::array<Vec3, kNumFingers> e{};
  const std::array<Vec3, kNumFingers> raw{Vec3(0.3, 0.1, 0.2), Vec3(-0.2, 0.0, 0.4),
                                          Vec3(0.5, -0.3, 0.1), Vec3(0.0, 0.2, -0.3)};
  for (int i = 0; i < kNumFingers; ++i) e[i] = TangentialError(raw[i], Vec3::Zero(), s.normal[i]);
  const std::array<Vec3, kNumFingers> before = e;
  RemoveTangentialWrench(TangentialPart::kForce, s.centre, s.point, s.normal, s.active, &e);
  EXPECT_GT(s.Moment(before).norm(), 1e-3);
  EXPECT_LT(s.Moment(e).norm(), 1e-12);
  for (int i = 0; i < kNumFingers; ++i) EXPECT_NEAR(e[i].dot(s.normal[i]), 0.0, 1e-12) << i;
  // what is removed is a pure rotation pattern: removing it again changes nothing
  std::array<Vec3, kNumFingers> again = e;
  RemoveTangentialWrench(TangentialPart::kForce, s.centre, s.point, s.normal, s.active, &again);
  for (int i = 0; i < kNumFingers; ++i) EXPECT_LT((again[i] - e[i]).norm(), 1e-12) << i;
  // a pattern of a rotation about y (the x squeeze: T one way, the upper fingers the other)
  // goes entirely
  std::array<Vec3, kNumFingers> spin{};
  for (int i = 0; i < kNumFingers; ++i) {
    const Vec3 w = Vec3(0, 3.0, 0).cross(s.point[i] - s.centre);
    spin[i] = w - s.normal[i] * s.normal[i].dot(w);
  }
  RemoveTangentialWrench(TangentialPart::kForce, s.centre, s.point, s.normal, s.active, &spin);
  for (int i = 0; i < kNumFingers; ++i) EXPECT_LT(spin[i].norm(), 1e-12) << i;
}

TEST(ServoForce, OneContactsFrictionIsAllMomentAboutTheCentre) {
  Sphere s;
  s.active = {true, false, false, false};
  std::array<Vec3, kNumFingers> e{};
  e[0] = TangentialError(Vec3(1, 0, 0), Vec3::Zero(), s.normal[0]);
  std::array<Vec3, kNumFingers> all = e;
  RemoveTangentialWrench(TangentialPart::kAll, s.centre, s.point, s.normal, s.active, &all);
  EXPECT_LT((all[0] - e[0]).norm(), 1e-12);
  RemoveTangentialWrench(TangentialPart::kForce, s.centre, s.point, s.normal, s.active, &e);
  EXPECT_LT(e[0].norm(), 1e-9);
}

TEST(ServoForce, TheInternalPartHasNoResultantAndNoMoment) {
  const Sphere s;
  std::array<Vec3, kNumFingers> e{};
  const std::array<Vec3, kNumFingers> raw{Vec3(1.3, 0.1, 0.2), Vec3(-0.2, 0.0, 0.4),
                                          Vec3(-0.5, -0.3, 0.1), Vec3(0.0, 0.2, -0.3)};
  for (int i = 0; i < kNumFingers; ++i) e[i] = TangentialError(raw[i], Vec3::Zero(), s.normal[i]);
  RemoveTangentialWrench(TangentialPart::kInternal, s.centre, s.point, s.normal, s.active, &e);
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < kNumFingers; ++i) {
    sum += e[i];
    EXPECT_NEAR(e[i].dot(s.normal[i]), 0.0, 1e-12) << i;
  }
  EXPECT_LT(sum.norm(), 1e-9);
  EXPECT_LT(s.Moment(e).norm(), 1e-9);
  // a uniform tangential push on the whole object (a resultant) is not internal: with F, M, R
  // on top and T below, its removal leaves the squeeze part only, a smaller error
  std::array<Vec3, kNumFingers> push{};
  double before = 0, after = 0;
  for (int i = 0; i < kNumFingers; ++i) {
    push[i] = TangentialError(Vec3(0, 1, 0), Vec3::Zero(), s.normal[i]);
    before += push[i].squaredNorm();
  }
  RemoveTangentialWrench(TangentialPart::kInternal, s.centre, s.point, s.normal, s.active, &push);
  for (int i = 0; i < kNumFingers; ++i) after += push[i].squaredNorm();
  EXPECT_LT(after, before);
}

TEST(ServoForce, TheLoopDeliversThePlannedFrictionThroughTheServoStiffness) {
  // a sticking tip on a finger whose stiffness is the servo's, K = kp (J Jᵀ)⁻¹: the force it
  // presses with is K times the command's offset; the loop drives its tangential part to the
  // plan with the time constant 1/k_t, in the tangent plane, within the bound
  const double kp = 2.0, gain = 20.0, dt = 0.002;
  const Finger f = Finger::kThumb;
  const FingerJoints q = HandModel::Slice(GraspPosture(), f);
  const TipJacobian J = Hand().Jacobian(f, q);
  const Eigen::Matrix3d K = kp * (J * J.transpose()).inverse();
  const Vec3 n = Vec3(-0.35, 0.0, 0.94).normalized();
  const Vec3 planned = 1.8 * n + Vec3(0.5, 0.3, 0.0) - n * n.dot(Vec3(0.5, 0.3, 0.0));
  Vec3 offset = Vec3::Zero();
  const Vec3 normal_part = 1.8 * n;  // what the normal channel delivers
  for (int k = 0; k < 250; ++k) {    // 0.5 s: 10 time constants
    const Vec3 estimate = normal_part + K * offset;
    offset = TangentialForceStep(offset, TangentialError(planned, estimate, n), n, J, kp, gain, dt,
                                 0.01);
    EXPECT_NEAR(offset.dot(n), 0.0, 1e-12);
  }
  const Vec3 delivered = normal_part + K * offset;
  EXPECT_LT(TangentialError(planned, delivered, n).norm(), 1e-3);
  // a friction the bound cannot reach saturates the offset at the bound
  Vec3 far = Vec3::Zero();
  for (int k = 0; k < 250; ++k)
    far = TangentialForceStep(far, Vec3(100, 0, 0) - n * n.x() * 100, n, J, kp, gain, dt, 0.01);
  EXPECT_NEAR(far.norm(), 0.01, 1e-12);
}

// the release relief (LocalControllerConfig::tangential_grasp_only): the loop runs while the
// hand has no object target (the human holds the object), and the offsets it found stay once
// the target comes (hold time), instead of fading at the loop's rate and handing the squeeze
// back to the release
TEST(ServoForce, TheReleaseReliefKeepsTheOffsetsItFoundBeforeTheRelease) {
  // thumb and middle finger on a 2.5 cm object between them, pressing; the joints do not move
  // (a held object), so the servo estimate is the controller's own push
  // off the tip-centre line, so each contact's normal is tilted against its finger
  SensorFrame frame = testing::ThumbMiddleGrasp(Vec3(0.004, 0.002, 0));
  const Finger fingers[2] = {Finger::kThumb, Finger::kMiddle};
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) a[Index(f)].law = PrimitiveKind::kComposite;
  // the thumb's offset at the end of the grasp (0.3 s, no target) and 0.2 s after the target
  // came
  auto run = [&](bool relief, double hold_time, Vec3* before) {
    LocalControllerConfig config;
    config.grip_solver = true;
    config.force.min_force = 0.6;
    config.servo.kp = 2.0;
    config.tangential_gain = 20.0;
    config.tangential_part = TangentialPart::kAll;
    config.tangential_grasp_only = relief;
    config.tangential_hold_time = hold_time;
    LocalManipulationController local(Hand(), config);
    local.Reset(frame);
    ObjectTarget object;
    double t = 0.0;
    for (; t < 0.3; t += 0.002) {
      frame.t = t;
      local.UpdateEstimate(frame);
      local.Step(frame, object, a);
    }
    *before = local.tangent_offset(Finger::kThumb);
    object.active = true;
    object.estimate = object.target = object.previous = frame.object.pose;
    for (; t < 0.5; t += 0.002) {
      frame.t = t;
      local.UpdateEstimate(frame);
      local.Step(frame, object, a);
    }
    return local.tangent_offset(Finger::kThumb);
  };
  Vec3 always_before, kept_before, faded_before;
  run(false, 0.0, &always_before);
  const Vec3 kept = run(true, 1000.0, &kept_before);
  const Vec3 faded = run(true, 0.0, &faded_before);
  // before the target the relief is the loop itself
  ASSERT_GT(kept_before.norm(), 1e-5);
  EXPECT_LT((kept_before - always_before).norm(), 1e-12);
  EXPECT_LT((faded_before - always_before).norm(), 1e-12);
  // after it, the loop stops: the offset stays (1000 s: 0.02 % in 0.2 s) ...
  EXPECT_LT((kept - kept_before).norm(), 1e-3 * kept_before.norm());
  // ... or fades at the loop's rate (20/s: e^-4 in 0.2 s)
  EXPECT_LT(faded.norm(), 0.05 * faded_before.norm());
  EXPECT_GT(faded.norm(), 0.005 * faded_before.norm());
}

}  // namespace
}  // namespace inhand
