// One run of a scenario, end to end: build the world and the controller, step them together,
// stream the trace, and finalise the run folder (resolved scenario, scene, trace, metrics,
// manifest; video and figures through the hooks). The folder's life is app/run_folder.h: it is
// locked for the run, its manifest says "running" from the start and is rewritten at the end:
// "complete"; "failed" and why (the trace kept as trace.partial.csv, no metrics.json); or
// "interrupted" (a stop request between two control ticks: the trace's complete rows and a
// playable video.partial.mp4 are kept). Nothing that did not finish looks complete.
#pragma once

#include <csignal>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/controller.h"
#include "core/scenario/scenario.h"
#include "core/sim/world.h"
#include "core/trace/metrics.h"

namespace inhand::app {

// what a video sink sees each frame (rendering lives outside core)
struct FrameContext {
  const sim::World& world;
  const sim::GroundTruth& truth;
  const SensorFrame& sensed;
  const ControlCommand& command;
  std::string hud;       // what the controller says it does (Controller::Describe)
  bool dropped = false;  // the metrics call the object dropped (MetricsAccumulator::dropped)
};

// the run's video and its storyboard in its folder (x.partial.* when the run did not finish)
inline constexpr char kVideoFile[] = "video.mp4";
inline constexpr char kStoryboardFile[] = "figures/storyboard.png";

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void OnFrame(const FrameContext& frame) = 0;
  // flush and close; returns the files written
  virtual std::vector<std::string> Close() = 0;
};

struct RunOptions {
  std::string out_dir;
  bool replace_existing = false;  // a folder holding a previous run: replace it (--force)
  // non-zero (a signal number) asks the run to stop after the current control tick
  const volatile std::sig_atomic_t* stop = nullptr;
  std::string command_line;            // for the manifest
  std::vector<std::string> overrides;  // the --set overrides, for the manifest
  bool progress = false;               // progress bar on stderr
  bool figures = true;                 // write figures (as the scenario says) at the end
  // builds the video sink for a world; null: no video
  std::function<std::unique_ptr<FrameSink>(const sim::World&, const scenario::Scenario&,
                                           const std::string& out_dir)>
      make_video;
  // writes figures from the finished trace; returns the files written
  std::function<std::vector<std::string>(const std::string& trace, const std::string& out_dir)>
      make_figures;
};

struct RunResult {
  bool ok = false;     // the run completed (its outcome may still be a failure, see `outcome`)
  std::string status;  // "complete", "failed" or "interrupted" (as the manifest says)
  int signal = 0;      // the stop request's signal number, when interrupted
  std::string error;
  std::string out_dir;
  double wall_seconds = 0;
  double simulated_seconds = 0;
  size_t steps = 0;
  MetricList metrics;
  Outcome outcome;  // ok, dropped, stuck, never_released (ground truth and controller faults)
  std::string state_sequence;
};

// loads nothing: the scenario is given. Never throws for run-time failures (they are in
// RunResult, a full disk included); throws RunFolderRefused for a folder it may not use (in
// use, or holding a previous run without replace_existing) and IoError when not even the first
// manifest can be written.
RunResult Run(const scenario::Scenario& s, const RunOptions& options);

// the manifest's fields that describe the build: versions, compiler, git revision
std::string CompilerName();  // e.g. "GCC 12.2.0"
std::string EigenVersion();  // e.g. "3.4.0"

// the scene of a world with a keyframe "initial" holding its current state (the run's initial
// posture: joints, servo targets, object pose), so mujoco-simulate can load it
std::string SceneWithInitialKeyframe(const std::string& xml, const sim::World& world);

// the scenario's controller, as BuildController makes it (also validates the block)
std::unique_ptr<Controller> MakeController(const scenario::Scenario& s);

// metrics.json text for a metrics list and state sequence
std::string MetricsJson(const MetricList& metrics, const std::string& state_sequence);

// git revision of the source tree this binary was built from ("unknown" if none)
std::string GitRevision();

}  // namespace inhand::app
