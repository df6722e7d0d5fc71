#include "core/control/grip_solver.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace inhand {
namespace {

// the tableau is worked on by rows
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// a unit vector perpendicular to unit n (deterministic)
Vec3 Perpendicular(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (a - a.dot(n) * n).normalized();
}

// min c·x over A x = b (b >= 0), x >= 0, from the basis `basis` (one column per row, each a
// unit column with +1 in its row); Dantzig's rule, Bland's after `bland_after` pivots (no
// cycling). Returns the pivots made; x from the final tableau.
int Simplex(RowMatrix* tableau, std::vector<int>* basis, int max_pivots, int bland_after) {
  RowMatrix& T = *tableau;
  const int rows = static_cast<int>(T.rows()) - 1, cols = static_cast<int>(T.cols()) - 1;
  constexpr double kEps = 1e-10;
  int pivots = 0;
  for (; pivots < max_pivots; ++pivots) {
    int enter = -1;
    double best = -kEps;
    for (int j = 0; j < cols; ++j) {
      if (T(rows, j) < best) {
        enter = j;
        if (pivots >= bland_after) break;
        best = T(rows, j);
      }
    }
    if (enter < 0) break;
    int leave = -1;
    double ratio = 0.0;
    for (int r = 0; r < rows; ++r) {
      if (T(r, enter) <= kEps) continue;
      const double q = T(r, cols) / T(r, enter);
      if (leave < 0 || q < ratio - 1e-12 || (q <= ratio + 1e-12 && (*basis)[r] < (*basis)[leave])) {
        leave = r;
        ratio = q;
      }
    }
    if (leave < 0) break;  // unbounded: cannot happen with (S4)'s upper bounds
    T.row(leave) /= T(leave, enter);
    for (int r = 0; r <= rows; ++r)
      if (r != leave && T(r, enter) != 0.0) T.row(r) -= T(r, enter) * T.row(leave);
    (*basis)[leave] = enter;
  }
  return pivots;
}

}  // namespace

Vec3 GripSolver::Centroid(const std::vector<GripContact>& contacts) {
  Vec3 c = Vec3::Zero();
  int na = 0;
  for (const GripContact& g : contacts) {
    if (g.fixed_force >= 0) continue;
    c += g.point;
    ++na;
  }
  return na > 0 ? Vec3(c / na) : c;
}

GripSolution GripSolver::Solve(const std::vector<GripContact>& contacts, const Vec3& resultant,
                               const Vec3& moment, double level, double moment_band) const {
  const GripSolverConfig& k = config_;
  GripSolution out;
  const int n = static_cast<int>(contacts.size());
  out.force.assign(n, Vec3::Zero());
  out.normal.assign(n, 0.0);
  std::vector<int> adjustable;
  Vec3 all = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    all += contacts[i].point;
    if (contacts[i].fixed_force < 0) adjustable.push_back(i);
  }
  const int na = static_cast<int>(adjustable.size());
  if (n > 0) all /= n;
  out.centroid = Centroid(contacts);
  const Vec3 c = out.centroid;
  std::vector<Vec3> normal(n);
  for (int i = 0; i < n; ++i) {
    normal[i] = contacts[i].normal;
    if (normal[i].norm() < 1e-9) normal[i] = all - contacts[i].point;  // no estimate: inwards
    normal[i] = normal[i].norm() > 1e-12 ? Vec3(normal[i].normalized()) : Vec3::UnitZ();
  }
  // the set forces and what is left of R and M for the adjustable contacts
  Vec3 r_left = resultant, m_left = moment;
  for (int i = 0; i < n; ++i) {
    if (contacts[i].fixed_force < 0) continue;
    out.force[i] = contacts[i].fixed_force * normal[i];
    out.normal[i] = contacts[i].fixed_force;
    r_left -= out.force[i];
    m_left -= (contacts[i].point - c).cross(out.force[i]);
  }
  if (na == 0) return out;
  double spread = 1e-3;
  for (int i : adjustable) spread = std::max(spread, (contacts[i].point - c).norm());

  // columns: λ (na x K), r+ r- (6 x 2), per contact s a w, level s a; rows: 6 balance, per
  // contact min and max, level
  const int K = std::max(3, k.edges);
  const int nl = na * K, c_res = nl, c_con = c_res + 12, c_lev = c_con + 3 * na;
  // with a moment band: per moment row a free pair m+ m- and the slack of m+ + m- <= band
  const bool banded = moment_band > 0;
  const int r_lev = 6 + 2 * na, c_band = c_lev + 2;
  const int cols = c_band + (banded ? 9 : 0), rows = r_lev + 1 + (banded ? 3 : 0);
  RowMatrix T = RowMatrix::Zero(rows + 1, cols + 1);
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(cols);
  std::vector<int> basis(rows);
  const double cap = k.max_force / std::sqrt(1.0 + k.mu * k.mu);
  std::vector<Vec3> edge(nl);
  for (int a = 0; a < na; ++a) {
    const int i = adjustable[a];
    const Vec3 t1 = Perpendicular(normal[i]), t2 = normal[i].cross(t1);
    const Vec3 arm = contacts[i].point - c;
    for (int e = 0; e < K; ++e) {
      const double th = 2.0 * M_PI * e / K;
      const int j = a * K + e;
      edge[j] = normal[i] + k.mu * (std::cos(th) * t1 + std::sin(th) * t2);
      T.block<3, 1>(0, j) = edge[j];
      T.block<3, 1>(3, j) = arm.cross(edge[j]) / spread;
      T(6 + 2 * a, j) = 1.0;              // min row
      T(6 + 2 * a + 1, j) = 1.0;          // max row
      T(r_lev, j) = 1.0;                  // level row
      cost[j] = 1.0 - contacts[i].stick;  // each edge's normal part is 1
    }
    const double top = contacts[i].max_normal >= 0 ? std::min(cap, contacts[i].max_normal) : cap;
    double lo = contacts[i].min_force >= 0 ? contacts[i].min_force : k.min_force;
    if (contacts[i].max_normal >= 0) lo = std::min(lo, top);
    T(6 + 2 * a, c_con + 3 * a) = -1.0;     // s
    T(6 + 2 * a, c_con + 3 * a + 1) = 1.0;  // a
    T(6 + 2 * a, cols) = lo;
    cost[c_con + 3 * a + 1] = k.penalty;
    basis[6 + 2 * a] = c_con + 3 * a + 1;
    T(6 + 2 * a + 1, c_con + 3 * a + 2) = 1.0;  // w
    T(6 + 2 * a + 1, cols) = top;
    basis[6 + 2 * a + 1] = c_con + 3 * a + 2;
  }
  T(r_lev, c_lev) = -1.0;
  T(r_lev, c_lev + 1) = 1.0;
  T(r_lev, cols) = std::max(0.0, level) * na;
  cost[c_lev + 1] = k.penalty;
  basis[r_lev] = c_lev + 1;
  for (int m = 0; banded && m < 3; ++m) {
    const int r = r_lev + 1 + m, c0 = c_band + 3 * m;
    T(3 + m, c0) = 1.0;  // m+ in the moment row (scaled like it, by 1/spread)
    T(3 + m, c0 + 1) = -1.0;
    T(r, c0) = T(r, c0 + 1) = T(r, c0 + 2) = 1.0;
    T(r, cols) = moment_band / spread;
    basis[r] = c0 + 2;
  }
  Eigen::Matrix<double, 6, 1> b;
  b << r_left, m_left / spread;
  for (int r = 0; r < 6; ++r) {
    T(r, c_res + 2 * r) = 1.0;
    T(r, c_res + 2 * r + 1) = -1.0;
    T(r, cols) = b[r];
    cost[c_res + 2 * r] = cost[c_res + 2 * r + 1] = k.penalty;
    if (b[r] < 0) T.row(r) *= -1.0;
    basis[r] = c_res + 2 * r + (b[r] < 0 ? 1 : 0);
  }
  // reduced costs of the starting basis
  T.row(rows).head(cols) = cost.transpose();
  for (int r = 0; r < rows; ++r) T.row(rows) -= cost[basis[r]] * T.row(r);
  out.pivots = Simplex(&T, &basis, 50 * rows, 10 * rows);

  Eigen::VectorXd x = Eigen::VectorXd::Zero(cols);
  for (int r = 0; r < rows; ++r) x[basis[r]] = std::max(0.0, T(r, cols));
  double lower_residual = x[c_lev + 1];
  for (int a = 0; a < na; ++a) {
    const int i = adjustable[a];
    Vec3 f = Vec3::Zero();
    for (int e = 0; e < K; ++e) f += x[a * K + e] * edge[a * K + e];
    out.force[i] = f;
    out.normal[i] = f.dot(normal[i]);
    lower_residual = std::max(lower_residual, x[c_con + 3 * a + 1]);
  }
  Vec3 sum = Vec3::Zero(), torque = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    sum += out.force[i];
    torque += (contacts[i].point - c).cross(out.force[i]);
  }
  out.residual_force = (sum - resultant).norm();
  out.residual_moment = (torque - moment).norm();
  const Vec3 off = (torque - moment).cwiseAbs();
  out.feasible = out.residual_force <= k.tolerance &&
                 (banded ? off.maxCoeff() <= moment_band + k.tolerance * spread
                         : out.residual_moment <= k.tolerance * spread) &&
                 lower_residual <= k.tolerance;
  return out;
}

}  // namespace inhand
