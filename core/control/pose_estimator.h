// PoseEstimator: the object pose O the local manipulation controller works with, from what the
// hand senses only: the vision pose (slow, noisy) fused with the grip contact points (every
// tick, precise; paper §II: "tactile feedback to estimate the contact position").
//
// Between vision frames the contacts carry the pose: under the paper's assumption that contact
// positions do not move relative to the object within a cycle (eq. 2), the grip contacts are
// anchored in the object frame and the pose follows their rigid motion (a least-squares fit,
// Kabsch, with three or more contacts; the translation alone with two). Rolling and sliding
// break the assumption slowly; vision corrects that: at each new vision frame the estimate is
// pulled towards the vision pose by 1 - exp(-Δt/τ) (τ for position and orientation separately)
// and the contacts are anchored again there.
//
// Orientation noise: vision states its accuracy per palm axis (PoseEstimate::orientation_sigma,
// σ_k). The contact-carried orientation drifts (rolling contacts are not material points) like
// a random walk of rate `orientation_drift` (d); per axis k a scalar Kalman filter keeps the
// variance P_k of the estimate: at a vision frame after Δt, P⁻ = P + d² Δt, K_k = P⁻ / (P⁻ + σ_k²),
// P = (1 - K_k) P⁻, and the pull towards vision on that axis is K_k times the τ pull above. An
// exact vision (σ = 0) gives K = 1: the pull is the τ pull alone, as without a noise model; a
// noisy one only corrects the contacts' drift. With fewer than two anchored contacts (before the
// grasp) or with `tactile` off the estimate is that low-passed vision pose alone.
//
// inputs: vision PoseEstimate (stamped), grip contact points (palm frame) by finger.
// outputs: the pose estimate (palm frame). No object geometry, mass or friction.
#pragma once

#include <array>

#include "core/common/types.h"

namespace inhand {

struct PoseEstimatorConfig {
  bool tactile = true;             // the grip contacts carry the pose between vision frames
  double position_time = 0.03;     // τ of the pull towards the vision position [s]; 0: take it
  double orientation_time = 0.03;  // τ of the pull towards the vision orientation [s]; 0: take it
  // the contacts' rotation is fitted from this many contacts on (fewer: translation only)
  int min_rotation_contacts = 3;
  // and the translation from this many (1: a single contact left, e.g. the thumb under a
  // falling object, still moves the estimate)
  int min_translation_contacts = 2;
  double orientation_drift = 0.03;  // d: drift rate of the contact-carried orientation [rad/√s]
};

class PoseEstimator {
 public:
  explicit PoseEstimator(const PoseEstimatorConfig& config = {}) : config_(config) {}

  void Reset();
  // grip[i]: finger i is a grip contact this tick, at points[i] (palm frame).
  // Returns whether an estimate exists (false until the first vision pose).
  bool Update(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
              const std::array<Vec3, kNumFingers>& points);

  bool valid() const { return valid_; }
  const Pose& pose() const { return pose_; }
  // how many contacts carried the pose in the last update
  int tracking_contacts() const { return tracking_; }
  const PoseEstimatorConfig& config() const { return config_; }

 private:
  // the pose that moves the anchors onto the points (rigid fit); false with fewer than
  // min_translation_contacts
  bool Fit(const std::array<bool, kNumFingers>& use, const std::array<Vec3, kNumFingers>& points,
           Pose* out) const;
  void Anchor(const std::array<bool, kNumFingers>& grip,
              const std::array<Vec3, kNumFingers>& points);

  PoseEstimatorConfig config_;
  Pose pose_ = Pose::Identity();
  bool valid_ = false;
  double stamp_ = 0.0;
  int tracking_ = 0;
  Vec3 variance_ = Vec3::Zero();            // P per palm axis [rad²]
  std::array<Vec3, kNumFingers> anchor_{};  // contact points in the object frame
  std::array<bool, kNumFingers> anchored_{};
};

}  // namespace inhand
