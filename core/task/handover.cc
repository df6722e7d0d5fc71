#include "core/task/handover.h"

#include <algorithm>

namespace inhand {
namespace {

// a finger that has not reached its pre-point after this long approaches from where it is [s]
constexpr double kMaxPreApproachTime = 1.0;

}  // namespace

void HandoverStatechart::Reset(TaskContext* ctx, const GaitPlan& gait, const SensorFrame& first) {
  const GraspConfig& grasp = ctx->config->grasp;
  phase_ = TaskPhase::kApproach;
  fault_ = TaskFault::kNone;
  phase_t_ = first.t;
  stable_since_ = -1.0;
  // the grasp is taken at the comfortable contacts of the first gait task, if there is one
  points_ = grasp.points;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : grasp.points) centroid += p / kNumFingers;
  if (gait.valid)
    for (int i = 0; i < kNumFingers; ++i)
      points_[i] = RotateAbout(grasp.points[i], centroid, gait.axis, gait.offset[i]);
  for (int i = 0; i < kNumFingers; ++i) {
    const Vec3& p = points_[i];
    const Vec3 out =
        (p - centroid).norm() > 1e-9 ? Vec3((p - centroid).normalized()) : Vec3::Zero();
    FingerState& s = ctx->finger[i];
    s = FingerState{};
    s.primitive = std::make_unique<FingerPositionControl>(p + grasp.standoff * out, false,
                                                          ctx->config->convergence);
    s.pre_approach = true;
    s.nominal_tip = s.last_contact_tip = p;
  }
}

void HandoverStatechart::StepGrasp(TaskContext* ctx, const SensorFrame& frame) {
  const GraspConfig& grasp = ctx->config->grasp;
  int touched = 0;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    FingerState& s = ctx->finger[i];
    // on from the pre-point once there, touching, or stalled on the way (a link in the way)
    const bool stalled = frame.t - phase_t_ >= kMaxPreApproachTime;
    if (s.pre_approach && (s.primitive->Converged() || frame.tactile[i].in_contact || stalled)) {
      // from the pre-point straight at the set point, on through it until the touch
      const Vec3& p = points_[i];
      const Vec3 tip = ctx->Tip(frame, f);
      s.primitive = std::make_unique<FingerCompositeControl>(p, p - tip, grasp.overshoot, -1.0,
                                                             false, ctx->config->convergence);
      s.pre_approach = false;
    }
    if (s.primitive->touched()) ++touched;
  }
  phase_ = touched == 0            ? TaskPhase::kApproach
           : touched < kNumFingers ? TaskPhase::kContact
                                   : TaskPhase::kGrasp;
  if (phase_ != TaskPhase::kGrasp) return;
  const bool stable = std::all_of(ctx->finger.begin(), ctx->finger.end(),
                                  [](const FingerState& s) { return s.primitive->Converged(); });
  if (!stable) {
    stable_since_ = -1.0;
    return;
  }
  if (stable_since_ < 0) stable_since_ = frame.t;
  if (frame.t - stable_since_ >= grasp.stable_time) {
    phase_ = TaskPhase::kReleaseRequested;
    phase_t_ = frame.t;
    // hold_from_request: from here the hand holds the object where the grasp took it, so the
    // weight the human lets go of is taken up by the position feedback at once
    ctx->reference = ctx->pose;
  }
}

bool HandoverStatechart::Step(TaskContext* ctx, const SensorFrame& frame) {
  const GraspConfig& grasp = ctx->config->grasp;
  switch (phase_) {
    case TaskPhase::kApproach:
    case TaskPhase::kContact:
    case TaskPhase::kGrasp:
      StepGrasp(ctx, frame);
      if (phase_ <= TaskPhase::kGrasp && frame.t - phase_t_ > grasp.timeout) {
        fault_ = TaskFault::kGrasp;
        phase_ = TaskPhase::kEnd;
      }
      return false;
    case TaskPhase::kReleaseRequested: {
      // the hand-over is done once the wait is over and the grip still holds the object
      int touching = 0;
      for (const TactileReading& tac : frame.tactile) touching += tac.in_contact ? 1 : 0;
      const double waited = frame.t - phase_t_;
      if (waited >= grasp.release_wait && touching >= 2) {
        // the object is the hand's: hold it where it is, fingers where they are comfortable
        ctx->reference = ctx->pose;
        for (Finger f : kAllFingers) ctx->finger[Index(f)].nominal_tip = ctx->Tip(frame, f);
        return true;
      }
      if (waited > grasp.release_timeout) {
        fault_ = TaskFault::kRelease;
        phase_ = TaskPhase::kEnd;
      }
      return false;
    }
    default:
      return false;
  }
}

}  // namespace inhand
