#include "core/task/task_sequencer.h"

#include <algorithm>

namespace inhand {
namespace {

// a task's default timeout is its nominal time plus this: room for replan pauses and the
// settling a motion may need, short enough that a hung run ends within seconds of it [s]
constexpr double kTaskTimeoutMargin = 10.0;

}  // namespace

double DefaultTimeout(const TaskSpec& task, int periods_known, double step_duration) {
  if (step_duration < 0) step_duration = task.step_duration;
  double nominal = 0.0;
  switch (task.kind) {
    case TaskSpec::Kind::kHold:
      nominal = task.duration;
      break;
    case TaskSpec::Kind::kManipulate:
      for (const MotionWaypoint& w : task.motion) nominal += w.duration;
      nominal += task.settle;
      break;
    case TaskSpec::Kind::kRegrasp: {
      // every action at its own timeout: the FSM plan has at most 4 actions per explorer
      // period; a rotate task's periods are known once its gait is planned (at its start)
      const int periods = periods_known >= 0 ? periods_known : task.regrasp.cycles * kNumFingers;
      nominal = periods * 4 * (task.action_timeout + step_duration) + task.final_hold;
      break;
    }
    case TaskSpec::Kind::kCTask: {
      for (const MotionWaypoint& w : task.ctask.motion) nominal += w.duration;
      double longest = 0.0;
      for (const auto& seq : task.ctask.fingers) {
        double sum = 0.0;
        for (const PTask& p : seq) sum += p.duration;
        longest = std::max(longest, sum);
      }
      nominal += longest;
      break;
    }
  }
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
  settle_since_ = -1.0;
  ctx->object.reset();
  // every task starts from a four-finger grip holding the set pose; a manipulate task's
  // fingers are the ones that move with the object
  std::array<bool, kNumFingers> manipulating = {true, true, true, true};
  if (index_ < tasks.size() && tasks[index_].kind == TaskSpec::Kind::kManipulate) {
    manipulating.fill(false);
    for (Finger f : tasks[index_].fingers) manipulating[Index(f)] = true;
  }
  for (int i = 0; i < kNumFingers; ++i) ctx->finger[i].primitive = ctx->Grip(manipulating[i]);
  if (index_ >= tasks.size()) {
    phase_ = TaskPhase::kEnd;
    return;
  }
  const TaskSpec& s = tasks[index_];
  task_timeout_ = s.timeout >= 0 ? s.timeout : DefaultTimeout(s);
  ctx->motion_base_rotation = ctx->motion_base_translation = Vec3::Zero();
  ++motion_id_;
  phase_ = s.kind == TaskSpec::Kind::kHold ? TaskPhase::kHold : TaskPhase::kTask;
  switch (s.kind) {
    case TaskSpec::Kind::kHold:
      break;
    case TaskSpec::Kind::kManipulate:
      ctx->StartMotion(s.motion, s.interpolation, s.fingers, frame.t);
      break;
    case TaskSpec::Kind::kRegrasp:
      gait_.Start(ctx, s, grasp_gait_, frame);
      if (s.timeout < 0) task_timeout_ = DefaultTimeout(s, gait_.periods(), gait_.step_duration());
      regrasping_ = true;
      break;
    case TaskSpec::Kind::kCTask:
      ctask_.Start(ctx, s.ctask, frame);
      break;
  }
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
  const TaskSpec& s = ctx->config->tasks[index_];
  bool done = false;
  switch (s.kind) {
    case TaskSpec::Kind::kHold:
      done = frame.t - task_t_ >= s.duration;
      break;
    case TaskSpec::Kind::kManipulate:
      if (!ctx->object->Done()) break;
      if (settle_since_ < 0) settle_since_ = frame.t;
      done = frame.t - settle_since_ >= s.settle;
      break;
    case TaskSpec::Kind::kRegrasp:
      done = gait_.Step(ctx, frame);
      break;
    case TaskSpec::Kind::kCTask:
      done = ctask_.Step(ctx, frame);
      break;
  }
  if (done) NextTask(ctx, frame);
}

std::string TaskSequencer::Describe(const TaskContext& ctx) const {
  if (phase_ != TaskPhase::kTask && phase_ != TaskPhase::kHold) return {};
  std::string s;
  const TaskSpec& t = ctx.config->tasks[index_];
  if (!t.name.empty()) s += ": " + t.name;
  if (regrasping_)
    s += " [" + std::string(ToString(gait_.planner().state())) + ", " +
         std::string(gait_.planner().action().name) + "]";
  return s;
}

}  // namespace inhand
