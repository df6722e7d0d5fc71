// ManipulationController: the task layer on top of the local manipulation controller. It runs
// the human-robot statechart of paper Fig. 5 and then the scenario's tasks:
//
//   approach (finger position control to a pre-point, then towards the set contact point)
//   -> contact (each finger switches to composite control on its first touch)
//   -> grasp (all in composite control) -> stable grasp: release requested
//   -> hold the object at the set pose -> tasks, in order -> end (holding)
//
// It is made of the paper's parts, which share a TaskContext (one FingerState per finger, the
// object motion, the pose estimate):
//   HandoverStatechart  Fig. 5 up to the moment the object is the hand's (core/task/handover.h)
//   TaskSequencer       the tasks in order, their timeouts (core/task/task_sequencer.h): hold,
//                       manipulate (the object-centred composite action), regrasp (GaitExecutor:
//                       the finger-gait FSM of Fig. 4, A1..A13 compiled into CTasks) and ctask
//                       (CTaskRunner: PTask sequences per finger + motion)
//   AutoReplan          a grip finger that loses contact unexpectedly (tactile) re-approaches
//                       its last contact and grips again while the others hold; motion and FSM
//                       wait for it (core/task/auto_replan.h)
// and turns the fingers' primitives into the local controller's laws and the ControlCommand.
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

#include <string>

#include "core/common/controller.h"
#include "core/control/local_controller.h"
#include "core/task/handover.h"
#include "core/task/manipulation_config.h"
#include "core/task/task_context.h"
#include "core/task/task_sequencer.h"

namespace inhand {

class ManipulationController final : public Controller {
 public:
  // keeps its own copy of the model
  ManipulationController(const HandModel& model, const ManipulationConfig& config);

  void Reset(const SensorFrame& first) override;
  ControlCommand Step(const SensorFrame& frame) override;
  bool Done() const override { return phase() == TaskPhase::kEnd; }
  std::string Describe() const override;

  TaskPhase phase() const { return handed_over_ ? sequencer_.phase() : handover_.phase(); }
  TaskFault fault() const {
    return handover_.fault() != TaskFault::kNone ? handover_.fault() : sequencer_.fault();
  }
  RegraspState regrasp_state() const { return sequencer_.regrasp_state(); }
  const Pose& filtered_pose() const { return ctx_.pose; }

 private:
  FingerView View(const SensorFrame& frame, Finger f) const;
  // the fingers' laws, the local controller's tick and what the command reports
  ControlCommand Command(const SensorFrame& frame);

  LocalManipulationController local_;
  ManipulationConfig config_;
  TaskContext ctx_;
  HandoverStatechart handover_;
  TaskSequencer sequencer_;
  bool handed_over_ = false;
  bool reset_ = false;
};

}  // namespace inhand
