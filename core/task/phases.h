// The task layer's vocabularies, as typed enums: TaskPhase (the human-robot statechart of paper
// Fig. 5), RegraspState (the regrasp FSM's S1..S5, Fig. 4) and TaskFault (the timeout that
// stopped the controller). The primitive vocabulary (PrimitiveKind) is one level down, in
// core/common/types.h, because the local controller's laws are the same four.
//
// ControlCommand and the trace carry them as their numeric codes (Code(): PlotJuggler plots
// numbers; core/trace/COLUMNS.md lists them); ToString gives each code's name, and the
// *Name(int) functions name a code read back from a trace ("?" for one outside the vocabulary).
//
// The simulation's human lets go of the object once the controller reports
// TaskPhase::kReleaseRequested (ControlCommand.release_object is set from then on as well);
// every later phase implies the object is the hand's. The phases only move forward, except that
// an auto-replan (kReplan) returns to the phase it interrupted.
#pragma once

#include <string>
#include <string_view>

#include "core/common/types.h"

namespace inhand {

// human-robot statechart (Fig. 5)
enum class TaskPhase : int {
  kIdle = 0,              // nothing commanded yet
  kApproach = 1,          // fingers approach set points, position control
  kContact = 2,           // some fingers touch: those run composite control
  kGrasp = 3,             // all in composite control, waiting for stability
  kReleaseRequested = 4,  // stable grasp: the human may release
  kHold = 5,              // the hand holds the object at the set pose
  kTask = 6,              // a task runs (manipulation, regrasp, CTask)
  kEnd = 7,               // every task done; holding
  kReplan = 8,            // a grip finger lost contact: re-approach
};

// regrasp FSM states (Fig. 4); kNone outside the regrasp planner
enum class RegraspState : int {
  kNone = 0,
  kS1 = 1,  // all grip fingers
  kS2 = 2,  // TFM grip, R explores
  kS3 = 3,  // TFR grip, M explores
  kS4 = 4,  // TMR grip, F explores
  kS5 = 5,  // FMR grip, T explores
};

// faults: a phase that ran past its timeout (ControlCommand::fault, trace column task/fault).
// The controller stops there and holds (TaskPhase::kEnd); the run's outcome is `stuck` (or
// `never_released` for a grasp that never became stable).
enum class TaskFault : int {
  kNone = 0,
  kGrasp = 1,    // approach + grasp: no stable grasp in time
  kRelease = 2,  // release: the grip did not survive the hand-over
  kTask = 3,     // a task ran past its timeout
  kReplan = 4,   // an auto-replan episode ran past its timeout
};

// "idle", "approach", ..., "replan"
std::string_view ToString(TaskPhase p);
// "none", "S1", ..., "S5"
std::string_view ToString(RegraspState s);
// "none", "grasp timeout", "release timeout", "task timeout", "auto-replan timeout"
std::string_view ToString(TaskFault f);

// the name of a code read from a trace; "?" for anything else
std::string_view PhaseName(int code);
std::string_view StateName(int code);
std::string_view FaultName(int code);
// a regrasp action code (ControlCommand::task_action): "none", "A1 TFMR Rotate", ...,
// "A13 T Exploration"; "?" for anything else
std::string_view ActionName(int code);

// what the controller does, as the HUD shows it, from the codes the command (and the trace)
// carries: "task: turn [S2, A4 R Exploration]", "end (task timeout)". `task`: the running
// task's name ("" for none); `state` and `action`: 0 outside a regrasp task
std::string DescribeStatus(int phase, int fault, std::string_view task, int state, int action);

}  // namespace inhand
