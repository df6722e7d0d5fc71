// The task layer's configuration, as plain structs the scenario reader fills: the grasp of the
// hand-over (paper Fig. 5), the tasks in order (TaskSpec) and the controller's own settings
// (ManipulationConfig). No logic here but each task's default timeout.
#pragma once

#include <array>
#include <set>
#include <string>
#include <variant>
#include <vector>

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
  // the position feedback holds the object from the release request on (at the pose the grasp
  // took it), not only after release_wait: a heavy object the human lets go of is not left to
  // the force loops alone, which keep the planned, balanced forces and let it fall meanwhile
  bool hold_from_request = false;
  bool has_posture = false;
  JointVector posture = JointVector::Zero();  // IK null-space posture during the approach
};

// the task kinds (TaskSpec::task)
struct HoldTask {
  double duration = 1.0;  // [s]
};

// the object-centred composite action: a desired object motion, carried out by a set of
// manipulating fingers, then a settling hold
struct ManipulateTask {
  std::vector<MotionWaypoint> motion;
  Interpolation interpolation = Interpolation::kMinimumJerk;
  std::set<Finger> fingers = {Finger::kThumb, Finger::kFore, Finger::kMiddle, Finger::kRing};
  double settle = 0.5;  // hold after the motion [s]
};

// the finger gait (regrasp FSM): fixed steps (step_rotation per rotation action, 4 x cycles of
// them) or, with `rotate`, the command in the user's terms; the gait (GaitPlan) is derived from
// either
struct RegraspTask {
  RegraspConfig regrasp;
  Vec3 step_rotation = Vec3(0.17, 0, 0);  // object rotation per rotate action, palm axes [rad]
  double step_duration = 1.0;             // [s]
  bool rotate = false;
  RotationCommand command;
  double action_timeout = 3.0;  // a guard gives up waiting after this [s]
  double final_hold = 0.5;      // in S1 after the last action, before the next task [s]
};

// a structural task (CTask) runs as it is
struct TaskSpec {
  std::string name;
  // the task running longer than this is a fault [s]; < 0: its nominal time (DefaultTimeout,
  // for a rotate task once its gait is planned)
  double timeout = -1.0;
  std::variant<HoldTask, ManipulateTask, RegraspTask, CTask> task;
};

// a std::visit visitor made of lambdas, one per kind
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// the deduction guide C++20 makes implicit for aggregates; clang 14 (Debian 12's, the fuzz
// preset's compiler) does not implement that yet
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

struct ManipulationConfig {
  LocalControllerConfig local;
  ConvergenceConfig convergence;
  GraspConfig grasp;
  double explore_force = 0.1;  // exploration finger's contact force [N]
  double explore_ramp = 0.0;   // grip -> exploration force ramp (FingerHybridControl) [s]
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

}  // namespace inhand
