#include "core/task/auto_replan.h"

namespace inhand {
namespace {

// a lost finger looks for the object again at most this often before it waits where it is
constexpr int kMaxReapproachRetries = 3;

}  // namespace

void AutoReplan::StartReapproach(TaskContext* ctx, const SensorFrame& frame, Finger f) const {
  FingerState& s = ctx->finger[Index(f)];
  const ManipulationConfig& config = *ctx->config;
  const Vec3 tip = ctx->Tip(frame, f);
  // where the contact is now: the last one, carried by the object's estimated displacement
  Vec3 goal = s.last_contact_tip;
  if (ctx->has_pose && s.last_contact_has_pose)
    goal += ctx->pose.translation() - s.last_contact_object;
  // along the last force direction; retries reach one overshoot further each
  Vec3 dir = ctx->last.finger[Index(f)].direction;
  if (dir.isZero()) dir = goal - tip;
  const double overshoot = config.grasp.overshoot * (1 + s.replan_tries);
  s.primitive = std::make_unique<FingerCompositeControl>(goal, dir, overshoot, -1.0, false,
                                                         config.convergence);
  s.replanning = true;
  s.replan_t = frame.t;
  s.lost_since = -1.0;
}

void AutoReplan::CheckLostContacts(TaskContext* ctx, const SensorFrame& frame) const {
  const ManipulationConfig& config = *ctx->config;
  for (Finger f : kAllFingers) {
    FingerState& s = ctx->finger[Index(f)];
    if (s.primitive->kind() != PrimitiveKind::kComposite) continue;
    if (s.replanning) {
      // no touch yet where the contact should be: the object is elsewhere; look again
      if (!s.primitive->touched() && frame.t - s.replan_t >= config.replan_retry &&
          s.replan_tries < kMaxReapproachRetries) {
        ++s.replan_tries;
        StartReapproach(ctx, frame, f);
      }
      continue;
    }
    if (!s.primitive->touched()) continue;
    if (frame.tactile[Index(f)].in_contact) {
      s.lost_since = -1.0;
      s.last_contact_tip = ctx->Tip(frame, f);
      s.last_contact_object = ctx->pose.translation();
      s.last_contact_has_pose = ctx->has_pose;
      continue;
    }
    if (s.lost_since < 0) s.lost_since = frame.t;
    if (!config.auto_replan || frame.t - s.lost_since < config.replan_delay) continue;
    s.replan_tries = 0;
    StartReapproach(ctx, frame, f);
  }
}

bool AutoReplan::Step(TaskContext* ctx, const SensorFrame& frame) {
  CheckLostContacts(ctx, frame);
  bool waiting = false;
  for (FingerState& s : ctx->finger) {
    if (!s.replanning) continue;
    if (s.primitive->Converged()) {
      s.replanning = false;
      s.primitive = ctx->Grip(true);
    } else {
      waiting = true;
    }
  }
  return waiting;
}

bool AutoReplan::TimedOut(const TaskContext& ctx, double t) {
  if (!ctx.Replanning()) {
    since_ = -1.0;
  } else if (since_ < 0) {
    since_ = t;
  } else if (t - since_ > ctx.config->replan_timeout) {
    return true;
  }
  return false;
}

void AutoReplan::Cancel(TaskContext* ctx) {
  for (FingerState& s : ctx->finger) s.replanning = false;
}

}  // namespace inhand
