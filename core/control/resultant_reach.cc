#include "core/control/resultant_reach.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace inhand {

Vec3 ResultantReach::Clamp(const Vec3& v) const {
  const Vec3 c = axes.transpose() * v;
  const Vec3 reached = axes * reach.cwiseProduct(c);
  Vec3 rest = v - reached;  // Σ (1 - w_k) c_k e_k
  const double norm = rest.norm();
  if (norm > friction) rest *= friction / norm;
  return reached + rest;
}

ResultantReach NormalReach(const std::vector<Vec3>& normals, const std::vector<double>& forces,
                           double mu, double span, double friction_share) {
  ResultantReach r;
  if (normals.size() < 2 || span <= 0) return r;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double pressed = 0.0;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    scatter += normals[i] * normals[i].transpose();
    pressed += std::max(0.0, i < forces.size() ? forces[i] : 0.0);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter / normals.size());
  const Vec3 lambda = eig.eigenvalues().cwiseMax(0.0);
  const double top = lambda.maxCoeff();
  if (top <= 0) return r;
  r.axes = eig.eigenvectors();
  for (int k = 0; k < 3; ++k) r.reach[k] = std::min(1.0, lambda[k] / (span * top));
  r.friction = friction_share * mu * pressed;
  return r;
}

}  // namespace inhand
