// RegraspPlanner: the global finger-gait planner of paper §II.C, Fig. 4, as a finite state
// machine over the discrete grasp states S1..S5 with the actions A1..A13 by their paper names.
// Three grip fingers rotate the object a small step while the fourth explores back to its
// comfortable contact with a small force; then it grips again. Roles rotate R, M, F, T, and
// every change of finger roles passes through S1 (all four grip).
//
// One cycle (the paper's order; GaitPlan derives others from the commanded axis):
//            S1 -A4-> S2 -A2-> S2 -A3-> S1 -A7-> S3 -A5-> S3 -A6-> S1 -A10-> S4 -A8-> S4
//            -A9-> S1 -A13-> S5 -A11-> S5 -A12-> S1   (optionally A1, TFMR Rotate, in S1 first)
//
// inputs: RegraspEvents (abstract events computed from the SensorFrame by the task layer).
// outputs: the current state and action; the action says which finger explores, which fingers
// rotate the object and the FIstate of every finger. Pure logic: no sensing, no clock.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "core/task/task_description.h"

namespace inhand {

enum class ActionKind { kRotate, kGrip, kExplore };

struct RegraspAction {
  int id = 0;             // 1..13 (A1..A13)
  std::string_view name;  // "A4 R Exploration"
  ActionKind kind = ActionKind::kRotate;
  RegraspState entry = RegraspState::kS1, output = RegraspState::kS1;
  int explorer = -1;  // finger index exploring during / switched by the action; -1: none
  std::array<bool, kNumFingers> rotating{};  // fingers that move the object
  std::array<FIstate, kNumFingers> during{};
};

// the paper's action table, A1..A13 (index id - 1)
const std::array<RegraspAction, 13>& RegraspActions();
// the exploring finger of a state (S2: R, S3: M, S4: F, S5: T), -1 for S1
int ExplorerOf(RegraspState state);

struct RegraspEvents {
  bool explorer_settled = false;  // the explorer touches with its small force
  bool explorer_at_goal = false;  // ... and has slid back to its comfortable contact
  bool grip_settled = false;      // the re-gripping finger holds its planned force
  bool motion_done = false;       // the rotation step is finished
  bool timeout = false;           // the action ran past its time budget
};

struct RegraspConfig {
  int cycles = 1;             // full cycles of four periods (one per finger)
  bool rotate_in_s1 = false;  // A1 (TFMR Rotate) in S1 before each exploration
  // the exploring finger of each period, repeated (finger indices); the paper's R, M, F, T
  std::array<int, kNumFingers> order = {3, 2, 1, 0};
  int periods = 0;  // > 0: this many periods (explore, rotate, grip) instead of 4 x cycles
};

class RegraspPlanner {
 public:
  explicit RegraspPlanner(const RegraspConfig& config = {}) : config_(config) {}

  void Start();
  // advances on the current action's guard; true when the action changed (or the plan ended)
  bool Update(const RegraspEvents& e);

  bool done() const { return done_; }
  RegraspState state() const { return state_; }
  const RegraspAction& action() const { return RegraspActions()[plan_[step_] - 1]; }
  // the states visited so far, S1 first (Fig. 10's sequence)
  const std::vector<RegraspState>& visited() const { return visited_; }
  // the action ids of one full plan, in order
  const std::vector<int>& plan() const { return plan_; }

  // a link of `finger` (not its pad) touches the object: a fault of the grasp. The finger gets
  // an exploration period (it lets go, slides back to its comfortable contact while the others
  // rotate, grips again) right after the running period (in S1, the first state from which it
  // may explore), so it leaves the posture that made its link touch; the plan goes on after
  // it. Cutting the running period short instead (its rotation ended where it was) thrashed:
  // the cut rotations left the grasp mid-step and brief touches followed one another
  // (large_scale_cylinder_x_noisy seed 4: stuck in auto-replan). Nothing is added for the
  // running period's explorer (it is moving to its comfortable contact), for a finger whose
  // period is next anyway, or more than once per cycle (four periods) for one finger, so a
  // link that keeps touching cannot hold the plan up. true when a period was added.
  bool React(int finger);
  // the periods React added so far
  int reactions() const { return reactions_; }

 private:
  RegraspConfig config_;
  std::vector<int> plan_;
  std::vector<RegraspState> visited_;
  size_t step_ = 0;
  int reactions_ = 0;
  int periods_done_ = 0;  // grips done
  // per finger, the periods_done_ from which React may add a period again
  std::array<int, kNumFingers> next_reaction_{};
  RegraspState state_ = RegraspState::kS1;
  bool done_ = false;
};

}  // namespace inhand
