#include "core/task/task_sequencer.h"

#include <algorithm>

namespace inhand {
namespace {

// a task's default timeout is its nominal time plus this: room for replan pauses and the
// settling a motion may need, short enough that a hung run ends within seconds of it [s]
constexpr double kTaskTimeoutMargin = 10.0;

double MotionDuration(const std::vector<MotionWaypoint>& motion) {
  double d = 0.0;
  for (const MotionWaypoint& w : motion) d += w.duration;
  return d;
}

}  // namespace

double DefaultTimeout(const TaskSpec& task, int periods_known, double step_duration) {
  const double nominal = std::visit(
      Overloaded{
          [](const HoldTask& h) { return h.duration; },
          [](const ManipulateTask& m) { return MotionDuration(m.motion) + m.settle; },
          [&](const RegraspTask& r) {
            // every action at its own timeout: the FSM plan has at most 4 actions per explorer
            // period; a rotate task's periods are known once its gait is planned (at its start)
            const int periods = periods_known >= 0 ? periods_known : r.regrasp.cycles * kNumFingers;
            const double step = step_duration < 0 ? r.step_duration : step_duration;
            return periods * 4 * (r.action_timeout + step) + r.final_hold;
          },
          [](const CTask& c) {
            double longest = 0.0;
            for (const auto& seq : c.fingers) {
              double sum = 0.0;
              for (const PTask& p : seq) sum += p.duration;
              longest = std::max(longest, sum);
            }
            return MotionDuration(c.motion) + longest;
          },
      },
      task.task);
  return nominal + kTaskTimeoutMargin;
}

void TaskSequencer::Reset(const GaitPlan& grasp_gait) {
  grasp_gait_ = grasp_gait;
  phase_ = TaskPhase::kIdle;
  fault_ = TaskFault::kNone;
  index_ = 0;
  settle_since_ = -1.0;
  regrasping_ = false;
  replan_.Reset();
}

void TaskSequencer::Start(TaskContext* ctx, const SensorFrame& frame) {
  index_ = 0;
  StartTask(ctx, frame);
}

RegraspState TaskSequencer::regrasp_state() const {
  return regrasping_ ? gait_.planner().state() : RegraspState::kNone;
}

void TaskSequencer::NextTask(TaskContext* ctx, const SensorFrame& frame) {
  ctx->FinishMotion();
  regrasping_ = false;
  ++index_;
  StartTask(ctx, frame);
}

void TaskSequencer::StartTask(TaskContext* ctx, const SensorFrame& frame) {
  const std::vector<TaskSpec>& tasks = ctx->config->tasks;
  task_t_ = frame.t;
  ctx->convergence = ctx->config->convergence;
  ctx->feedback_axis.setZero();
  ctx->direction_time = -1.0;
  settle_since_ = -1.0;
  ctx->object.reset();
  // every task starts from a four-finger grip holding the set pose; a manipulate task's
  // fingers are the ones that move with the object
  const ManipulateTask* manipulate =
      index_ < tasks.size() ? std::get_if<ManipulateTask>(&tasks[index_].task) : nullptr;
  for (Finger f : kAllFingers)
    ctx->finger[Index(f)].primitive = ctx->Grip(!manipulate || manipulate->fingers.count(f));
  if (index_ >= tasks.size()) {
    phase_ = TaskPhase::kEnd;
    return;
  }
  const TaskSpec& s = tasks[index_];
  task_timeout_ = s.timeout >= 0 ? s.timeout : DefaultTimeout(s);
  ctx->motion_base_rotation = ctx->motion_base_translation = Vec3::Zero();
  ++motion_id_;
  phase_ = std::holds_alternative<HoldTask>(s.task) ? TaskPhase::kHold : TaskPhase::kTask;
  std::visit(Overloaded{
                 [](const HoldTask&) {},
                 [&](const ManipulateTask& m) {
                   ctx->StartMotion(m.motion, m.interpolation, m.fingers, frame.t);
                 },
                 [&](const RegraspTask& r) {
                   gait_.Start(ctx, r, grasp_gait_, frame);
                   if (s.timeout < 0)
                     task_timeout_ = DefaultTimeout(s, gait_.periods(), gait_.step_duration());
                   regrasping_ = true;
                 },
                 [&](const CTask& c) { ctask_.Start(ctx, c, frame); },
             },
             s.task);
}

void TaskSequencer::Fault(TaskContext* ctx, TaskFault fault) {
  fault_ = fault;
  phase_ = TaskPhase::kEnd;
  ctx->FinishMotion();
  regrasping_ = false;
  AutoReplan::Cancel(ctx);
}

void TaskSequencer::Step(TaskContext* ctx, const SensorFrame& frame) {
  if (phase_ != TaskPhase::kHold && phase_ != TaskPhase::kTask) return;
  const bool waiting = replan_.Step(ctx, frame);
  if (frame.t - task_t_ > task_timeout_) return Fault(ctx, TaskFault::kTask);
  if (replan_.TimedOut(*ctx, frame.t)) return Fault(ctx, TaskFault::kReplan);
  if (waiting) return;
  const bool done =
      std::visit(Overloaded{
                     [&](const HoldTask& h) { return frame.t - task_t_ >= h.duration; },
                     [&](const ManipulateTask& m) {
                       if (!ctx->object->Done()) return false;
                       if (settle_since_ < 0) settle_since_ = frame.t;
                       return frame.t - settle_since_ >= m.settle;
                     },
                     [&](const RegraspTask&) { return gait_.Step(ctx, frame); },
                     [&](const CTask&) { return ctask_.Step(ctx, frame); },
                 },
                 ctx->config->tasks[index_].task);
  if (done) NextTask(ctx, frame);
}

int TaskSequencer::regrasp_action() const {
  return regrasping_ && !gait_.planner().done() ? gait_.planner().action().id : 0;
}

std::string_view TaskSequencer::task_name(const TaskContext& ctx) const {
  if (phase_ != TaskPhase::kTask && phase_ != TaskPhase::kHold) return {};
  return ctx.config->tasks[index_].name;
}

}  // namespace inhand
