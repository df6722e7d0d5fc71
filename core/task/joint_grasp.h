// JointGrasp: the simplest grasp that works on an unknown object. Each finger closes in joint
// space from where it starts towards a closing posture until its fingertip touches; then an
// integral law on the sensed normal force pushes the fingertip towards the centroid of the
// sensed contact points (mapped to the joints by FingerIk's damped-least-squares step)
// until the force is the desired grip force. No object motion, no planning: the baseline the
// full local manipulation controller is measured against, and the grasp of the hold scenarios.
// Once the grasp is stable the posture is held (stiffness through the joint servos).
//
// inputs: SensorFrame.q, SensorFrame.tactile[i].{in_contact, point, force}
// outputs: q_desired, per-finger role (grip once touching) and desired force, release_object
// once every finger has held its force within tolerance for `stable_time`.
#pragma once

#include <array>

#include "core/common/controller.h"
#include "core/control/finger_ik.h"
#include "core/model/hand_model.h"

namespace inhand {

struct JointGraspConfig {
  JointVector q_close = JointVector::Zero();  // where they head until they touch [rad]
  double close_speed = 0.6;                   // joint speed while approaching [rad/s]
  double grip_force = 1.0;                    // desired normal force per finger [N]
  double force_gain = 0.02;                   // integral gain [m/(N s)] along the push direction
  double damping = 0.01;                      // DLS damping of the Jacobian inverse [m]
  double stable_tolerance = 0.3;              // |f - f_des| / f_des for "stable" [-]
  double stable_time = 0.3;                   // [s]
};

class JointGrasp final : public Controller {
 public:
  JointGrasp(const JointGraspConfig& config, const HandModel& model);
  JointGrasp(const JointGrasp&) = delete;  // ik_ points at model_
  JointGrasp& operator=(const JointGrasp&) = delete;
  void Reset(const SensorFrame& first) override;
  ControlCommand Step(const SensorFrame& frame) override;
  std::string Describe() const override;

  // statechart phase codes this controller reports in ControlCommand.task_phase
  static constexpr int kApproach = 1, kSqueeze = 2, kStable = 3;

 private:
  JointGraspConfig config_;
  HandModel model_;
  FingerIk ik_;  // its damped-least-squares step, at config_.damping
  JointVector q_des_ = JointVector::Zero();
  std::array<bool, kNumFingers> touched_{};
  double last_t_ = 0.0, stable_since_ = -1.0;
  int phase_ = kApproach;
};

}  // namespace inhand
