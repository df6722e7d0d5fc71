// Codes the task layer reports in ControlCommand and the trace (core/trace/COLUMNS.md):
// task_phase (the human-robot statechart of paper Fig. 5), task_state (the regrasp FSM of
// Fig. 4) and finger[i].primitive (the DMPL primitive driving each finger).
//
// The simulation's human lets go of the object once the controller reports
// kPhaseReleaseRequested (ControlCommand.release_object is set from then on as well); every
// later phase implies the object is the hand's. The phases only move forward, except that an
// auto-replan (kPhaseReplan) returns to the phase it interrupted.
#pragma once

#include <string_view>

namespace inhand {

// human-robot statechart (Fig. 5)
inline constexpr int kPhaseIdle = 0;              // nothing commanded yet
inline constexpr int kPhaseApproach = 1;          // fingers approach set points, position control
inline constexpr int kPhaseContact = 2;           // some fingers touch: those run composite control
inline constexpr int kPhaseGrasp = 3;             // all in composite control, waiting for stability
inline constexpr int kPhaseReleaseRequested = 4;  // stable grasp: the human may release
inline constexpr int kPhaseHold = 5;              // the hand holds the object at the set pose
inline constexpr int kPhaseTask = 6;              // a task runs (manipulation, regrasp, CTask)
inline constexpr int kPhaseEnd = 7;               // every task done; holding
inline constexpr int kPhaseReplan = 8;            // a grip finger lost contact: re-approach

// regrasp FSM states (Fig. 4); 0 outside the regrasp planner
inline constexpr int kStateNone = 0;
inline constexpr int kStateS1 = 1;  // all grip fingers
inline constexpr int kStateS2 = 2;  // TFM grip, R explores
inline constexpr int kStateS3 = 3;  // TFR grip, M explores
inline constexpr int kStateS4 = 4;  // TMR grip, F explores
inline constexpr int kStateS5 = 5;  // FMR grip, T explores

// faults: a phase that ran past its timeout (ControlCommand::fault, trace column task/fault).
// The controller stops there and holds (kPhaseEnd); the run's outcome is `stuck` (or
// `never_released` for a grasp that never became stable).
inline constexpr int kFaultNone = 0;
inline constexpr int kFaultGrasp = 1;    // approach + grasp: no stable grasp in time
inline constexpr int kFaultRelease = 2;  // release: the grip did not survive the hand-over
inline constexpr int kFaultTask = 3;     // a task ran past its timeout
inline constexpr int kFaultReplan = 4;   // an auto-replan episode ran past its timeout
// "none", "grasp timeout", ...; "?" for anything else
std::string_view FaultName(int fault);

// DMPL primitive codes (paper §III.A)
inline constexpr int kPrimitiveNone = 0;       // hold the last joint targets
inline constexpr int kPrimitivePosition = 1;   // finger position control (free motion)
inline constexpr int kPrimitiveComposite = 2;  // finger composite control (contact, force)
inline constexpr int kPrimitiveHybrid = 3;     // finger hybrid control (exploring)

std::string_view PhaseName(int phase);
// "none", "position", "composite", "hybrid"; false for anything else
std::string_view PrimitiveName(int primitive);
bool PrimitiveFromName(std::string_view name, int* out);

}  // namespace inhand
