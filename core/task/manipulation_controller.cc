#include "core/task/manipulation_controller.h"

#include "core/task/gait_executor.h"

namespace inhand {

ManipulationController::ManipulationController(const HandModel& model,
                                               const ManipulationConfig& config)
    : local_(model, config.local), config_(config), ctx_(local_.model(), config_) {}

void ManipulationController::Reset(const SensorFrame& first) {
  local_.Reset(first);
  if (config_.grasp.has_posture) local_.SetPosture(config_.grasp.posture);
  ctx_.convergence = config_.convergence;
  ctx_.object.reset();
  ctx_.motion_base_rotation = ctx_.motion_base_translation = Vec3::Zero();
  ctx_.has_pose = false;
  ctx_.last = LocalOutput{};
  // the grasp is taken at the comfortable contacts of the first gait task, if there is one
  GaitPlan grasp_gait;
  for (const TaskSpec& s : config_.tasks) {
    const auto* regrasp = std::get_if<RegraspTask>(&s.task);
    if (!regrasp) continue;
    grasp_gait = PlanTaskGait(*ctx_.model, config_, *regrasp);
    break;
  }
  handover_.Reset(&ctx_, grasp_gait, first);
  sequencer_.Reset(grasp_gait);
  handed_over_ = false;
  reset_ = true;
}

FingerView ManipulationController::View(const SensorFrame& frame, Finger f) const {
  const int i = Index(f);
  FingerView v;
  v.t = frame.t;
  v.tip = ctx_.Tip(frame, f);
  v.tactile = frame.tactile[i];
  v.force_desired = ctx_.last.finger[i].force_desired;
  v.direction = ctx_.last.finger[i].direction;
  return v;
}

ControlCommand ManipulationController::Step(const SensorFrame& frame) {
  if (!reset_) Reset(frame);
  // vision fused with the grip contacts (PoseEstimator, owned by the local controller)
  if (local_.UpdateEstimate(frame)) {
    ctx_.pose = local_.estimate();
    ctx_.has_pose = true;
  }
  if (!handed_over_) {
    if (handover_.Step(&ctx_, frame)) {
      handed_over_ = true;
      local_.SetPosture(frame.q);
      sequencer_.Start(&ctx_, frame);
    }
  } else {
    sequencer_.Step(&ctx_, frame);
  }
  return Command(frame);
}

ControlCommand ManipulationController::Command(const SensorFrame& frame) {
  const TaskPhase phase = this->phase();
  std::array<FingerAssignment, kNumFingers> assignment{};
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    if (ctx_.finger[i].primitive) assignment[i] = ctx_.finger[i].primitive->Assign(View(frame, f));
  }
  const TaskPhase holding_from =
      config_.grasp.hold_from_request ? TaskPhase::kReleaseRequested : TaskPhase::kHold;
  const bool released = phase >= holding_from && ctx_.has_pose;
  const bool paused = ctx_.Replanning();
  ObjectTarget target;
  if (released && ctx_.object) {
    target = ctx_.object->Target(ctx_.pose, frame.t, paused);
  } else if (released) {
    target.active = true;
    target.estimate = ctx_.pose;
    target.target = target.previous = ctx_.reference;
  }
  target.axis = ctx_.feedback_axis;
  target.off_axis_gain = ctx_.off_axis_gain;
  target.direction_time = ctx_.direction_time;
  ctx_.last = local_.Step(frame, target, assignment);

  ControlCommand cmd;
  cmd.q_desired = ctx_.last.q_desired;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    FingerStatus& st = cmd.finger[i];
    const FingerPrimitive* p = ctx_.finger[i].primitive.get();
    if (!p) continue;
    st.role = p->role();
    st.primitive =
        Code(assignment[i].law == PrimitiveKind::kPosition ? PrimitiveKind::kPosition : p->kind());
    if (assignment[i].law == PrimitiveKind::kPosition) st.role = FingerRole::kFree;
    st.force_desired = ctx_.last.finger[i].force_desired;
  }
  cmd.task_phase = Code(paused && phase >= TaskPhase::kHold ? TaskPhase::kReplan : phase);
  cmd.task_state = Code(regrasp_state());
  cmd.task_action = sequencer_.regrasp_action();
  cmd.release_object = phase >= TaskPhase::kReleaseRequested;
  if (ctx_.object) {
    Vec3 r, p;
    ctx_.object->Desired(&r, &p);
    cmd.motion_active = true;
    cmd.motion_rotation = ctx_.motion_base_rotation + r;
    cmd.motion_translation = ctx_.motion_base_translation + p;
  } else {
    cmd.motion_active = sequencer_.regrasping();
    cmd.motion_rotation = ctx_.motion_base_rotation;
    cmd.motion_translation = ctx_.motion_base_translation;
  }
  cmd.motion_id = sequencer_.motion_id();
  cmd.fault = Code(fault());
  cmd.pending = phase != TaskPhase::kEnd;
  cmd.target_valid = target.active;
  cmd.target = target.target;
  return cmd;
}

std::string ManipulationController::Describe() const {
  std::string s = DescribeStatus(Code(phase()), Code(fault()),
                                 handed_over_ ? sequencer_.task_name(ctx_) : std::string_view(),
                                 Code(regrasp_state()), sequencer_.regrasp_action());
  for (int i = 0; i < kNumFingers; ++i)
    if (ctx_.finger[i].replanning) s += std::string(" (") + kFingerLetter[i] + " re-approaching)";
  return s;
}

}  // namespace inhand
