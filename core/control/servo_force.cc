#include "core/control/servo_force.h"

#include <Eigen/Cholesky>

namespace inhand {

Vec3 ServoContactForce(const HandModel& model, Finger f, const FingerJoints& q,
                       const FingerJoints& q_servo, double kp, const Vec3& point) {
  const TipJacobian Jc = model.PointJacobian(f, q, point);
  const FingerJoints tau = kp * (q_servo - q);
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(Jc * Jc.transpose());
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return Vec3::Zero();
  return ldlt.solve(Jc * tau);
}

Vec3 TangentialError(const Vec3& planned, const Vec3& estimate, const Vec3& n) {
  const Vec3 e = planned - estimate;
  return e - n * n.dot(e);
}

void RemoveTangentialMoment(const Vec3& centre, const std::array<Vec3, kNumFingers>& point,
                            const std::array<Vec3, kNumFingers>& normal,
                            const std::array<bool, kNumFingers>& active,
                            std::array<Vec3, kNumFingers>* error) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Vec3 m = Vec3::Zero();
  std::array<Eigen::Matrix3d, kNumFingers> cross;
  for (int i = 0; i < kNumFingers; ++i) {
    if (!active[i]) continue;
    const Vec3 r = point[i] - centre;
    cross[i] << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;  // [r]ₓ
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - normal[i] * normal[i].transpose();
    A += cross[i].transpose() * P * cross[i];
    m += r.cross((*error)[i]);
  }
  // a moment the contacts cannot make (fewer than two, or all on one line) stays
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success || A.trace() <= 0) return;
  const double floor = 1e-9 * A.trace();
  if ((ldlt.vectorD().array() <= floor).any()) return;
  const Vec3 a = ldlt.solve(m);
  for (int i = 0; i < kNumFingers; ++i) {
    if (!active[i]) continue;
    const Vec3 w = -cross[i] * a;  // a x r
    (*error)[i] -= w - normal[i] * normal[i].dot(w);
  }
}

Vec3 TangentialForceStep(const Vec3& offset, const Vec3& error, const Vec3& n, const TipJacobian& J,
                         double kp, double gain, double dt, double max_offset) {
  const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - n * n.transpose();
  Vec3 d = tangent * (offset + (gain * dt / kp) * (J * (J.transpose() * error)));
  const double norm = d.norm();
  if (norm > max_offset) d *= max_offset / norm;
  return d;
}

}  // namespace inhand
