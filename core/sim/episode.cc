#include "core/sim/episode.h"

namespace inhand::sim {

HumanRelease::HumanRelease(const scenario::HumanSpec& human)
    : human_(human), release_at_(human.release_time >= 0 ? human.release_time : -1.0) {}

void HumanRelease::Update(const GroundTruth& truth, const ControlCommand& command, World* world) {
  if (!world->human_holding()) return;
  if (human_.release_on_request && command.release_object && release_at_ < 0)
    release_at_ = truth.t + human_.release_delay;
  if (release_at_ >= 0 && truth.t >= release_at_ - 1e-9) world->ReleaseObject();
}

TrueRotation::TrueRotation(const Eigen::Matrix3d& start) : previous_(start), motion_start_(start) {}

void TrueRotation::Update(const Eigen::Matrix3d& r, const ControlCommand& command) {
  if (command.motion_active && (!was_active_ || command.motion_id != last_motion_id_))
    motion_start_ = r;
  was_active_ = command.motion_active;
  last_motion_id_ = command.motion_id;
  cumulative_ += RotationVector(r * previous_.transpose());
  previous_ = r;
  since_motion_ =
      command.motion_active ? RotationVector(r * motion_start_.transpose()) : Vec3::Zero();
}

trace::TraceRecord Record(const GroundTruth& truth, const TrueRotation& rotation,
                          const SensorFrame& sensed, const ControlCommand& command) {
  trace::TraceRecord r;
  r.time = truth.t;
  r.obj_pos = truth.object.translation();
  r.obj_quat = Quat(truth.object.linear());
  r.obj_vel = truth.linear_velocity;
  r.obj_angvel = truth.angular_velocity;
  r.rel_rot = rotation.since_motion();
  r.cum_rot = rotation.cumulative();
  for (int i = 0; i < kNumFingers; ++i) {
    r.finger[i].force_true = truth.pads[i].force;
    r.finger[i].force_tangential_true = truth.pads[i].friction.norm();
    r.finger[i].point_true = truth.pads[i].point;
  }
  for (int k = 0; k < kNumJoints; ++k) r.joint[k].q = truth.q[k];
  r.holding = truth.human_holding;
  r.other_contacts = truth.other_contacts;
  r.SetSensed(sensed);
  r.SetCommand(command);
  return r;
}

}  // namespace inhand::sim
