// TaskSequencer: the scenario's tasks, in order, once the hand holds the object (the hold and
// task phases of paper Fig. 5). Every task starts from a four-finger grip holding the set pose:
//
//   hold        hold the set pose for `duration`
//   manipulate  the object-centred composite action: a desired object motion carried out by the
//               manipulating fingers, then `settle`
//   regrasp     the finger gait (GaitExecutor)
//   ctask       a structural task (CTaskRunner)
//
// Auto-replan runs under every task, which waits while it does. A task that runs past its
// timeout, or an auto-replan episode past its own, is a fault: the sequencer stops and holds.
#pragma once

#include <string_view>

#include "core/task/auto_replan.h"
#include "core/task/ctask_runner.h"
#include "core/task/gait_executor.h"
#include "core/task/task_context.h"

namespace inhand {

class TaskSequencer {
 public:
  // `grasp_gait`: the gait the grasp was taken for (GaitExecutor::Start)
  void Reset(const GaitPlan& grasp_gait);
  // the object is the hand's: the first task starts
  void Start(TaskContext* ctx, const SensorFrame& frame);
  void Step(TaskContext* ctx, const SensorFrame& frame);

  // kHold or kTask while a task runs, kEnd once every task is done or on a fault
  TaskPhase phase() const { return phase_; }
  TaskFault fault() const { return fault_; }
  // the regrasp FSM's state while a regrasp task runs, else kNone
  RegraspState regrasp_state() const;
  // counts task starts (ControlCommand::motion_id)
  int motion_id() const { return motion_id_; }
  bool regrasping() const { return regrasping_; }
  // the regrasp action running (RegraspAction::id), 0 outside a regrasp task and once its
  // plan is done (the final hold)
  int regrasp_action() const;
  // the running task's name; empty outside the hold and task phases
  std::string_view task_name(const TaskContext& ctx) const;

 private:
  void StartTask(TaskContext* ctx, const SensorFrame& frame);
  void NextTask(TaskContext* ctx, const SensorFrame& frame);
  void Fault(TaskContext* ctx, TaskFault fault);

  GaitPlan grasp_gait_;
  TaskPhase phase_ = TaskPhase::kIdle;
  TaskFault fault_ = TaskFault::kNone;
  size_t index_ = 0;
  double task_t_ = 0.0, task_timeout_ = 0.0, settle_since_ = -1.0;
  int motion_id_ = 0;
  bool regrasping_ = false;
  AutoReplan replan_;
  GaitExecutor gait_;
  CTaskRunner ctask_;
};

}  // namespace inhand
