#include "core/control/finger_ik.h"

#include <algorithm>

namespace inhand {

Vec3 FingerIk::DistalJoint(Finger f, const FingerJoints& q) const {
  return model_->Frames(f, q)[kJointsPerFinger - 1].translation();
}

IkResult FingerIk::Solve(Finger f, const Vec3& target, const FingerJoints& seed,
                         const FingerJoints& posture, const Vec3* link_target) const {
  const FingerJoints lo = model_->Lower(f), hi = model_->Upper(f);
  const FingerJoints start = seed.cwiseMax(lo).cwiseMin(hi);
  FingerJoints q = start;
  const double lambda2 = config_.damping * config_.damping;
  IkResult out;
  Vec3 p;
  TipJacobian J;
  Vec3 d;  // with link_target: the distal joint and its Jacobian
  TipJacobian Jd;
  for (int it = 0; it < config_.max_iterations; ++it) {
    if (link_target != nullptr) {
      // one pass over the chain for the tip, the distal joint and both Jacobians
      model_->TipAndDistalJacobians(f, q, &p, &J, &d, &Jd);
    } else {
      model_->TipPositionAndJacobian(f, q, &p, &J);
    }
    const Vec3 e = target - p;
    out.residual = e.norm();
    if (out.residual < config_.tolerance) break;
    // joints on a limit and pushed outwards leave the active set, then solve again (while every
    // joint is active the products with the active set's diagonal are skipped: exact, x 1.0)
    Eigen::Matrix<double, kJointsPerFinger, 1> active = FingerJoints::Ones();
    bool all_active = true;
    FingerJoints dq;
    for (int pass = 0; pass < 2; ++pass) {
      TipJacobian Ja = J;
      if (!all_active) Ja = J * active.asDiagonal();
      const Eigen::Matrix3d A = Ja * Ja.transpose() + lambda2 * Eigen::Matrix3d::Identity();
      // (J J^T + damping^2 I)^-1 column by column: the same bits as solve(Identity), without
      // Eigen's blocked matrix-rhs kernels
      const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
      Eigen::Matrix3d Ainv;
      for (int k = 0; k < 3; ++k) Ainv.col(k) = ldlt.solve(Vec3::Unit(k));
      const Eigen::Matrix<double, kJointsPerFinger, 3> Jp = Ja.transpose() * Ainv;
      const Eigen::Matrix4d N = Eigen::Matrix4d::Identity() - Jp * Ja;
      if (link_target != nullptr) {
        // the distal joint's error left after the tip's step, by the null-space motion that
        // moves it (damped least squares on Jd N)
        Eigen::Matrix4d NA = N;
        if (!all_active) NA = N * active.asDiagonal();
        const TipJacobian JdN = Jd * NA;
        const FingerJoints tip_step = Jp * e;
        const Vec3 ed = *link_target - d - Jd * tip_step;
        const Eigen::Matrix3d B = JdN * JdN.transpose() + lambda2 * Eigen::Matrix3d::Identity();
        dq = tip_step + NA * (JdN.transpose() * B.ldlt().solve(ed));
      } else {
        FingerJoints pull = config_.null_gain * (posture - q);
        if (!all_active) pull = active.asDiagonal() * pull;
        dq = Jp * e + N * pull;
      }
      bool changed = false;
      for (int j = 0; j < kJointsPerFinger; ++j) {
        const bool blocked = (q[j] <= lo[j] && dq[j] < 0) || (q[j] >= hi[j] && dq[j] > 0);
        if (blocked && active[j] > 0) {
          active[j] = 0;
          changed = true;
        }
      }
      if (!changed) break;
      all_active = false;
    }
    if (!all_active) dq = active.asDiagonal() * dq;
    q = (q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  // bound the jump from the seed, then report where that leaves the tip
  const double step = config_.max_joint_step;
  q = start + (q - start).cwiseMax(-step).cwiseMin(step);
  out.q = q;
  const HandModel::LinkFrames frames = model_->Frames(f, q);
  out.residual = (target - frames[kJointsPerFinger].translation()).norm();
  out.distal = frames[kJointsPerFinger - 1].translation();
  out.converged = out.residual <= config_.tolerance;
  return out;
}

FingerJoints FingerIk::DlsStep(Finger f, const FingerJoints& q, const Vec3& dx) const {
  const TipJacobian J = model_->Jacobian(f, q);
  const Eigen::Matrix3d a =
      J * J.transpose() + config_.damping * config_.damping * Eigen::Matrix3d::Identity();
  return J.transpose() * a.ldlt().solve(dx);
}

}  // namespace inhand
