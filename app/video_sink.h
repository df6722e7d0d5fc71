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
// pads coloured by role, finger labels, object and target frames, HUD lines
Overlay LiveOverlay(const mjModel* m, const mjData* d, const scenario::OutputSpec& out,
                    const std::array<FingerRole, kNumFingers>& roles, const sim::GroundTruth& truth,
                    const Pose* target, std::vector<std::string> hud);

// a finished run's trace, put back into a world row by row (joint angles and the true object
// pose; forces along each pad's normal, since the trace keeps magnitudes)
class TraceReplay {
 public:
  explicit TraceReplay(const TraceTable& trace);  // throws if a needed column is missing
  size_t rows() const { return trace_.rows(); }
  const std::vector<double>& time() const { return trace_.time(); }
  // the row at or before t
  size_t RowAt(double t) const;
  // sets the world's state to the row
  void Apply(size_t row, sim::World* world) const;
  // the overlay of the row (call after Apply)
  Overlay OverlayAt(size_t row, const sim::World& world, const scenario::OutputSpec& out) const;
  // "t = 1.23 s  phase task  S2" and the fingers' roles and primitives
  std::vector<std::string> Hud(size_t row) const;
  // the true object pose of the row
  Pose ObjectPose(size_t row) const;
  // phase * 100 + state * 2 + holding: its changes make storyboard tiles
  int StoryKey(size_t row) const;

 private:
  const TraceTable& trace_;
  trace::RecordReader reader_;
};

// storyboard caption of a moment: time, phase and regrasp state
std::string StoryCaption(double t, int phase, int state, bool holding);

// `inhand render RUN_DIR`: returns the exit code
int RenderRun(const RenderArgs& args);

}  // namespace inhand::app
