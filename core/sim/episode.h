// What a run keeps beside the world from one control tick to the next, shared by the run loop
// (app/workbench.cc) and the live viewer: the human's release policy (paper Fig. 5), the true
// rotations the trace reports, and the tick's trace record (core/trace/columns.h) filled from
// the ground truth, the sensor frame and the command.
#pragma once

#include "core/scenario/scenario.h"
#include "core/sim/world.h"
#include "core/trace/columns.h"

namespace inhand::sim {

// the human holding the object lets go at a set time, or `release_delay` after the controller
// first reports a stable grasp (ControlCommand::release_object), as the scenario says
class HumanRelease {
 public:
  explicit HumanRelease(const scenario::HumanSpec& human);
  // after the controller's command of the tick whose ground truth is `truth`
  void Update(const GroundTruth& truth, const ControlCommand& command, World* world);

 private:
  scenario::HumanSpec human_;
  double release_at_ = -1.0;  // < 0: not decided yet
};

// the object's true rotation since the current desired motion started (0 outside one; the
// trace's obj/true/rel_rot) and integrated since the start (obj/true/cum_rot: unwrapped)
class TrueRotation {
 public:
  explicit TrueRotation(const Eigen::Matrix3d& start);
  // the tick's true orientation and the controller's command of that tick
  void Update(const Eigen::Matrix3d& r, const ControlCommand& command);
  const Vec3& since_motion() const { return since_motion_; }
  const Vec3& cumulative() const { return cumulative_; }

 private:
  Eigen::Matrix3d previous_, motion_start_;
  Vec3 since_motion_ = Vec3::Zero(), cumulative_ = Vec3::Zero();
  bool was_active_ = false;
  int last_motion_id_ = 0;
};

// one control tick as the trace stores it
trace::TraceRecord Record(const GroundTruth& truth, const TrueRotation& rotation,
                          const SensorFrame& sensed, const ControlCommand& command);

}  // namespace inhand::sim
