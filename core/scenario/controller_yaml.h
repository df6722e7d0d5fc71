// Builds the controller a scenario's `controller:` block describes. `type` picks the
// implementation; every other key is validated by that implementation's reader.
#pragma once

#include <memory>

#include "core/common/controller.h"
#include "core/model/hand_model.h"
#include "core/scenario/reader.h"

namespace inhand::scenario {

// throws ScenarioError for an unknown type or any bad key below it
std::unique_ptr<Controller> BuildController(const Reader& block, const HandModel& model);

}  // namespace inhand::scenario
