#include "core/task/gait_executor.h"

#include <algorithm>

namespace inhand {

GaitPlan PlanTaskGait(const HandModel& model, const ManipulationConfig& config,
                      const RegraspTask& s) {
  const RotationCommand c =
      s.rotate ? s.command : CommandOfSteps(s.step_rotation, s.regrasp.cycles, s.step_duration);
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : config.grasp.points) centroid += p / kNumFingers;
  const JointVector posture = config.grasp.has_posture ? config.grasp.posture : JointVector::Zero();
  // a fixed-step task (c.step > 0) keeps its step: the reach sets the contacts and the order
  return PlanGait(model, config.grasp.points, centroid, posture, c, config.gait);
}

CTask CompileAction(const RegraspAction& a, const Vec3& here, const Vec3& comfortable,
                    double explore_force, const MotionWaypoint& step) {
  constexpr FIstate kGrip{true, FingerRole::kGrip}, kExplore{true, FingerRole::kExplore};
  CTask t;
  t.name = std::string(a.name);
  for (int i = 0; i < kNumFingers; ++i) {
    PTask p;
    p.absolute = true;
    p.force = -1.0;
    if (i != a.explorer) {
      // grip, moving with the object where it holds it; runs to the action's end
      p.primitive = PrimitiveKind::kComposite;
      p.entry = p.output = kGrip;
      p.manipulating = a.kind != ActionKind::kRotate || a.rotating[i];
    } else if (a.kind == ActionKind::kExplore) {
      // touch with the small force where it is, coming down from the grip force
      p.primitive = PrimitiveKind::kHybrid;
      p.entry = kGrip;
      p.output = kExplore;
      p.transition = Transition::kForceSettled;
      p.point = here;
      p.force = explore_force;
    } else if (a.kind == ActionKind::kRotate) {
      // slide back to the comfortable contact while the others rotate
      p.primitive = PrimitiveKind::kHybrid;
      p.entry = p.output = kExplore;
      p.transition = Transition::kReached;
      p.point = comfortable;
      p.force = explore_force;
      p.ramp = 0.0;
    } else {
      // grip again with the planned force
      p.primitive = PrimitiveKind::kComposite;
      p.entry = kExplore;
      p.output = kGrip;
      p.transition = Transition::kForceSettled;
      p.manipulating = true;
    }
    t.fingers[i] = {p};
  }
  if (a.kind == ActionKind::kRotate) t.motion = {step};
  t.interpolation = Interpolation::kMinimumJerk;
  return t;
}

void GaitExecutor::Start(TaskContext* ctx, const RegraspTask& s, const GaitPlan& grasp_gait,
                         const SensorFrame& frame) {
  spec_ = &s;
  gait_ = PlanTaskGait(*ctx->model, *ctx->config, s);
  RegraspConfig rc = s.regrasp;
  rc.order = gait_.order;
  if (s.rotate) rc.periods = gait_.steps;
  periods_ = rc.periods;
  step_duration_ = s.rotate ? gait_.step_duration : s.step_duration;
  // the comfortable contacts: where the fingers hold now, turned from the grasp's own offset to
  // this gait's, about the object's estimated centre
  Vec3 centre = Vec3::Zero();
  for (const FingerState& f : ctx->finger) centre += f.nominal_tip / kNumFingers;
  if (ctx->has_pose) centre = ctx->pose.translation();
  for (int i = 0; i < kNumFingers; ++i) {
    Vec3 p = ctx->finger[i].nominal_tip;
    if (grasp_gait.valid) p = RotateAbout(p, centre, grasp_gait.axis, -grasp_gait.offset[i]);
    comfortable_[i] = gait_.valid ? RotateAbout(p, centre, gait_.axis, gait_.offset[i]) : p;
  }
  period_start_ = frame.t;
  overhead_ = -1.0;
  if (s.rotate) {
    ctx->convergence.dwell = ctx->config->gait.guard_dwell;
    ctx->convergence.release_band = ctx->config->gait.release_band;
    const GaitLimits& g = ctx->config->gait;
    if (gait_.valid && (g.off_axis_gain > 0 || g.transition_off_axis_gain > 0))
      ctx->feedback_axis = gait_.axis;
  }
  link_since_.fill(-1.0);
  link_fault_.fill(false);
  regrasp_ = RegraspPlanner(rc);
  regrasp_.Start();
  StartAction(ctx, frame);
}

void GaitExecutor::StartAction(TaskContext* ctx, const SensorFrame& frame) {
  const RegraspAction& a = regrasp_.action();
  action_t_ = frame.t;
  const Vec3 here =
      a.explorer >= 0 ? ctx->Tip(frame, static_cast<Finger>(a.explorer)) : Vec3::Zero();
  const Vec3 comfortable = a.explorer >= 0 ? comfortable_[a.explorer] : Vec3::Zero();
  action_ = CompileAction(a, here, comfortable, ctx->config->explore_force,
                          {gait_.axis * gait_.step, Vec3::Zero(), step_duration_});
  runner_.Start(ctx, action_, frame);
  const ManipulationConfig& c = *ctx->config;
  {
    const double rotate =
        c.gait.off_axis_gain > 0 ? c.gait.off_axis_gain : c.local.position.rotation_gain;
    const bool transition = a.kind != ActionKind::kRotate;  // a let-go or a re-grip
    ctx->off_axis_gain = transition && c.gait.transition_off_axis_gain > 0
                             ? c.gait.transition_off_axis_gain
                             : rotate;
    ctx->direction_time = transition && c.gait.transition_direction_time > 0
                              ? c.gait.transition_direction_time
                              : -1.0;
  }
  grip_stall_ =
      GripStall(c.gait.grip_stall_time, c.local.force.min_force,
                ctx->convergence.force_tolerance_abs, ctx->convergence.explore_force_filter);
  grip_stall_.Start(frame.t);
}

bool GaitExecutor::Step(TaskContext* ctx, const SensorFrame& frame) {
  const RegraspTask& s = *spec_;
  if (regrasp_.done()) {
    // back in S1 (all grip) after the last grip action: hold there a moment before the next
    // task, so the plan's final state is a state the hand was in, not just a label
    return frame.t - action_t_ >= s.final_hold;
  }
  ReactToLinkContacts(ctx, frame);
  const RegraspAction& a = regrasp_.action();
  RegraspEvents e;
  if (a.explorer >= 0) {
    const Finger explorer = static_cast<Finger>(a.explorer);
    const FingerPrimitive& p = *ctx->finger[a.explorer].primitive;
    const bool ended = runner_.Ended(*ctx, frame, explorer);
    e.explorer_settled = ended;
    // at speed (rotate tasks), the others rotate as soon as the explorer has let go; it
    // settles on its small force while they do
    if (s.rotate && a.kind == ActionKind::kExplore && p.Released()) e.explorer_settled = true;
    e.explorer_at_goal = ended;
    // at speed the explorer's slide back ends at its goal once it touches there: the grip
    // action that follows settles the force (waiting for 0.1 N to settle here cost ~0.1 s)
    if (s.rotate && a.kind == ActionKind::kRotate && p.AtGoal()) e.explorer_at_goal = true;
    e.grip_settled = ended && p.role() == FingerRole::kGrip;
    // ... or once its force has stopped rising (a finger that cannot press the planned force)
    if (s.rotate && a.kind == ActionKind::kGrip &&
        grip_stall_.Update(frame.t, frame.tactile[a.explorer]))
      e.grip_settled = true;
  }
  e.motion_done = ctx->object && ctx->object->Done();
  const double budget = s.action_timeout + (a.kind == ActionKind::kRotate ? step_duration_ : 0);
  e.timeout = frame.t - action_t_ > budget;
  if (!regrasp_.Update(e)) return false;
  if (a.kind == ActionKind::kRotate) ctx->FinishMotion();
  if (s.rotate && a.kind == ActionKind::kGrip) AdaptStepDuration(*ctx, frame.t);
  if (regrasp_.done()) {
    action_t_ = frame.t;
    return false;
  }
  StartAction(ctx, frame);
  return false;
}

void GripStall::Start(double t) {
  force_ = peak_ = 0.0;
  rose_t_ = last_t_ = t;
}

bool GripStall::Update(double t, const TactileReading& tactile) {
  const double w = filter_ > 0 ? std::min(1.0, (t - last_t_) / filter_) : 1.0;
  last_t_ = t;
  force_ += w * ((tactile.in_contact ? tactile.force : 0.0) - force_);
  if (force_ > peak_ + band_) {  // risen
    peak_ = force_;
    rose_t_ = t;
  }
  return stall_ > 0 && tactile.in_contact && force_ >= min_force_ && t - rose_t_ >= stall_;
}

void GaitExecutor::ReactToLinkContacts(TaskContext* ctx, const SensorFrame& frame) {
  for (int i = 0; i < kNumFingers; ++i) {
    if (!frame.link_tactile[i].in_contact) {
      link_since_[i] = -1.0;
      link_fault_[i] = false;
      continue;
    }
    if (link_since_[i] < 0) link_since_[i] = frame.t;
    if (link_fault_[i] || frame.t - link_since_[i] < ctx->config->gait.link_fault_time) continue;
    link_fault_[i] = true;  // once per touch
    regrasp_.React(i);
  }
}

void GaitExecutor::AdaptStepDuration(const TaskContext& ctx, double t) {
  // a period (explore, rotate, grip) took `period`, of which the rotation step_duration_: what
  // else it took (settling, sliding back, re-gripping) comes off the next steps, so the mean
  // rate is the commanded one as far as the shortest step allows
  const double period = t - period_start_;
  const double waited = std::max(0.0, period - step_duration_);
  overhead_ = overhead_ < 0 ? waited : 0.5 * (overhead_ + waited);
  const double target = gait_.step / spec_->command.rate;
  step_duration_ = std::max(ctx.config->gait.min_step_duration, target - overhead_);
  period_start_ = t;
}

}  // namespace inhand
