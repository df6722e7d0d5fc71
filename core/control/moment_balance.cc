#include "core/control/moment_balance.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace inhand {

std::vector<Vec3> BalanceMoments(const std::vector<BalanceContact>& contacts, const Vec3& centre,
                                 double max_tangent, const Vec3& load) {
  const int n = static_cast<int>(contacts.size());
  std::vector<Vec3> u(n);
  std::vector<int> cols;  // contacts that get a tangential part
  double lever = 0.0;
  Vec3 moment = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const BalanceContact& c = contacts[i];
    u[i] = c.normal;
    const Vec3 r = c.point - centre;
    moment += r.cross(c.force * c.normal);
    if (c.adjustable && c.force > 0 && !c.normal.isZero()) {
      cols.push_back(i);
      lever += r.norm();
    }
  }
  const int m = static_cast<int>(cols.size());
  if (m < 2 || max_tangent <= 0 || lever <= 1e-9) return u;
  lever /= m;

  // rows: Σ t_i (3), Σ r_i × t_i / lever (3); columns: the two tangent directions per contact
  Eigen::MatrixXd A(6, 2 * m);
  std::vector<Eigen::Matrix<double, 3, 2>> basis(m);
  for (int k = 0; k < m; ++k) {
    const BalanceContact& c = contacts[cols[k]];
    const Vec3 nrm = c.normal.normalized();
    basis[k].col(0) = nrm.unitOrthogonal();
    basis[k].col(1) = nrm.cross(Vec3(basis[k].col(0)));
    const Vec3 r = c.point - centre;
    for (int j = 0; j < 2; ++j) {
      A.block<3, 1>(0, 2 * k + j) = basis[k].col(j);
      A.block<3, 1>(3, 2 * k + j) = r.cross(Vec3(basis[k].col(j))) / lever;
    }
  }
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  b.head<3>() = load;
  b.tail<3>() = -moment / lever;
  const Eigen::Matrix<double, 6, 6> AAt =
      A * A.transpose() + 1e-3 * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::VectorXd s = A.transpose() * AAt.ldlt().solve(b);
  for (int k = 0; k < m; ++k) {
    const BalanceContact& c = contacts[cols[k]];
    Vec3 t = basis[k] * s.segment<2>(2 * k);
    const double cap = max_tangent * c.force;
    if (t.norm() > cap) t *= cap / t.norm();
    u[cols[k]] = (c.force * c.normal.normalized() + t).normalized();
  }
  return u;
}

}  // namespace inhand
