// Video of a run: the live sink the run loop feeds (ground-truth contact forces, fingers
// coloured by role, target frame beside the actual one, HUD), and `inhand render`, which
// replays a finished run's trace through the same renderer without simulating again.
#pragma once

#include <memory>

#include "app/commands.h"
#include "app/workbench.h"

namespace inhand::app {

std::unique_ptr<FrameSink> MakeVideoSink(const sim::World& world, const scenario::Scenario& s,
                                         const std::string& out_dir);

// `inhand render RUN_DIR`: returns the exit code
int RenderRun(const RenderArgs& args);

}  // namespace inhand::app
