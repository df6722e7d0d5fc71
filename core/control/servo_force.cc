#include "core/control/servo_force.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>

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

void RemoveTangentialWrench(TangentialPart part, const Vec3& centre,
                            const std::array<Vec3, kNumFingers>& point,
                            const std::array<Vec3, kNumFingers>& normal,
                            const std::array<bool, kNumFingers>& active,
                            std::array<Vec3, kNumFingers>* error) {
  if (part == TangentialPart::kAll) return;
  // rows of G: the resultant's (kInternal only) and the moment's, on the stacked errors
  constexpr int kN = 3 * kNumFingers;
  const int first = part == TangentialPart::kInternal ? 0 : 3;
  Eigen::Matrix<double, 6, kN> G = Eigen::Matrix<double, 6, kN>::Zero();
  Eigen::Matrix<double, kN, 1> e = Eigen::Matrix<double, kN, 1>::Zero();
  for (int i = 0; i < kNumFingers; ++i) {
    if (!active[i]) continue;
    const Vec3 r = point[i] - centre;
    Eigen::Matrix3d cross;
    cross << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;  // [r]ₓ
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - normal[i] * normal[i].transpose();
    G.block<3, 3>(0, 3 * i) = P;
    G.block<3, 3>(3, 3 * i) = cross * P;
    e.segment<3>(3 * i) = (*error)[i];
  }
  const int rows = 6 - first;
  const Eigen::MatrixXd Gs = G.bottomRows(rows);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Gs * Gs.transpose());
  const Eigen::VectorXd lambda = eig.eigenvalues();
  const double floor = 1e-9 * std::max(1e-300, lambda.maxCoeff());
  const Eigen::VectorXd y = eig.eigenvectors().transpose() * (Gs * e);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(rows);
  for (int k = 0; k < rows; ++k)
    if (lambda[k] > floor) z[k] = y[k] / lambda[k];
  e -= Gs.transpose() * (eig.eigenvectors() * z);
  for (int i = 0; i < kNumFingers; ++i)
    if (active[i]) (*error)[i] = e.segment<3>(3 * i);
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
