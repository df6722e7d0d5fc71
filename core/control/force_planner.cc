#include "core/control/force_planner.h"

#include <algorithm>

namespace inhand {

ForcePlan ForcePlanner::Plan(const std::vector<PlannedContact>& contacts,
                             const Vec3& resultant) const {
  ForcePlan plan;
  const int n = static_cast<int>(contacts.size());
  plan.direction.assign(n, Vec3::Zero());
  plan.magnitude.assign(n, 0.0);
  std::vector<int> balancing;
  for (int i = 0; i < n; ++i)
    if (contacts[i].fixed_force < 0) balancing.push_back(i);
  const int m = static_cast<int>(balancing.size());
  if (m < 2) {
    for (int i = 0; i < n; ++i) plan.magnitude[i] = std::max(0.0, contacts[i].fixed_force);
    return plan;
  }
  for (int i : balancing) plan.centroid += contacts[i].point;
  plan.centroid /= m;

  std::vector<double> dist(n, 0.0);
  bool given = false;
  for (int i = 0; i < n; ++i) {
    const Vec3 d = plan.centroid - contacts[i].point;
    dist[i] = d.norm();
    plan.direction[i] = dist[i] > 1e-9 ? Vec3(d / dist[i]) : Vec3::Zero();
    if (!contacts[i].direction.isZero()) {
      plan.direction[i] = contacts[i].direction.normalized();
      given = true;
    }
  }
  double mean = 0, least = 1e300;
  for (int i : balancing) {
    mean += dist[i] / m;
    least = std::min(least, dist[i]);
  }
  if (mean < 1e-9) return plan;
  // reference in the null space of the direction matrix, scaled to the grip levels
  const double alpha =
      std::max(config_.grip_force / mean, least > 1e-9 ? config_.min_force / least : 0.0);

  // balance the fixed forces towards the desired resultant: δ = (UᵀU + λI)⁻¹ Uᵀ (F_d - b)
  Vec3 b = -resultant;
  for (int i = 0; i < n; ++i)
    if (contacts[i].fixed_force >= 0) b += contacts[i].fixed_force * plan.direction[i];
  Eigen::MatrixXd U(3, m);
  for (int k = 0; k < m; ++k) U.col(k) = plan.direction[balancing[k]];
  const Eigen::MatrixXd A =
      U.transpose() * U + config_.regularization * Eigen::MatrixXd::Identity(m, m);
  // with given directions the reference is no longer balanced by itself: balance it too
  Eigen::VectorXd ref(m);
  for (int k = 0; k < m; ++k) ref[k] = alpha * dist[balancing[k]];
  if (given) b += U * ref;
  const Eigen::VectorXd delta = -A.ldlt().solve(U.transpose() * b);

  if (given) {
    // given directions: the reference is no null-space solution, so scaling it up balances
    // nothing (where the directions cannot balance, it only inflated every force). Instead
    // the regularised least squares with the bound f >= min_force: contacts the solution
    // pushes below the bound are held there and the others solved again (active set).
    std::vector<bool> held(m, false);
    Eigen::VectorXd f = ref;
    for (int pass = 0; pass <= m; ++pass) {
      bool changed = pass == 0;
      for (int k = 0; k < m; ++k) {
        if (!held[k] && f[k] < config_.min_force && pass > 0) {
          held[k] = true;
          changed = true;
        }
      }
      if (!changed) break;
      // free contacts: (UfᵀUf + λI) x = Ufᵀ(F_d - b_fixed - Uh min) + λ ref_f
      Vec3 rhs = -b + U * ref;  // F_d - b_fixed
      std::vector<int> free;
      for (int k = 0; k < m; ++k) {
        if (held[k])
          rhs -= config_.min_force * U.col(k);
        else
          free.push_back(k);
      }
      for (int k = 0; k < m; ++k)
        if (held[k]) f[k] = config_.min_force;
      if (free.empty()) break;
      const int nf = static_cast<int>(free.size());
      // one more row holds the grip level: the mean force stays grip_force
      Eigen::MatrixXd Uf(4, nf);
      Eigen::VectorXd rf(nf);
      for (int j = 0; j < nf; ++j) {
        Uf.block<3, 1>(0, j) = U.col(free[j]);
        Uf(3, j) = 1.0;
        rf[j] = ref[free[j]];
      }
      Eigen::Vector4d target;
      target << rhs, m * config_.grip_force - (m - nf) * config_.min_force;
      const Eigen::MatrixXd Af =
          Uf.transpose() * Uf + config_.regularization * Eigen::MatrixXd::Identity(nf, nf);
      const Eigen::VectorXd x =
          Af.ldlt().solve(Uf.transpose() * target + config_.regularization * rf);
      for (int j = 0; j < nf; ++j) f[free[j]] = x[j];
    }
    for (int k = 0; k < m; ++k) plan.magnitude[balancing[k]] = std::max(config_.min_force, f[k]);
  } else {
    // more of the null-space reference where the balance would push a contact below the minimum
    double scale = alpha;
    for (int k = 0; k < m; ++k) {
      const int i = balancing[k];
      if (dist[i] > 1e-9) scale = std::max(scale, (config_.min_force - delta[k]) / dist[i]);
    }
    for (int k = 0; k < m; ++k) {
      const int i = balancing[k];
      plan.magnitude[i] = std::max(config_.min_force, scale * dist[i] + delta[k]);
    }
  }
  for (int i = 0; i < n; ++i) {
    if (contacts[i].fixed_force >= 0) plan.magnitude[i] = contacts[i].fixed_force;
    const Vec3 f = plan.magnitude[i] * plan.direction[i];
    plan.resultant_force += f;
    plan.resultant_moment += (contacts[i].point - plan.centroid).cross(f);
  }
  plan.valid = true;
  return plan;
}

}  // namespace inhand
