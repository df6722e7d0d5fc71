#include "core/task/joint_grasp.h"

#include <algorithm>
#include <cmath>

namespace inhand {

JointGrasp::JointGrasp(const JointGraspConfig& config, const HandModel& model)
    : config_(config), model_(model), ik_(model_, IkConfig{.damping = config.damping}) {}

void JointGrasp::Reset(const SensorFrame& first) {
  q_des_ = first.q;
  touched_.fill(false);
  last_t_ = first.t;
  stable_since_ = -1.0;
  phase_ = kApproach;
}

ControlCommand JointGrasp::Step(const SensorFrame& frame) {
  const double dt = std::max(0.0, frame.t - last_t_);
  last_t_ = frame.t;
  ControlCommand cmd;

  // centroid of the sensed contact points: the push direction of every touching finger
  Vec3 centroid = Vec3::Zero();
  int touching = 0;
  for (const TactileReading& t : frame.tactile) {
    if (!t.in_contact) continue;
    centroid += t.point;
    ++touching;
  }
  if (touching) centroid /= touching;

  bool all_stable = true;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const TactileReading& tac = frame.tactile[i];
    touched_[i] = touched_[i] || tac.in_contact;
    FingerJoints qf = HandModel::Slice(q_des_, f);
    if (!touched_[i]) {
      // approach: move towards the closing posture at a bounded joint speed
      const double step = config_.close_speed * dt;
      const FingerJoints close = HandModel::Slice(config_.q_close, f);
      qf += (close - qf).cwiseMax(-step).cwiseMin(step);
      all_stable = false;
    } else if (phase_ == kStable) {
      // hold: the grasp is stable; the servos keep the posture that made it (no more force
      // integration, so the weight the human hands over cannot wind the fingers off the object)
      cmd.finger[i].role = FingerRole::kGrip;
      cmd.finger[i].force_desired = config_.grip_force;
    } else {
      // squeeze: integral on the force error along the direction to the contact centroid
      const double err = config_.grip_force - tac.force;
      Vec3 dir = centroid - tac.point;
      if (!tac.in_contact || touching < 2 || dir.norm() < 1e-4) {
        // lost touch or alone: keep closing along the finger's own closing direction
        dir = model_.TipPosition(f, HandModel::Slice(config_.q_close, f)) -
              model_.TipPosition(f, HandModel::Slice(frame.q, f));
      }
      if (dir.norm() > 1e-9) {
        const Vec3 dx = config_.force_gain * err * dt * dir.normalized();
        qf += ik_.DlsStep(f, HandModel::Slice(frame.q, f), dx);
      }
      all_stable = all_stable && tac.in_contact &&
                   std::abs(err) <= config_.stable_tolerance * config_.grip_force;
      cmd.finger[i].role = FingerRole::kGrip;
      cmd.finger[i].force_desired = config_.grip_force;
    }
    qf = qf.cwiseMax(model_.Lower(f)).cwiseMin(model_.Upper(f));
    HandModel::Place(f, qf, &q_des_);
    cmd.finger[i].primitive =
        Code(touched_[i] ? PrimitiveKind::kComposite : PrimitiveKind::kPosition);
  }
  cmd.q_desired = q_des_;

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
