// ManipulationController: the task layer on top of the local manipulation controller. It runs
// the human-robot statechart of paper Fig. 5 and then the scenario's tasks:
//
//   approach (finger position control to a pre-point, then towards the set contact point)
//   -> contact (each finger switches to composite control on its first touch)
//   -> grasp (all in composite control) -> stable grasp: release requested
//   -> hold the object at the set pose -> tasks, in order -> end (holding)
//
// Tasks: hold, manipulate (the object-centred composite action: a desired object motion with a
// set of manipulating fingers), regrasp (the finger-gait FSM of Fig. 4, large-scale rotation by
// repeated small steps) and ctask (a structural task: PTask sequences per finger + motion).
// Auto-replan: a grip finger that loses contact unexpectedly (tactile) re-approaches its last
// contact and grips again while the others hold; motion and FSM wait for it.
// Decisions come from SensorFrame events (contact, force settled, goal reached, motion done).
// Every phase has a timeout: grasp, release, each task and each auto-replan episode; one that
// runs out is a fault (ControlCommand::fault): the controller stops there, holds, and reports
// Done, so a run that cannot go on ends and says why instead of waiting. A regrasp action's
// timeout is the FSM's guard (paper Fig. 4): the action ends and the gait goes on (an explorer
// that never settled is no reason to stop; the task's timeout bounds the whole gait).
//
// inputs: SensorFrame. outputs: ControlCommand (q_desired, roles, primitives, desired forces,
// phase, FSM state, desired motion, target pose). Sees the HandModel and the frame only.
// motion_active stays set for a whole manipulate task (settling included) and a whole regrasp
// task; the desired rotation of a regrasp task is cumulative since its start.
#pragma once

#include <array>
#include <memory>
#include <set>
#include <vector>

#include "core/common/controller.h"
#include "core/control/local_controller.h"
#include "core/task/gait_plan.h"
#include "core/task/primitives.h"
#include "core/task/regrasp_planner.h"
#include "core/task/task_description.h"

namespace inhand {

struct GraspConfig {
  std::array<Vec3, kNumFingers> points{};  // set fingertip-centre contact points, palm frame
  double standoff = 0.02;     // pre-point distance outwards from the points' centroid [m]
  double overshoot = 0.015;   // approach aims this far beyond the set point [m]
  double stable_time = 0.3;   // forces within tolerance this long: stable grasp [s]
  double release_wait = 0.4;  // after requesting release, before holding [s]
  double timeout = 4.0;       // approach + grasp: no stable grasp after this is a fault [s]
  // release: from the request, the grip must still hold (two or more grip contacts) after
  // release_wait; not so within this long is a fault [s]
  double release_timeout = 2.0;
  bool has_posture = false;
  JointVector posture = JointVector::Zero();  // IK null-space posture during the approach
};

struct TaskSpec {
  enum class Kind { kHold, kManipulate, kRegrasp, kCTask };
  Kind kind = Kind::kHold;
  std::string name;
  double duration = 1.0;  // hold [s]
  // the task running longer than this is a fault [s]; < 0: its nominal time (DefaultTimeout,
  // for a rotate task once its gait is planned)
  double timeout = -1.0;
  // manipulate
  std::vector<MotionWaypoint> motion;
  Interpolation interpolation = Interpolation::kMinimumJerk;
  std::set<Finger> fingers = {Finger::kThumb, Finger::kFore, Finger::kMiddle, Finger::kRing};
  double settle = 0.5;  // hold after the motion [s]
  // regrasp: fixed steps (step_rotation per rotation action, 4 x cycles of them) or, with
  // `rotate`, the command in the user's terms; the gait (GaitPlan) is derived from either
  RegraspConfig regrasp;
  Vec3 step_rotation = Vec3(0.17, 0, 0);  // object rotation per rotate action, palm axes [rad]
  double step_duration = 1.0;             // [s]
  bool rotate = false;
  RotationCommand command;
  double action_timeout = 3.0;  // a guard gives up waiting after this [s]
  double final_hold = 0.5;      // in S1 after the last action, before the next task [s]
  // ctask
  CTask ctask;
};

struct ManipulationConfig {
  LocalControllerConfig local;
  ConvergenceConfig convergence;
  GraspConfig grasp;
  double pose_filter_time = 0.03;  // vision low-pass time constant [s]
  double explore_force = 0.1;      // exploration finger's contact force [N]
  double explore_ramp = 0.0;       // grip -> exploration force ramp (FingerHybridControl) [s]
  bool auto_replan = true;
  double replan_delay = 0.06;  // contact lost this long: replan [s]
  // a re-approach that has not touched after this long starts again from the latest pose
  // estimate, reaching one overshoot further each time [s]
  double replan_retry = 0.5;
  GaitLimits gait;  // how the finger gait is derived from a commanded rotation
  // an auto-replan episode (some finger re-approaching, the task waiting) longer than this is
  // a fault [s]
  double replan_timeout = 3.0;
  std::vector<TaskSpec> tasks;
};

// the nominal time of a task plus a margin: hold and manipulate from their durations, a regrasp
// task from its per-action budgets (over `periods` explorer periods where the gait is planned,
// else 4 per cycle; at `step_duration`, else the task's), a ctask from its motion and PTasks
double DefaultTimeout(const TaskSpec& task, int periods = -1, double step_duration = -1.0);

class ManipulationController final : public Controller {
 public:
  // keeps its own copy of the model
  ManipulationController(const HandModel& model, const ManipulationConfig& config);

  void Reset(const SensorFrame& first) override;
  ControlCommand Step(const SensorFrame& frame) override;
  bool Done() const override { return phase_ == TaskPhase::kEnd; }
  std::string Describe() const override;

  TaskPhase phase() const { return phase_; }
  TaskFault fault() const { return fault_; }
  RegraspState regrasp_state() const {
    return regrasp_active_ ? regrasp_.state() : RegraspState::kNone;
  }
  const RegraspPlanner& regrasp() const { return regrasp_; }
  const Pose& filtered_pose() const { return pose_; }
  // the gait of the running (or last) regrasp task
  const GaitPlan& gait() const { return gait_; }

 private:
  void UpdatePose(const SensorFrame& frame);
  FingerView View(const SensorFrame& frame, Finger f) const;
  void StepGrasp(const SensorFrame& frame);
  void StartTask(const SensorFrame& frame);
  void StepTask(const SensorFrame& frame);
  // the gait a regrasp task asks for, planned from the set (neutral) grasp
  GaitPlan PlanTaskGait(const TaskSpec& s) const;
  void StartRegraspAction(const SensorFrame& frame);
  // rotate tasks: the next rotation steps shortened by what the last period waited
  void AdaptStepDuration(const SensorFrame& frame);
  void StepRegrasp(const SensorFrame& frame);
  void StartPTask(const SensorFrame& frame, Finger f);
  void StepCTask(const SensorFrame& frame);
  bool PTaskDone(const SensorFrame& frame, Finger f) const;
  void CheckLostContacts(const SensorFrame& frame);
  // re-approach finger f's last contact, moved with the object since it was lost
  void StartReapproach(const SensorFrame& frame, Finger f);
  std::unique_ptr<FingerPrimitive> Grip(bool manipulating) const;
  // grip fingers in `fingers` follow the object motion (or hold the set pose); others do not
  void SetManipulating(const std::array<bool, kNumFingers>& fingers);
  void FinishMotion();
  void NextTask(const SensorFrame& frame);
  // a phase ran past its timeout: stop and hold
  void Fault(TaskFault fault);
  // the timeouts of the current phase, task and replan episode
  void CheckTimeouts(const SensorFrame& frame);

  LocalManipulationController local_;
  ManipulationConfig config_;
  const HandModel* model_;  // local_'s copy

  TaskPhase phase_ = TaskPhase::kIdle;
  double phase_t_ = 0.0, task_t_ = 0.0, action_t_ = 0.0, stable_since_ = -1.0, settle_since_ = -1.0;
  size_t task_index_ = 0;
  std::array<std::unique_ptr<FingerPrimitive>, kNumFingers> primitive_;
  std::array<bool, kNumFingers> pre_approach_{};  // still moving to the pre-point
  std::array<bool, kNumFingers> replanning_{};
  std::array<double, kNumFingers> lost_since_{};
  std::array<Vec3, kNumFingers> nominal_tip_{}, last_contact_tip_{};
  // the object position estimate when each finger last touched, the re-approach start, tries
  std::array<Vec3, kNumFingers> last_contact_object_{};
  std::array<bool, kNumFingers> last_contact_has_pose_{};
  std::array<double, kNumFingers> replan_t_{};
  std::array<int, kNumFingers> replan_tries_{};
  std::unique_ptr<ObjectCompositeManipulation> object_;
  Pose reference_ = Pose::Identity();  // the set pose the object is held at
  Vec3 motion_base_rotation_ = Vec3::Zero(), motion_base_translation_ = Vec3::Zero();
  int motion_id_ = 0;  // counts task starts (ControlCommand::motion_id)
  TaskFault fault_ = TaskFault::kNone;
  double task_timeout_ = 0.0;   // the current task's
  double replan_since_ = -1.0;  // the current auto-replan episode's start
  // vision
  Pose pose_ = Pose::Identity();
  bool has_pose_ = false;
  double pose_stamp_ = -1.0;
  // regrasp
  RegraspPlanner regrasp_;
  bool regrasp_active_ = false;
  GaitPlan gait_;
  // the set contacts the approach aims at: the configured ones turned to the comfortable
  // contacts of the first gait task, and that turn per finger (the grasp's own offset)
  std::array<Vec3, kNumFingers> grasp_points_{};
  GaitPlan grasp_gait_;
  std::array<Vec3, kNumFingers> comfortable_{};  // palm frame, this gait task
  double step_duration_ = 1.0;
  ConvergenceConfig convergence_;  // the running task's (a rotate task's guards dwell shorter)
  double period_start_ = 0.0, overhead_ = -1.0;  // [s]; overhead < 0: none measured yet
  // ctask
  std::array<size_t, kNumFingers> ptask_index_{};
  std::array<double, kNumFingers> ptask_t_{};
  // last tick
  LocalOutput last_;
  bool reset_ = false;
};

}  // namespace inhand
