// The scenario's `controller:` block: `type` picks the implementation, whose config struct (in
// the controller library, which knows no YAML) holds every other key. The block is read and
// checked with the rest of the scenario (VisitController, one visitor per config struct in
// controller_yaml.cc); BuildController only makes the controller from the checked structs.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/common/controller.h"
#include "core/model/hand_model.h"
#include "core/scenario/reader.h"
#include "core/task/joint_grasp.h"
#include "core/task/manipulation_controller.h"

namespace inhand::scenario {

class Archive;

struct ControllerSpec {
  std::string type;  // joint_grasp or manipulation; empty: the scenario has no controller
  // why there is no type (a scenario without a controller loads, e.g. for a physics test, but
  // cannot run): thrown by BuildController
  std::optional<ScenarioError> missing;
  JointGraspConfig joint_grasp;
  ManipulationConfig manipulation;
};

// reads (checks) or writes the block; see core/scenario/archive.h
void VisitController(Archive& a, ControllerSpec* spec);

// throws ScenarioError when the scenario has no controller
std::unique_ptr<Controller> BuildController(const ControllerSpec& spec, const HandModel& model);
// reads `block` (a controller mapping) and builds it; throws ScenarioError for an unknown type or
// any bad key below it
std::unique_ptr<Controller> BuildController(const Reader& block, const HandModel& model);

}  // namespace inhand::scenario
