#include "core/control/contact_slip.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace inhand {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// a prediction more sensitive than this to the others' errors (the others on one line) gives no
// estimate
constexpr double kMaxGain = 5.0;
// a contact slides only if the others fit one rigid motion within this factor of the best
// such fit's squared misfit, plus the floor (0.05 mm/s over a 2 ms tick) [m]
constexpr double kAmbiguity = 4.0;
constexpr double kFitFloor = 1e-7;

Eigen::Matrix3d Skew(const Vec3& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// the rows of d = v + ω x r = v - [r]x ω: A = [I, -[r]x]
Eigen::Matrix<double, 3, 6> Rows(const Vec3& r) {
  Eigen::Matrix<double, 3, 6> a;
  a << Eigen::Matrix3d::Identity(), -Skew(r);
  return a;
}

}  // namespace

SlipEstimate ContactSlip(const SlipContacts& contacts) {
  SlipEstimate out;
  int n = 0;
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < kNumFingers; ++i)
    if (contacts.use[i]) {
      c += contacts.before[i];
      ++n;
    }
  if (n < 4) return out;
  c /= n;
  // normal equations of every contact, then each one's left out
  Mat6 ata = Mat6::Zero();
  Vec6 atb = Vec6::Zero();
  std::array<Eigen::Matrix<double, 3, 6>, kNumFingers> a{};
  std::array<Vec3, kNumFingers> d{};
  for (int i = 0; i < kNumFingers; ++i) {
    if (!contacts.use[i]) continue;
    a[i] = Rows(contacts.before[i] - c);
    d[i] = contacts.after[i] - contacts.before[i];
    ata += a[i].transpose() * a[i];
    atb += a[i].transpose() * d[i];
  }
  std::array<double, kNumFingers> fit{};
  double best = 1e300;
  for (int i = 0; i < kNumFingers; ++i) {
    if (!contacts.use[i]) continue;
    const Mat6 m = ata - a[i].transpose() * a[i];
    const Eigen::LDLT<Mat6> ldlt(m);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) continue;
    // the prediction's sensitivity to the others' errors: a_i M⁻¹ a_iᵀ; under isotropic
    // errors of σ per contact the gap has spread σ sqrt(1 + λmax) (the thumb below three
    // fingers nearly on one line: λmax ~ 100)
    const Eigen::Matrix3d p = a[i] * ldlt.solve(a[i].transpose());
    const double gain =
        std::sqrt(1.0 + Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p).eigenvalues()[2]);
    if (!(gain < kMaxGain)) continue;
    const Vec6 twist = ldlt.solve(atb - a[i].transpose() * d[i]);
    // how well the others alone fit one rigid motion: i the only slider explains the rest
    double misfit = 0.0;
    for (int j = 0; j < kNumFingers; ++j)
      if (j != i && contacts.use[j]) misfit += (d[j] - a[j] * twist).squaredNorm();
    Vec3 s = d[i] - a[i] * twist;
    const Vec3& nrm = contacts.normal[i];
    if (!nrm.isZero()) s -= nrm.dot(s) * nrm;
    out.slide[i] = s;
    out.valid[i] = true;
    fit[i] = misfit;
    best = std::min(best, misfit);
  }
  // only the contacts whose sliding explains the grasp about as well as the best one slide
  for (int i = 0; i < kNumFingers; ++i)
    if (out.valid[i] && fit[i] > kAmbiguity * best + kFitFloor * kFitFloor) out.slide[i].setZero();
  return out;
}

}  // namespace inhand
