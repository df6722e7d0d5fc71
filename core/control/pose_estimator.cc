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
  anchored_.fill(false);
}

bool PoseEstimator::Fit(const std::array<bool, kNumFingers>& use,
                        const std::array<Vec3, kNumFingers>& points, Pose* out) const {
  int n = 0;
  Vec3 a_mean = Vec3::Zero(), p_mean = Vec3::Zero();
  for (int i = 0; i < kNumFingers; ++i) {
    if (!use[i]) continue;
    a_mean += anchor_[i];
    p_mean += points[i];
    ++n;
  }
  if (n < std::max(1, config_.min_translation_contacts)) return false;
  a_mean /= n;
  p_mean /= n;
  Eigen::Matrix3d R = pose_.linear();
  if (n >= config_.min_rotation_contacts) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int i = 0; i < kNumFingers; ++i)
      if (use[i]) H += (anchor_[i] - a_mean) * (points[i] - p_mean).transpose();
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

void PoseEstimator::Anchor(const std::array<bool, kNumFingers>& grip,
                           const std::array<Vec3, kNumFingers>& points) {
  const Pose inv = pose_.inverse();
  for (int i = 0; i < kNumFingers; ++i) {
    anchored_[i] = grip[i];
    if (grip[i]) anchor_[i] = inv * points[i];
  }
}

bool PoseEstimator::Update(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
                           const std::array<Vec3, kNumFingers>& points) {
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
    if (Fit(use, points, &fit))
      pose_ = fit;
    else
      tracking_ = 0;
  }

  const bool fresh = vision.valid && (!valid_ || vision.stamp != stamp_);
  if (fresh) {
    if (!valid_) {
      pose_ = vision.pose;
      variance_ = vision.orientation_sigma.cwiseProduct(vision.orientation_sigma);
    } else {
      const double dt = vision.stamp - stamp_;
      const double ap = Gain(dt, config_.position_time);
      const double ar = Gain(dt, config_.orientation_time);
      pose_.translation() += ap * (vision.pose.translation() - pose_.translation());
      if (vision.orientation_sigma.isZero()) {
        const Quat q = Quat(pose_.linear()).slerp(ar, Quat(vision.pose.linear())).normalized();
        pose_.linear() = q.toRotationMatrix();
      } else {
        // per-axis Kalman gain on the rotation vector from the estimate to vision (palm axes)
        const Eigen::AngleAxisd err(vision.pose.linear() * pose_.linear().transpose());
        const Vec3 e = err.angle() * err.axis();
        const double d2 = config_.orientation_drift * config_.orientation_drift;
        Vec3 step;
        for (int k = 0; k < 3; ++k) {
          const double prior = variance_[k] + d2 * std::max(0.0, dt);
          const double s2 = vision.orientation_sigma[k] * vision.orientation_sigma[k];
          const double gain = prior / (prior + s2);
          variance_[k] = (1 - gain) * prior;
          step[k] = ar * gain * e[k];
        }
        if (step.norm() > 0)
          pose_.linear() =
              Eigen::AngleAxisd(step.norm(), step.normalized()).toRotationMatrix() * pose_.linear();
      }
    }
    valid_ = true;
    stamp_ = vision.stamp;
  }
  if (!valid_ || !config_.tactile) return valid_;
  // anchor again where vision moved the estimate; new contacts join where the estimate is
  if (fresh) {
    Anchor(grip, points);
  } else {
    const Pose inv = pose_.inverse();
    for (int i = 0; i < kNumFingers; ++i) {
      if (grip[i] && !anchored_[i]) {
        anchor_[i] = inv * points[i];
        anchored_[i] = true;
      }
    }
  }
  return true;
}

}  // namespace inhand
