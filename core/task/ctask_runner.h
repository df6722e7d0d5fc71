// CTaskRunner: runs a CTask (paper §III.B, Fig. 6) on the fingers of a TaskContext. Each finger
// runs its PTasks in order: a PTask starts its DMPL primitive and ends on its transition
// condition (an event from the sensed frame: contact, lost contact, goal reached, force
// settled, motion done, time) or its timeout; the CTask's object motion runs alongside, moved
// by the fingers whose PTasks manipulate. A hand-written CTask (a `ctask` task) and each action
// of the regrasp FSM (GaitExecutor, A1..A13 compiled into CTasks) run on it alike.
#pragma once

#include "core/task/task_context.h"

namespace inhand {

class CTaskRunner {
 public:
  // starts the task's object motion (if it has one) and every finger's first PTask
  // @pre `task` outlives the run
  void Start(TaskContext* ctx, const CTask& task, const SensorFrame& frame);
  // moves each finger whose PTask ended on to its next one; true once every finger has ended
  // its sequence (or runs its last PTask to the end) and the motion is done
  bool Step(TaskContext* ctx, const SensorFrame& frame);
  // finger f's current PTask has ended: its transition condition holds (or it timed out)
  bool Ended(const TaskContext& ctx, const SensorFrame& frame, Finger f) const;

 private:
  void StartPTask(TaskContext* ctx, const SensorFrame& frame, Finger f);

  const CTask* task_ = nullptr;
};

}  // namespace inhand
