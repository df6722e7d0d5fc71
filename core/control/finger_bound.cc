#include "core/control/finger_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inhand {

double FingerBound::Value(double share) const { return share * std::min(effort, offset); }

FingerBound FingerForceBound(const HandModel& model, Finger f, const FingerJoints& q,
                             const Vec3& point, const Vec3& n, double mu, double kp,
                             double max_offset) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  FingerBound b{kInf, kInf};
  // (E): each joint's torque per newton of normal force, the cone's worst friction included
  const TipJacobian Jc = model.PointJacobian(f, q, point);
  const FingerJoints effort = model.Effort(f);
  for (int j = 0; j < kJointsPerFinger; ++j) {
    if (effort[j] <= 0) continue;
    const Vec3 a = Jc.col(j);
    const double along = a.dot(n);
    const double per_newton = std::abs(along) + mu * (a - along * n).norm();
    if (per_newton > 1e-12) b.effort = std::min(b.effort, effort[j] / per_newton);
  }
  // (O): the force channel's deepest command through the servo's tip stiffness
  if (kp > 0 && max_offset > 0) {
    const TipJacobian J = model.Jacobian(f, q);
    const double compliance = (J.transpose() * n).squaredNorm() / kp;  // nᵀ J Jᵀ n / kp
    if (compliance > 1e-12) b.offset = max_offset / compliance;
  }
  return b;
}

}  // namespace inhand
