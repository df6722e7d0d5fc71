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
// Carry bias (`carry_bias`, off at 0). What the contacts miss of a rotation is mostly not a
// random walk but a share of what they carry: measured in the Fig. 8 grasp (0.2 rad about x and
// back; the contacts alone, exact vision weighed as 1 rad), the object spins about the grasp axis
// (palm z) by ~0.3 rad per rad it turns about x, a spin about T's and M's normals that leaves
// their contact points where they are (F and R slide), and the rolling fit carries ~1.1 of the
// turn about x; with vision weighed at 0.05 rad that share is most of the task's error (0.020-0.023
// rad RMS with exact vision, 0.021-0.030 with 0.05 rad noise). The model: over a vision
// interval the object turns by (I + G) Δc, Δc the rotation the contacts carried since the last
// frame, G an unknown 3x3 matrix (how the pads slide and roll: the grasp's and the object's,
// no model of either; taken as constant while the grasp holds, learned each run). G joins the
// filter's state: per palm axis k the state is (e_k, G_k), e_k the orientation error and G_k
// row k of G; between frames e_k += G_k·Δc + w, w of variance
// d² Δt + (κ |Δc|)² (`carry_drift` κ: what the linear model misses grows with what the contacts
// carry, not with time; still contacts are exact, so d can be small), G_k's prior standard
// deviation s_G per entry, each entry bounded by `carry_bias_limit`. At a frame the estimate is
// first turned by Ĝ Δc (the share learned so far), then the innovation corrects e_k and G_k by
// the gains of that 4-state filter (the innovation's mean adds to e_k's variance as above). G is
// learned where the contacts carry a rotation and is unobservable along axes they do not turn
// about (it keeps its prior there, and multiplies a small Δc). Measured (Fig. 8 task, the
// default local controller, 0.5 cm + 0.05 rad seeds 1-8, with `orientation_drift` 0.002 and
// `innovation_bound` 3 beside s_G 0.2, κ 0.05): RMS 0.021-0.030 -> 0.013-0.025, mean 0.0245 ->
// 0.0208 (the default of scenarios/paper/local_controller.yaml since stop 23). Exact vision
// (σ = 0) is taken at once as before, Ĝ stays zero; off (s_G = 0): the scalar filter above.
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
  // the carry bias (see above): s_G, the prior standard deviation of each entry of G [rad/rad];
  // 0: off
  double carry_bias = 0.0;
  double carry_bias_limit = 1.0;  // |G_kj| at most [rad/rad]
  double carry_drift = 0.0;       // κ: e's random walk per rad carried [rad/rad]
};

class PoseEstimator {
 public:
  using Tips = std::array<Pose, kNumFingers>;

  explicit PoseEstimator(const PoseEstimatorConfig& config = {}) : config_(config) {}

  void Reset();
  // a new grasp: Ĝ of the carry bias is forgotten (back to its prior at the next frame). G is
  // how this grasp's pads slide and roll on this object; after a regrasp the last grasp's
  // share says nothing about the next one's (the local controller calls it when a finger
  // leaves the grip)
  void ForgetCarryBias();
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
  // Ĝ of the carry bias (zero while it is off or nothing was learned)
  const Eigen::Matrix3d& carry_gain() const { return carry_gain_; }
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
  // the same with the carry bias in the state (carry_bias > 0)
  void CorrectCarried(const PoseEstimate& vision, const Vec3& sigma, double dt);
  // shared by both: the rotation vector from the estimate to vision (palm axes); the variance
  // the innovation's mean adds to axis k's prior (its drift beyond its spread, b = Δt / T_m,
  // s2 = σ_k²; updates the mean); the estimate turned by a correction step
  Vec3 VisionError(const PoseEstimate& vision) const;
  double DriftExcess(int k, double e, double prior, double s2, double b);
  void Turn(const Vec3& step);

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
  // carry bias: Ĝ, the covariance of (e_k, G_k) per palm axis, the orientation after the last
  // frame's correction (Δc is measured from it)
  Eigen::Matrix3d carry_gain_ = Eigen::Matrix3d::Zero();
  std::array<Eigen::Matrix4d, 3> carry_cov_{};
  Eigen::Matrix3d frame_rotation_ = Eigen::Matrix3d::Identity();
  bool carry_valid_ = false;
};

}  // namespace inhand
