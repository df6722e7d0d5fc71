#include "core/control/force_planner.h"

#include <algorithm>

namespace inhand {
namespace {

// The regularised least squares with bounds, for given directions:
//   min |U f - target|² + λ |f - ref|²,  lb <= f <= ub,  Σ f >= total
// by an active set: contacts the solution pushes past a bound are held there and the others
// solved again; the level row (Σ f = total) joins only where the resultant rows alone leave
// the sum below it (the level is a lower bound, not a compromise with the resultant).
Eigen::VectorXd SolveBounded(const Eigen::MatrixXd& U, const Vec3& target,
                             const Eigen::VectorXd& ref, const Eigen::VectorXd& lb,
                             const Eigen::VectorXd& ub, double total, double lambda) {
  const int m = static_cast<int>(ref.size());
  std::vector<int> held(m, 0);  // -1 at lb, +1 at ub
  bool level = false;
  Eigen::VectorXd f = ref;
  for (int pass = 0; pass <= 2 * m + 3; ++pass) {
    Vec3 rhs = target;
    double rest = total;
    std::vector<int> free;
    for (int k = 0; k < m; ++k) {
      if (held[k] != 0) {
        f[k] = held[k] < 0 ? lb[k] : ub[k];
        rhs -= f[k] * U.col(k);
        rest -= f[k];
      } else {
        free.push_back(k);
      }
    }
    if (free.empty()) {
      if (!level && f.sum() < total - 1e-9) {
        level = true;
        std::fill(held.begin(), held.end(), 0);
        continue;
      }
      break;
    }
    const int nf = static_cast<int>(free.size());
    const int rows = level ? 4 : 3;
    Eigen::MatrixXd Uf(rows, nf);
    Eigen::VectorXd rf(nf), t(rows);
    for (int j = 0; j < nf; ++j) {
      Uf.block<3, 1>(0, j) = U.col(free[j]);
      if (level) Uf(3, j) = 1.0;
      rf[j] = ref[free[j]];
    }
    t.head<3>() = rhs;
    if (level) t[3] = rest;
    const Eigen::MatrixXd A = Uf.transpose() * Uf + lambda * Eigen::MatrixXd::Identity(nf, nf);
    const Eigen::VectorXd x = A.ldlt().solve(Uf.transpose() * t + lambda * rf);
    for (int j = 0; j < nf; ++j) f[free[j]] = x[j];
    Eigen::VectorXd clamped = f;
    for (int k = 0; k < m; ++k) clamped[k] = std::clamp(f[k], lb[k], std::max(lb[k], ub[k]));
    if (!level && clamped.sum() < total - 1e-9) {
      // the level binds: start the bounds again with its row
      level = true;
      std::fill(held.begin(), held.end(), 0);
      continue;
    }
    bool changed = false;
    for (int k : free) {
      if (f[k] < lb[k] - 1e-12) {
        held[k] = -1;
        changed = true;
      } else if (f[k] > ub[k] + 1e-12) {
        held[k] = 1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (int k = 0; k < m; ++k) f[k] = std::clamp(f[k], lb[k], std::max(lb[k], ub[k]));
  return f;
}

}  // namespace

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
  double mean = 0, least = 1e300, slip = 0;
  Eigen::VectorXd lb(m), ub(m);
  for (int k = 0; k < m; ++k) {
    const int i = balancing[k];
    mean += dist[i] / m;
    least = std::min(least, dist[i]);
    const double s = std::max(1.0, contacts[i].slip);
    slip += s / m;
    ub[k] = contacts[i].max_force >= 0 ? std::min(config_.max_force, contacts[i].max_force)
                                       : config_.max_force;
    lb[k] = std::min(ub[k], config_.min_force * s);
  }
  if (mean < 1e-9) return plan;
  // the most the level can be: every contact at its bound
  const double top = ub.mean();
  // (G2) before the friction term: the light-object level, raised where contacts slip
  double level = std::min(top, config_.grip_force * slip);
  // reference in the null space of the direction matrix, scaled to the grip levels
  const double alpha = std::max(level / mean, least > 1e-9 ? config_.min_force / least : 0.0);

  // balance the fixed forces towards the desired resultant: δ = (UᵀU + λI)⁻¹ Uᵀ (F_d - b)
  Vec3 b = -resultant;
  for (int i = 0; i < n; ++i)
    if (contacts[i].fixed_force >= 0) b += contacts[i].fixed_force * plan.direction[i];
  Eigen::MatrixXd U(3, m);
  for (int k = 0; k < m; ++k) U.col(k) = plan.direction[balancing[k]];
  Eigen::VectorXd ref(m);
  for (int k = 0; k < m; ++k) ref[k] = alpha * dist[balancing[k]];

  // the remainder r friction must carry, and the level (G1) asks for given it
  Eigen::VectorXd f(m);
  auto friction_level = [&](const Eigen::VectorXd& x) {
    plan.friction_load = -b - U * x;
    return config_.friction_margin * plan.friction_load.norm() / (config_.mu_min * m);
  };
  if (given) {
    // given directions: the reference is no null-space solution, so scaling it up balances
    // nothing (where the directions cannot balance, it only inflated every force). Instead
    // the bounded regularised least squares, held to the level from below.
    f = SolveBounded(U, -b, ref, lb, ub, m * level, config_.regularization);
    const double g = friction_level(f);
    if (g > level + 1e-9) {
      level = std::min(top, g);
      ref *= level / std::max(1e-12, ref.mean());
      f = SolveBounded(U, -b, ref, lb, ub, m * level, config_.regularization);
      friction_level(f);
    }
  } else {
    const Eigen::MatrixXd A =
        U.transpose() * U + config_.regularization * Eigen::MatrixXd::Identity(m, m);
    const Eigen::VectorXd delta = -A.ldlt().solve(U.transpose() * b);
    // more of the null-space reference where the balance would push a contact below the
    // minimum, or where (G1) asks for a higher level
    auto solve = [&](double scale) {
      for (int k = 0; k < m; ++k) {
        const int i = balancing[k];
        if (dist[i] > 1e-9) scale = std::max(scale, (lb[k] - delta[k]) / dist[i]);
      }
      // (no upper clamp here: it would break the balance; the plan says saturated instead)
      for (int k = 0; k < m; ++k) f[k] = std::max(lb[k], scale * dist[balancing[k]] + delta[k]);
    };
    solve(alpha);
    const double g = friction_level(f);
    if (g > level + 1e-9) {
      level = std::min(top, g);
      solve(std::max(alpha, level / mean));
      friction_level(f);
    }
  }
  plan.grip_level = level;
  {
    const double capacity = config_.mu_min / config_.friction_margin * f.sum();
    const double r = plan.friction_load.norm();
    if (r > capacity + 1e-9) plan.undelivered = plan.friction_load * (1.0 - capacity / r);
  }
  plan.saturated =
      (f - ub).maxCoeff() >= -1e-9 ||
      config_.friction_margin * plan.friction_load.norm() > config_.mu_min * f.sum() + 1e-9;
  for (int k = 0; k < m; ++k) plan.magnitude[balancing[k]] = f[k];
  for (int i = 0; i < n; ++i) {
    if (contacts[i].fixed_force >= 0) plan.magnitude[i] = contacts[i].fixed_force;
    const Vec3 fi = plan.magnitude[i] * plan.direction[i];
    plan.resultant_force += fi;
    plan.resultant_moment += (contacts[i].point - plan.centroid).cross(fi);
  }
  plan.valid = true;
  return plan;
}

}  // namespace inhand
