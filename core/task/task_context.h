// TaskContext: what the parts of the task layer share while the ManipulationController runs
// them (the hand-over statechart, the task sequencer, the CTask runner, the gait executor and
// auto-replan): one FingerState per finger (its primitive and what each part keeps of it), the
// object motion being tracked, the set pose it is relative to and the object pose estimate.
//
// It sees the HandModel, the configuration and sensor frames only.
#pragma once

#include <array>
#include <memory>
#include <set>
#include <vector>

#include "core/control/local_controller.h"
#include "core/task/manipulation_config.h"
#include "core/task/primitives.h"

namespace inhand {

struct FingerState {
  std::unique_ptr<FingerPrimitive> primitive;  // the DMPL primitive driving the finger
  // where the finger held the object at the hand-over: PTask offsets are relative to it
  Vec3 nominal_tip = Vec3::Zero();
  bool pre_approach = false;  // hand-over: still moving to the pre-point
  // auto-replan: the finger re-approaches its last contact (replanning) after having lost it
  // (since lost_since); that contact's tip and the object position estimate then (if any); the
  // re-approach's start and how often it looked again
  bool replanning = false;
  double lost_since = -1.0;
  Vec3 last_contact_tip = Vec3::Zero(), last_contact_object = Vec3::Zero();
  bool last_contact_has_pose = false;
  double replan_t = 0.0;
  int replan_tries = 0;
  // the CTask runner: the finger's current PTask and its start
  size_t ptask = 0;
  double ptask_t = 0.0;
};

struct TaskContext {
  TaskContext(const HandModel& m, const ManipulationConfig& c) : model(&m), config(&c) {}

  // the measured fingertip centre, palm frame
  Vec3 Tip(const SensorFrame& frame, Finger f) const;
  // composite control in contact with the planned force, on the running task's convergence
  std::unique_ptr<FingerPrimitive> Grip(bool manipulating) const;
  // the desired object motion `motion` relative to the set pose, by `fingers`, from t
  void StartMotion(const std::vector<MotionWaypoint>& motion, Interpolation interpolation,
                   const std::set<Finger>& fingers, double t);
  // the motion is over: the set pose becomes its last target, and its desired motion is added
  // to the task's
  void FinishMotion();
  // some finger re-approaches its contact (auto-replan): the task and its motion wait
  bool Replanning() const;

  const HandModel* model;
  const ManipulationConfig* config;
  std::array<FingerState, kNumFingers> finger;
  ConvergenceConfig convergence;  // the running task's (a rotate task's guards dwell shorter)
  // the running rotate task's axis (palm frame; zero: none): its orientation error off that
  // axis is corrected with config->gait.off_axis_gain (ObjectTarget)
  Vec3 feedback_axis = Vec3::Zero();
  double off_axis_gain = 0.0;    // ... with this share per cycle
  double direction_time = -1.0;  // the grip fingers' direction carry (ObjectTarget)
  // vision fused with the grip contacts
  Pose pose = Pose::Identity();
  bool has_pose = false;
  Pose reference = Pose::Identity();  // the set pose the object is held at
  std::unique_ptr<ObjectCompositeManipulation> object;
  // the task's desired motion before the current one (cumulative over a regrasp task)
  Vec3 motion_base_rotation = Vec3::Zero(), motion_base_translation = Vec3::Zero();
  LocalOutput last;  // the local controller's last tick
};

}  // namespace inhand
