// JointGrasp: the simplest grasp that works on an unknown object, in joint space only.
// Each finger closes from where it starts towards a closing posture until its fingertip
// touches; then an integral law on the sensed normal force moves its flexion joints until the
// force is the desired grip force. No Cartesian planning: the baseline the full local
// manipulation controller is measured against, and the grasp of the first hold scenarios.
//
// inputs: SensorFrame.q, SensorFrame.tactile[i].{in_contact, force}
// outputs: q_desired, per-finger role (grip once touching) and desired force, release_object
// once every finger has held its force within tolerance for `stable_time`.
#pragma once

#include <array>

#include "core/task/controller.h"

namespace inhand {

struct JointGraspConfig {
  JointVector q_close = JointVector::Zero();  // where they head until they touch [rad]
  double close_speed = 0.6;                   // joint speed while approaching [rad/s]
  double grip_force = 1.0;                    // desired normal force per finger [N]
  double force_gain = 0.15;                   // integral gain [rad/(N s)]
  double max_squeeze = 0.35;                  // bound on the integral's joint offset [rad]
  double stable_tolerance = 0.3;              // |f - f_des| / f_des for "stable" [-]
  double stable_time = 0.3;                   // [s]
  JointVector lower = JointVector::Constant(-3.2), upper = JointVector::Constant(3.2);
};

class JointGrasp final : public Controller {
 public:
  explicit JointGrasp(const JointGraspConfig& config);
  void Reset(const SensorFrame& first) override;
  ControlCommand Step(const SensorFrame& frame) override;
  std::string Describe() const override;

  // statechart phase codes this controller reports in ControlCommand.task_phase
  static constexpr int kApproach = 1, kSqueeze = 2, kStable = 3;

 private:
  JointGraspConfig config_;
  JointVector q_des_ = JointVector::Zero();
  std::array<bool, kNumFingers> touched_{};
  std::array<double, kNumFingers> squeeze_{};  // flexion offset from the integral law [rad]
  double last_t_ = 0.0, stable_since_ = -1.0;
  int phase_ = kApproach;
};

}  // namespace inhand
