// The one interface the simulation loop sees of any controller: a SensorFrame in, a
// ControlCommand out, once per control tick. It sits with the vocabulary it speaks (core/common)
// so that every layer may name it; the implementations live in core/task (JointGrasp,
// ManipulationController) and are built from the scenario's `controller:` block
// (core/scenario/controller_yaml.h).
#pragma once

#include <string>

#include "core/common/types.h"

namespace inhand {

class Controller {
 public:
  virtual ~Controller() = default;
  // called once with the first frame, before the first Step
  virtual void Reset(const SensorFrame& first) {}
  // inputs: sensed joint angles, tactile readings, vision estimate. output: joint targets and
  // the controller's own status for the trace. @pre frame.t is non-decreasing
  virtual ControlCommand Step(const SensorFrame& frame) = 0;
  // true once the controller has finished every task it was given (the run may stop early)
  virtual bool Done() const { return false; }
  // short human-readable state for logs and the video HUD
  virtual std::string Describe() const { return {}; }
};

}  // namespace inhand
