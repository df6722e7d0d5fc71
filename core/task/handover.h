// HandoverStatechart: the human-robot hand-over of paper Fig. 5, up to the moment the object is
// the hand's. The human holds the object; the fingers approach the set contact points in finger
// position control (first to a pre-point outside them, then straight at them, on through them
// until they touch); each finger switches to composite control on its first touch (contact);
// with all four in composite control (grasp), forces within tolerance for stable_time make a
// stable grasp: release is requested, the human lets go, and once release_wait is over with the
// grip still holding the hand holds the object at the set pose where it is.
//
// A grasp not stable within grasp.timeout, or a grip that does not survive the hand-over within
// release_timeout, is a fault: the statechart ends there (TaskPhase::kEnd).
#pragma once

#include "core/task/gait_plan.h"
#include "core/task/task_context.h"

namespace inhand {

class HandoverStatechart {
 public:
  // kApproach .. kReleaseRequested while it runs; kEnd on a fault
  TaskPhase phase() const { return phase_; }
  TaskFault fault() const { return fault_; }

  // every finger starts towards its pre-point. The set contacts are the configured ones turned
  // to the comfortable contacts of `gait` (the first gait task's), if it is valid.
  void Reset(TaskContext* ctx, const GaitPlan& gait, const SensorFrame& first);
  // true once the object is the hand's (the set pose and the nominal contacts are taken)
  bool Step(TaskContext* ctx, const SensorFrame& frame);

 private:
  void StepGrasp(TaskContext* ctx, const SensorFrame& frame);

  TaskPhase phase_ = TaskPhase::kIdle;
  TaskFault fault_ = TaskFault::kNone;
  double phase_t_ = 0.0, stable_since_ = -1.0;
  std::array<Vec3, kNumFingers> points_{};  // the set contacts the approach aims at
};

}  // namespace inhand
