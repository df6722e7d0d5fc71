// One run of a scenario, end to end: build the world and the controller, step them together,
// stream the trace, and finalise the run folder (resolved scenario, scene, trace, metrics,
// manifest; video and figures through the hooks). A failed run exits non-zero, keeps its trace
// as trace.partial.csv and a manifest that says "failed" and why; nothing looks complete.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "core/sim/world.h"
#include "core/task/controller.h"

namespace inhand::app {

// what a video sink sees each frame (rendering lives outside core)
struct FrameContext {
  const sim::World& world;
  const sim::GroundTruth& truth;
  const SensorFrame& sensed;
  const ControlCommand& command;
  std::string hud;
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void OnFrame(const FrameContext& frame) = 0;
  // flush and close; returns the files written
  virtual std::vector<std::string> Close() = 0;
};

struct RunOptions {
  std::string out_dir;
  bool progress = false;  // progress bar on stderr
  bool figures = true;    // write figures (as the scenario says) at the end
  // builds the video sink for a world; null: no video
  std::function<std::unique_ptr<FrameSink>(const sim::World&, const scenario::Scenario&,
                                           const std::string& out_dir)>
      make_video;
  // writes figures from the finished trace; returns the files written
  std::function<std::vector<std::string>(const std::string& trace, const std::string& out_dir)>
      make_figures;
};

struct RunResult {
  bool ok = false;
  std::string error;
  std::string out_dir;
  double wall_seconds = 0;
  double simulated_seconds = 0;
  size_t steps = 0;
  std::vector<std::pair<std::string, double>> metrics;
  std::string state_sequence;
};

// loads nothing: the scenario is given. Never throws for run-time failures (they are in
// RunResult); throws for an unusable output folder.
RunResult Run(const scenario::Scenario& s, const RunOptions& options);

// the scenario's controller, as BuildController makes it (also validates the block)
std::unique_ptr<Controller> MakeController(const scenario::Scenario& s);

// metrics.json text for a metrics list and state sequence
std::string MetricsJson(const std::vector<std::pair<std::string, double>>& metrics,
                        const std::string& state_sequence);

// git revision of the source tree this binary was built from ("unknown" if none)
std::string GitRevision();

}  // namespace inhand::app
