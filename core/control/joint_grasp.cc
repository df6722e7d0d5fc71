#include "core/control/joint_grasp.h"

#include <algorithm>
#include <cmath>

namespace inhand {

JointGrasp::JointGrasp(const JointGraspConfig& config) : config_(config) {}

void JointGrasp::Reset(const SensorFrame& first) {
  q_des_ = first.q;
  touched_.fill(false);
  squeeze_.fill(0.0);
  last_t_ = first.t;
  stable_since_ = -1.0;
  phase_ = kApproach;
}

ControlCommand JointGrasp::Step(const SensorFrame& frame) {
  const double dt = std::max(0.0, frame.t - last_t_);
  last_t_ = frame.t;
  ControlCommand cmd;
  bool all_stable = true;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const TactileReading& tac = frame.tactile[i];
    touched_[i] = touched_[i] || tac.in_contact;
    auto joints = q_des_.segment<kJointsPerFinger>(i * kJointsPerFinger);
    const auto close = config_.q_close.segment<kJointsPerFinger>(i * kJointsPerFinger);
    if (!touched_[i]) {
      // approach: move towards the closing posture at a bounded joint speed
      const double step = config_.close_speed * dt;
      joints += (close - joints).cwiseMax(-step).cwiseMin(step);
      all_stable = false;
    } else {
      // squeeze: integral on the force error, spread over the three flexion joints
      const double err = config_.grip_force - tac.force;
      squeeze_[i] = std::clamp(squeeze_[i] + config_.force_gain * err * dt, -config_.max_squeeze,
                               config_.max_squeeze);
      all_stable = all_stable && tac.in_contact &&
                   std::abs(err) <= config_.stable_tolerance * config_.grip_force;
      cmd.finger[i].role = FingerRole::kGrip;
      cmd.finger[i].force_desired = config_.grip_force;
    }
    cmd.finger[i].primitive = touched_[i] ? 2 : 1;
  }
  // the squeeze offset acts on top of the posture reached at touch
  cmd.q_desired = q_des_;
  for (int i = 0; i < kNumFingers; ++i)
    for (int j = 1; j < kJointsPerFinger; ++j)
      cmd.q_desired[i * kJointsPerFinger + j] += squeeze_[i] / 3.0;
  cmd.q_desired = cmd.q_desired.cwiseMax(config_.lower).cwiseMin(config_.upper);

  const bool all_touched = std::all_of(touched_.begin(), touched_.end(), [](bool b) { return b; });
  if (all_touched && phase_ == kApproach) phase_ = kSqueeze;
  if (phase_ >= kSqueeze) {
    if (all_stable) {
      if (stable_since_ < 0) stable_since_ = frame.t;
      if (frame.t - stable_since_ >= config_.stable_time) phase_ = kStable;
    } else if (phase_ == kSqueeze) {
      stable_since_ = -1.0;
    }
  }
  cmd.task_phase = phase_;
  cmd.release_object = phase_ == kStable;
  return cmd;
}

std::string JointGrasp::Describe() const {
  switch (phase_) {
    case kApproach:
      return "approach";
    case kSqueeze:
      return "squeeze";
    default:
      return "stable grasp";
  }
}

}  // namespace inhand
