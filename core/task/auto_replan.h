// AutoReplan: the contingency of paper §III.B, a finger that unexpectedly leaves the object
// surface. A grip finger that has lost its tactile contact for replan_delay re-approaches its
// last contact, carried by the object's estimated displacement since, along its last force
// direction, and grips again once it has touched and settled; while it does, the others hold
// and the task (its motion and FSM) waits. A re-approach that has not touched after
// replan_retry looks again from the latest estimate, one overshoot further each time. An
// episode (some finger re-approaching) longer than replan_timeout is a fault.
#pragma once

#include "core/task/task_context.h"

namespace inhand {

class AutoReplan {
 public:
  void Reset() { since_ = -1.0; }
  // lost contacts start re-approaches, settled ones grip again; true while some finger still
  // re-approaches (the task waits)
  bool Step(TaskContext* ctx, const SensorFrame& frame);
  // the current episode has run past replan_timeout (call once per task tick)
  bool TimedOut(const TaskContext& ctx, double t);
  // every re-approach is given up (the controller stops)
  static void Cancel(TaskContext* ctx);

 private:
  void CheckLostContacts(TaskContext* ctx, const SensorFrame& frame) const;
  // re-approach finger f's last contact, moved with the object since it was lost
  void StartReapproach(TaskContext* ctx, const SensorFrame& frame, Finger f) const;

  double since_ = -1.0;  // the current episode's start
};

}  // namespace inhand
