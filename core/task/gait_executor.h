// GaitExecutor: runs a regrasp task, the finger gait of paper §II.C / Fig. 4, on the CTask
// machinery (§III.B: "it is very convenient and intuitive to code the FSM described in Fig 4"
// in the structural task description). The RegraspPlanner decides which action comes next;
// each action A1..A13 is compiled into a CTask (CompileAction) that the CTaskRunner starts like
// a hand-written one, and the action's guard is computed from its PTasks' transition events:
//
//   exploration  the explorer switches to hybrid control with the small exploration force where
//                it touches (transition: force settled); the others grip
//   rotation     the others rotate the object one step (the CTask's motion, min-jerk) while the
//                explorer slides back to its comfortable contact (transition: reached)
//   grip         the explorer grips again with the planned force (transition: force settled)
//
// An action that runs past its budget ends anyway (the FSM's timeout guard). A rotate task also
// lets the others rotate once the explorer has let go (FingerPrimitive::Released), and shortens
// its next rotation steps by what the last period waited, so that the mean rate is the commanded
// one. After the last action the hand holds in S1 for the task's final_hold.
#pragma once

#include "core/task/ctask_runner.h"
#include "core/task/gait_plan.h"
#include "core/task/regrasp_planner.h"
#include "core/task/task_context.h"

namespace inhand {

// the gait a regrasp task asks for, planned from the set (neutral) grasp
GaitPlan PlanTaskGait(const HandModel& model, const ManipulationConfig& config,
                      const RegraspTask& s);

// action `a` as a CTask: the explorer's PTask starts exploring `here` (where it is), slides back
// to `comfortable` or grips again; the other fingers grip, manipulating where they hold the
// object (every grip finger but during a rotation those that rotate it); a rotation's motion is
// `step`. Valid (Validate) from the FIstates of the action's entry state.
CTask CompileAction(const RegraspAction& a, const Vec3& here, const Vec3& comfortable,
                    double explore_force, const MotionWaypoint& step);

// A re-grip that has stopped rising: the finger's sensed force, low-passed with `filter`, has
// not risen by more than `band` above its highest value for `stall` while the finger touches
// with at least `min_force`. A finger that cannot press with its planned force (its force
// offset at the composite law's bound) holds as firmly as it will then.
class GripStall {
 public:
  GripStall(double stall, double min_force, double band, double filter)
      : stall_(stall), min_force_(min_force), band_(band), filter_(filter) {}
  void Start(double t);
  // true once stalled; @pre t >= the last call's
  bool Update(double t, const TactileReading& tactile);

 private:
  double stall_, min_force_, band_, filter_;
  double force_ = 0.0, peak_ = 0.0, rose_t_ = 0.0, last_t_ = 0.0;
};

class GaitExecutor {
 public:
  // plans the gait and starts the first action. `grasp_gait`: the gait the grasp was taken for
  // (its offsets are turned back from the contacts the hand holds at)
  void Start(TaskContext* ctx, const RegraspTask& s, const GaitPlan& grasp_gait,
             const SensorFrame& frame);
  // true once the last action is done and the hand has held in S1 for final_hold
  bool Step(TaskContext* ctx, const SensorFrame& frame);

  const GaitPlan& gait() const { return gait_; }
  const RegraspPlanner& planner() const { return regrasp_; }
  // the explorer periods of the plan (0: four per cycle) and the first rotation step's duration
  int periods() const { return periods_; }
  double step_duration() const { return step_duration_; }

 private:
  void StartAction(TaskContext* ctx, const SensorFrame& frame);
  // rotate tasks: the next rotation steps shortened by what the last period waited
  void AdaptStepDuration(const TaskContext& ctx, double t);
  // a finger whose link skin has sensed the object for link_fault_time is a fault: the planner
  // gives it an exploration period after the running one (RegraspPlanner::React)
  void ReactToLinkContacts(TaskContext* ctx, const SensorFrame& frame);

  const RegraspTask* spec_ = nullptr;
  GaitPlan gait_;
  RegraspPlanner regrasp_;
  int periods_ = 0;
  CTask action_;  // the running action, compiled
  CTaskRunner runner_;
  std::array<Vec3, kNumFingers> comfortable_{};  // palm frame, this gait task
  double step_duration_ = 1.0;
  double action_t_ = 0.0, period_start_ = 0.0, overhead_ = -1.0;  // [s]; overhead < 0: none yet
  // since when each finger's link skin senses the object, and whether that was reacted to
  std::array<double, kNumFingers> link_since_{};
  std::array<bool, kNumFingers> link_fault_{};
  // a rotate task's re-grip (GaitLimits::grip_stall_time)
  GripStall grip_stall_{0.0, 0.0, 0.0, 0.0};
};

}  // namespace inhand
