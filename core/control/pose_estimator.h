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
// Rolling (`rolling`, Update with the fingertip frames): a fingertip rolls on the object, so the
// sensed contact point moves over both surfaces and is no material point of the object; its
// rigid motion showed 0.69 of a 0.2 rad rotation of the Fig. 8 sphere. Under rolling without
// slip the object's material point at the contact moves with the fingertip's material point
// there (their velocities are equal), and the fingertip's pose is known from the joint angles:
// each anchor is also kept in its fingertip's frame, and the pose follows the rigid motion of
// those fingertip points (1.14 of the same rotation: the pads also slide a little). Both fits
// are exact while nothing moves; vision corrects what the contacts miss.
//
// Orientation noise: vision states its accuracy per palm axis (PoseEstimate::orientation_sigma,
// σ_k; `orientation_sigma` here overrides it per axis with what the controller assumes). The
// contact-carried orientation drifts (rolling contacts are not material points, pads slip)
// like a random walk of rate `orientation_drift` (d); per axis k a scalar Kalman filter keeps
// the variance P_k of the estimate: at a vision frame after Δt, P⁻ = P + d² Δt,
// K_k = P⁻ / (P⁻ + σ_k²), P = (1 - K_k) P⁻, and the estimate moves K_k of the way to vision on
// that axis. A small d averages many frames (σ/√N) while the contacts hold the object still; the
// drift the contacts do not see is not a random walk, though: a slip at the release, a bias
// proportional to the rotation the contacts carry (0.1-0.3 rad/rad, above). That shows in the
// innovation ν_k (vision - estimate): its mean m_k over `innovation_time` (T_m, b = Δt/T_m,
// m_k += b (ν_k - m_k)) has the variance b/(2-b) (P⁻ + σ_k²) when the model holds; the excess
// of m_k² over `innovation_bound`² (c) times that variance is drift the model missed and is
// added to P⁻, so vision takes over as fast as the evidence for the drift grows. An exact
// vision (σ = 0) keeps the τ pull alone, as without a noise model. With fewer than two anchored
// contacts (before the grasp) or with `tactile` off the estimate is that filtered vision alone.
//
// inputs: vision PoseEstimate (stamped), grip contact points and fingertip frames (palm frame)
// by finger. outputs: the pose estimate (palm frame). No object geometry, mass or friction.
#pragma once

#include <array>

#include "core/common/types.h"

namespace inhand {

struct PoseEstimatorConfig {
  bool tactile = true;          // the grip contacts carry the pose between vision frames
  bool rolling = true;          // ... by the fingertips' material points (see above)
  double position_time = 0.03;  // τ of the pull towards the vision position [s]; 0: take it
  // τ of the pull towards an exact vision orientation [s]; 0: take it (the Kalman gain of σ 0)
  double orientation_time = 0.0;
  // the contacts' rotation is fitted from this many contacts on (fewer: translation only)
  int min_rotation_contacts = 3;
  // and the translation from this many (1: a single contact left, e.g. the thumb under a
  // falling object, still moves the estimate)
  int min_translation_contacts = 2;
  double orientation_drift = 0.01;  // d: drift rate of the contact-carried orientation [rad/√s]
  double innovation_time = 0.3;     // T_m: the innovation's mean [s]; 0: no drift detection
  double innovation_bound = 2.0;    // c: standard deviations of that mean the model explains
  // σ_k the vision orientation is weighed with [rad] per palm axis; < 0: as vision states it
  Vec3 orientation_sigma = Vec3::Constant(-1.0);
};

class PoseEstimator {
 public:
  using Tips = std::array<Pose, kNumFingers>;

  explicit PoseEstimator(const PoseEstimatorConfig& config = {}) : config_(config) {}

  void Reset();
  // grip[i]: finger i is a grip contact this tick, at points[i] (palm frame). Without the
  // fingertip frames the sensed points carry the pose (`rolling` unused).
  // Returns whether an estimate exists (false until the first vision pose).
  bool Update(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
              const std::array<Vec3, kNumFingers>& points);
  // tips[i]: finger i's fingertip link frame (palm frame, from the joint angles)
  bool Update(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
              const std::array<Vec3, kNumFingers>& points, const Tips& tips);

  bool valid() const { return valid_; }
  const Pose& pose() const { return pose_; }
  // how many contacts carried the pose in the last update
  int tracking_contacts() const { return tracking_; }
  // P per palm axis [rad²] (zero while vision is exact)
  const Vec3& orientation_variance() const { return variance_; }
  // the standard deviation of vision's position noise left in the estimate, per palm axis [m]:
  // the stated σ_k through the pull of each frame, g = 1 - exp(-Δt/τ), stationary
  // σ_k sqrt(g / (2 - g)) (an EMA of white noise); zero while vision states no accuracy
  const Vec3& position_noise() const { return position_noise_; }
  const PoseEstimatorConfig& config() const { return config_; }

 private:
  bool Step(const PoseEstimate& vision, const std::array<bool, kNumFingers>& grip,
            const std::array<Vec3, kNumFingers>& points, const Tips* tips);
  // the point contact i carries the pose to: the sensed point, or with tips the fingertip's
  // material point that touched the object when it was anchored
  Vec3 Carried(int i, const std::array<Vec3, kNumFingers>& points, const Tips* tips) const;
  // the pose that moves the anchors onto the carried points (rigid fit); false with fewer than
  // min_translation_contacts
  bool Fit(const std::array<bool, kNumFingers>& use, const std::array<Vec3, kNumFingers>& points,
           const Tips* tips, Pose* out) const;
  void Anchor(int i, const Vec3& point, const Tips* tips);
  // the Kalman step of the orientation towards a noisy vision frame Δt after the last
  void CorrectOrientation(const PoseEstimate& vision, const Vec3& sigma, double dt);

  PoseEstimatorConfig config_;
  Pose pose_ = Pose::Identity();
  bool valid_ = false;
  double stamp_ = 0.0;
  int tracking_ = 0;
  Vec3 variance_ = Vec3::Zero();                // P per palm axis [rad²]
  Vec3 innovation_ = Vec3::Zero();              // m per palm axis [rad]
  Vec3 position_noise_ = Vec3::Zero();          // [m]
  std::array<Vec3, kNumFingers> anchor_{};      // contact points in the object frame
  std::array<Vec3, kNumFingers> tip_anchor_{};  // and in their fingertip's frame
  std::array<bool, kNumFingers> anchored_{};
};

}  // namespace inhand
