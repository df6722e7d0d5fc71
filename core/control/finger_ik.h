// FingerIk: damped-least-squares inverse kinematics of one finger's fingertip position, inside
// the URDF joint limits, with the finger's one redundant degree of freedom pulled towards a
// comfortable posture in the Jacobian's null space.
//
// inputs: target fingertip centre (palm frame), seed joint angles, comfortable posture.
// outputs: joint angles within [lower, upper]; the residual |target - tip| and whether it is
// within tolerance. Joints that sit on a limit and are pushed outwards leave the active set.
#pragma once

#include "core/model/hand_model.h"

namespace inhand {

struct IkConfig {
  double damping = 0.01;  // DLS damping lambda [m]
  int max_iterations = 8;
  double tolerance = 1e-5;      // [m]
  double null_gain = 0.05;      // posture pull per iteration [-]
  double max_joint_step = 0.2;  // per call [rad]; bounds the servo target jump
};

struct IkResult {
  FingerJoints q = FingerJoints::Zero();
  double residual = 0.0;  // [m]
  bool converged = false;
  Vec3 distal = Vec3::Zero();  // the distal joint at q (FingerIk::DistalJoint(f, q)) [m]
};

class FingerIk {
 public:
  FingerIk(const HandModel& model, const IkConfig& config) : model_(&model), config_(config) {}

  // @pre seed within limits (it is clamped otherwise)
  // With `link_target` the null space serves the distal joint instead of the posture: the
  // point where the last link is hinged (the origin of link kJointsPerFinger - 1, a point
  // fixed to the tip link) goes as near it as the tip target leaves it (task priority: the
  // tip first), so the finger's one redundant degree of freedom places its last link
  IkResult Solve(Finger f, const Vec3& target, const FingerJoints& seed,
                 const FingerJoints& posture, const Vec3* link_target = nullptr) const;
  // the distal joint's position (the last link's origin), palm frame
  Vec3 DistalJoint(Finger f, const FingerJoints& q) const;
  // one damped-least-squares step: the joint motion that moves the tip by `dx` to first order
  // at posture q, J^T (J J^T + damping^2 I)^-1 dx; no limits, no null-space pull
  FingerJoints DlsStep(Finger f, const FingerJoints& q, const Vec3& dx) const;

  const IkConfig& config() const { return config_; }

 private:
  const HandModel* model_;
  IkConfig config_;
};

}  // namespace inhand
