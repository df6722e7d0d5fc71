#include "core/task/ctask_runner.h"

namespace inhand {

void CTaskRunner::Start(TaskContext* ctx, const CTask& task, const SensorFrame& frame) {
  task_ = &task;
  if (!task.motion.empty()) {
    std::set<Finger> fingers;
    for (Finger f : kAllFingers)
      for (const PTask& p : task.fingers[Index(f)])
        if (p.manipulating) fingers.insert(f);
    ctx->StartMotion(task.motion, task.interpolation, fingers, frame.t);
  }
  for (Finger f : kAllFingers) {
    ctx->finger[Index(f)].ptask = 0;
    if (!task.fingers[Index(f)].empty()) StartPTask(ctx, frame, f);
  }
}

void CTaskRunner::StartPTask(TaskContext* ctx, const SensorFrame& frame, Finger f) {
  FingerState& s = ctx->finger[Index(f)];
  const PTask& p = task_->fingers[Index(f)][s.ptask];
  s.ptask_t = frame.t;
  const Vec3 goal = p.absolute ? p.point : Vec3(s.nominal_tip + p.point);
  const Vec3 tip = ctx->Tip(frame, f);
  const ConvergenceConfig& c = ctx->convergence;
  const ManipulationConfig& config = *ctx->config;
  switch (p.primitive) {
    case PrimitiveKind::kPosition:
      s.primitive =
          std::make_unique<FingerPositionControl>(goal, p.transition == Transition::kContact, c);
      break;
    case PrimitiveKind::kComposite:
      if (p.entry.in_contact)
        s.primitive = std::make_unique<FingerCompositeControl>(p.force, p.manipulating, c);
      else
        s.primitive = std::make_unique<FingerCompositeControl>(
            goal, goal - tip, config.grasp.overshoot, p.force, p.manipulating, c);
      break;
    case PrimitiveKind::kHybrid:
      s.primitive =
          std::make_unique<FingerHybridControl>(goal, p.force < 0 ? config.explore_force : p.force,
                                                c, p.ramp < 0 ? config.explore_ramp : p.ramp);
      break;
    default:
      s.primitive = std::make_unique<FingerPositionControl>(tip, false, c);
      break;
  }
}

bool CTaskRunner::Ended(const TaskContext& ctx, const SensorFrame& frame, Finger f) const {
  const int i = Index(f);
  const FingerState& s = ctx.finger[i];
  const PTask& p = task_->fingers[i][s.ptask];
  const double elapsed = frame.t - s.ptask_t;
  if (p.transition != Transition::kTime && p.duration > 0 && elapsed >= p.duration) return true;
  switch (p.transition) {
    case Transition::kContact:
      return frame.tactile[i].in_contact;
    case Transition::kLostContact:
      return !frame.tactile[i].in_contact;
    case Transition::kReached:
    case Transition::kForceSettled:
      return s.primitive->Converged();
    case Transition::kMotionDone:
      return !ctx.object || ctx.object->Done();
    case Transition::kTime:
      return elapsed >= p.duration;
    case Transition::kNone:
      return false;
  }
  return false;
}

bool CTaskRunner::Step(TaskContext* ctx, const SensorFrame& frame) {
  bool finished = true;
  for (Finger f : kAllFingers) {
    FingerState& s = ctx->finger[Index(f)];
    const auto& seq = task_->fingers[Index(f)];
    if (s.ptask < seq.size() && Ended(*ctx, frame, f)) {
      ++s.ptask;
      if (s.ptask < seq.size()) StartPTask(ctx, frame, f);
    }
    const bool runs_to_end =
        s.ptask + 1 == seq.size() && seq.back().transition == Transition::kNone;
    finished = finished && (s.ptask >= seq.size() || runs_to_end);
  }
  return finished && (!ctx->object || ctx->object->Done());
}

}  // namespace inhand
