#include "core/control/pose_estimator.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace inhand {
namespace {

// share of the way towards a new sample after dt with time constant tau
double Gain(double dt, double tau) {
  if (tau <= 0) return 1.0;
  return 1.0 - std::exp(-std::max(0.0, dt) / tau);
}

}  // namespace

void PoseEstimator::Reset() {
  pose_ = Pose::Identity();
  valid_ = false;
  stamp_ = 0.0;
  tracking_ = 0;
  variance_.setZero();
  innovation_.setZero();
  position_noise_.setZero();
  anchored_.fill(false);
  carry_gain_.setZero();
  frame_rotation_.setIdentity();
  carry_valid_ = false;
}

void PoseEstimator::ForgetCarryBias() {
  carry_gain_.setZero();
  carry_valid_ = false;
}

Vec3 PoseEstimator::Carried(int i, const std::array<Vec3, kNumFingers>& points,
                            const Tips* tips) const {
  return tips ? Vec3((*tips)[i] * tip_anchor_[i]) : points[i];
}

bool PoseEstimator::Fit(const std::array<bool, kNumFingers>& use,
                        const std::array<Vec3, kNumFingers>& points, const Tips* tips,
                        Pose* out) const {
  std::array<Vec3, kNumFingers> p;
  int n = 0;
  Vec3 a_mean = Vec3::Zero(), p_mean = Vec3::Zero();
  for (int i = 0; i < kNumFingers; ++i) {
    if (!use[i]) continue;
    p[i] = Carried(i, points, tips);
    a_mean += anchor_[i];
    p_mean += p[i];
    ++n;
  }
  if (n < std::max(1, config_.min_translation_contacts)) return false;
  a_mean /= n;
  p_mean /= n;
  Eigen::Matrix3d R = pose_.linear();
  if (n >= config_.min_rotation_contacts) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int i = 0; i < kNumFingers; ++i)
      if (use[i]) H += (anchor_[i] - a_mean) * (p[i] - p_mean).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vec3 s = svd.singularValues();
    // contacts (nearly) on a line leave the rotation about it open: keep the rotation then
    if (s[1] > 0.05 * s[0] && s[0] > 1e-12) {
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
      R = svd.matrixV() * D * svd.matrixU().transpose();
    }
  }
  out->linear() = R;
  out->translation() = p_mean - R * a_mean;
  return true;
}

void PoseEstimator::Anchor(int i, const Vec3& point, const Tips* tips) {
  anchor_[i] = pose_.inverse() * point;
  if (tips) tip_anchor_[i] = (*tips)[i].inverse() * point;
  anchored_[i] = true;
}

Vec3 PoseEstimator::VisionError(const PoseEstimate& vision) const {
  const Eigen::AngleAxisd err(vision.pose.linear() * pose_.linear().transpose());
  return err.angle() * err.axis();
}

double PoseEstimator::DriftExcess(int k, double e, double prior, double s2, double b) {
  // drift the random walk does not explain: the innovation's mean beyond its spread
  innovation_[k] += b * (e - innovation_[k]);
  const double c2 = config_.innovation_bound * config_.innovation_bound;
  return std::max(0.0, innovation_[k] * innovation_[k] - c2 * b / (2 - b) * (prior + s2));
}

void PoseEstimator::Turn(const Vec3& step) {
  if (step.norm() > 0)
    pose_.linear() =
        Eigen::AngleAxisd(step.norm(), step.normalized()).toRotationMatrix() * pose_.linear();
}

void PoseEstimator::CorrectOrientation(const PoseEstimate& vision, const Vec3& sigma, double dt) {
  // per-axis Kalman gain on the rotation vector from the estimate to vision (palm axes)
  const Vec3 e = VisionError(vision);
  const double d2 = config_.orientation_drift * config_.orientation_drift;
  const double b = config_.innovation_time > 0 ? std::min(1.0, dt / config_.innovation_time) : 0;
  Vec3 step;
  for (int k = 0; k < 3; ++k) {
    double prior = variance_[k] + d2 * dt;
    const double s2 = sigma[k] * sigma[k];
    if (b > 0) prior += DriftExcess(k, e[k], prior, s2, b);
    const double gain = s2 > 0 ? prior / (prior + s2) : 1.0;
    variance_[k] = (1 - gain) * prior;
    step[k] = gain * e[k];
  }
  Turn(step);
}

void PoseEstimator::CorrectCarried(const PoseEstimate& vision, const Vec3& sigma, double dt) {
  const double s0 = config_.carry_bias;
  if (!carry_valid_) {
    carry_valid_ = true;
    carry_gain_.setZero();
    for (int k = 0; k < 3; ++k) {
      carry_cov_[k] = Eigen::Matrix4d::Identity() * (s0 * s0);
      carry_cov_[k](0, 0) = variance_[k];
    }
    frame_rotation_ = pose_.linear();
  }
  // the rotation the contacts carried since the last frame, turned by the share they miss
  const Vec3 dc = RotationVector(pose_.linear() * frame_rotation_.transpose());
  const Vec3 missed = carry_gain_ * dc;
  if (missed.norm() > 0) pose_.linear() = RotationFromVector(missed) * pose_.linear();
  const Vec3 e = VisionError(vision);
  const double d2 = config_.orientation_drift * config_.orientation_drift;
  const double k2 = config_.carry_drift * config_.carry_drift;
  const double b = config_.innovation_time > 0 ? std::min(1.0, dt / config_.innovation_time) : 0;
  const double limit = config_.carry_bias_limit;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F.block<1, 3>(0, 1) = dc.transpose();
  Vec3 step;
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix4d P = F * carry_cov_[k] * F.transpose();
    P(0, 0) += d2 * dt + k2 * dc.squaredNorm();
    const double s2 = sigma[k] * sigma[k];
    if (b > 0) P(0, 0) += DriftExcess(k, e[k], P(0, 0), s2, b);
    const double S = P(0, 0) + s2;
    if (S <= 0) {  // exact vision on this axis: take it, G unchanged
      step[k] = e[k];
      carry_cov_[k] = P;
      carry_cov_[k].row(0).setZero();
      carry_cov_[k].col(0).setZero();
      variance_[k] = 0;
      continue;
    }
    const Eigen::Vector4d K = P.col(0) / S;
    const Eigen::Vector4d x = K * e[k];
    P -= K * P.row(0);
    carry_cov_[k] = 0.5 * (P + P.transpose());
    variance_[k] = carry_cov_[k](0, 0);
    step[k] = x[0];
    for (int j = 0; j < 3; ++j)
      carry_gain_(k, j) = std::clamp(carry_gain_(k, j) + x[1 + j], -limit, limit);
  }
  Turn(step);
  frame_rotation_ = pose_.linear();
}

bool PoseEstimator::Update(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
                           const std::array<Vec3, kNumFingers>& points) {
  return Step(vision, grip, points, nullptr);
}

bool PoseEstimator::Update(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
                           const std::array<Vec3, kNumFingers>& points, const Tips& tips) {
  return Step(vision, grip, points, config_.rolling ? &tips : nullptr);
}

bool PoseEstimator::Step(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
                         const std::array<Vec3, kNumFingers>& points, const Tips* tips) {
  // contacts that are no longer grip contacts leave the fit
  std::array<bool, kNumFingers> use{};
  tracking_ = 0;
  for (int i = 0; i < kNumFingers; ++i) {
    if (!grip[i]) anchored_[i] = false;
    use[i] = config_.tactile && anchored_[i];
    tracking_ += use[i] ? 1 : 0;
  }
  if (valid_) {
    Pose fit;
    if (Fit(use, points, tips, &fit))
      pose_ = fit;
    else
      tracking_ = 0;
  }

  const bool fresh = vision.valid && (!valid_ || vision.stamp != stamp_);
  if (fresh) {
    Vec3 sigma = vision.orientation_sigma;
    for (int k = 0; k < 3; ++k)
      if (config_.orientation_sigma[k] >= 0) sigma[k] = config_.orientation_sigma[k];
    if (!valid_) {
      pose_ = vision.pose;
      variance_ = sigma.cwiseProduct(sigma);
      innovation_.setZero();
    } else {
      const double dt = std::max(0.0, vision.stamp - stamp_);
      const double g = Gain(dt, config_.position_time);
      pose_.translation() += g * (vision.pose.translation() - pose_.translation());
      position_noise_ = std::sqrt(g / (2 - g)) * vision.position_sigma;
      if (sigma.isZero()) {
        const Quat q = Quat(pose_.linear())
                           .slerp(Gain(dt, config_.orientation_time), Quat(vision.pose.linear()))
                           .normalized();
        pose_.linear() = q.toRotationMatrix();
      } else if (config_.carry_bias > 0) {
        CorrectCarried(vision, sigma, dt);
      } else {
        CorrectOrientation(vision, sigma, dt);
      }
    }
    valid_ = true;
    stamp_ = vision.stamp;
  }
  if (!valid_ || !config_.tactile) return valid_;
  // anchor again where vision moved the estimate; new contacts join where the estimate is
  for (int i = 0; i < kNumFingers; ++i)
    if (grip[i] && (fresh || !anchored_[i])) Anchor(i, points[i], tips);
  return true;
}

}  // namespace inhand
