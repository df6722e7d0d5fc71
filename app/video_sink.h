// Video of a run: the live sink the run loop feeds (ground-truth contact forces, fingers
// coloured by role and labelled, target frame beside the actual one, HUD), rendered on its own
// thread from per-frame copies of the simulation state so that a run costs about
// max(simulate, render) instead of the sum; `inhand render`, which replays a finished run's
// trace through the same renderer without simulating again; and the storyboard, a contact
// sheet of the frames at every state or phase change (figures/storyboard.png).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/workbench.h"
#include "core/trace/columns.h"
#include "core/trace/trace_table.h"
#include "render/overlay.h"
#include "render/scene_renderer.h"

namespace inhand::app {

std::unique_ptr<FrameSink> MakeVideoSink(const sim::World& world, const scenario::Scenario& s,
                                         const std::string& out_dir);

// the renderer options of a scenario's outputs (size, camera, frame rate, free camera aim)
RenderOptions RenderOptionsOf(const scenario::Scenario& s);

// the overlay of a live state: the true contact forces on the object (GroundTruth::contacts),
// the command's desired normal forces (ghost arrows, shown if out.desired_forces), pads
// coloured by the command's roles, finger labels, object and target frames, HUD lines
Overlay LiveOverlay(const mjModel* m, const mjData* d, const scenario::OutputSpec& out,
                    const ControlCommand& command, const sim::GroundTruth& truth,
                    std::vector<std::string> hud);

// the HUD of a moment, live or replayed alike: "t = 1.23 s   task: turn [S2, A4 R Exploration]"
// (`status`: Controller::Describe() live, DescribeStatus from the trace's codes in a replay) and
// the fingers' roles and primitives, "T grip/comp   F expl/hybr ..."
std::vector<std::string> HudLines(double t, const std::string& status,
                                  const std::array<FingerRole, kNumFingers>& roles,
                                  const std::array<int, kNumFingers>& primitives);
std::vector<std::string> HudLines(double t, const std::string& status,
                                  const ControlCommand& command);

// what the storyboard takes a tile at when it changes: the phase, the regrasp state, the
// human's hold, and the drop (the metrics' `dropped`: MetricsAccumulator)
struct StoryMoment {
  int phase = 0, state = 0;
  bool holding = false, dropped = false;
  bool operator==(const StoryMoment&) const = default;
};

// the names of the scenario's tasks, in order (`task/motion_id` - 1 indexes them)
std::vector<std::string> TaskNames(const scenario::Scenario& s);

// a finished run's trace, put back into a world row by row (joint angles and the true object
// pose; forces along each pad's normal, since the trace keeps magnitudes)
class TraceReplay {
 public:
  // throws if a needed column is missing; `task_names` (TaskNames) name the running task in
  // the HUD
  explicit TraceReplay(const TraceTable& trace, std::vector<std::string> task_names = {});
  size_t rows() const { return trace_.rows(); }
  const std::vector<double>& time() const { return trace_.time(); }
  // the row at or before t
  size_t RowAt(double t) const;
  // sets the world's state to the row
  void Apply(size_t row, sim::World* world) const;
  // the overlay of the row (call after Apply)
  Overlay OverlayAt(size_t row, const sim::World& world, const scenario::OutputSpec& out) const;
  // the HUD of the row, as the live one (HudLines) from the trace's phase, fault, task, regrasp
  // state and action, roles and primitives
  std::vector<std::string> Hud(size_t row) const;
  // the true object pose of the row
  Pose ObjectPose(size_t row) const;
  // the row's storyboard moment: its changes make tiles
  StoryMoment Moment(size_t row) const;

 private:
  const TraceTable& trace_;
  trace::RecordReader reader_;
  std::vector<std::string> task_names_;
  size_t drop_row_;  // the first row the metrics call dropped; rows() if none
};

// storyboard caption of a moment at time t: time, phase, regrasp state, hand-over, drop
std::string StoryCaption(double t, const StoryMoment& m);

// `inhand render RUN_DIR`: returns the exit code
int RenderRun(const RenderArgs& args);

}  // namespace inhand::app
