#include "core/task/manipulation_controller.h"

#include <algorithm>
#include <cmath>

namespace inhand {
namespace {

constexpr std::array<bool, kNumFingers> kAll = {true, true, true, true};
// a lost finger looks for the object again at most this often before it waits where it is
constexpr int kMaxReapproachRetries = 3;
// a finger that has not reached its pre-point after this long approaches from where it is [s]
constexpr double kMaxPreApproachTime = 1.0;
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

ManipulationController::ManipulationController(const HandModel& model,
                                               const ManipulationConfig& config)
    : local_(model, config.local), config_(config), model_(&local_.model()) {}

void ManipulationController::Reset(const SensorFrame& first) {
  local_.Reset(first);
  if (config_.grasp.has_posture) local_.SetPosture(config_.grasp.posture);
  phase_ = TaskPhase::kApproach;
  convergence_ = config_.convergence;
  fault_ = TaskFault::kNone;
  replan_since_ = -1.0;
  phase_t_ = task_t_ = action_t_ = first.t;
  stable_since_ = settle_since_ = -1.0;
  task_index_ = 0;
  // the grasp is taken at the comfortable contacts of the first gait task, if there is one
  grasp_points_ = config_.grasp.points;
  grasp_gait_ = GaitPlan{};
  for (const TaskSpec& s : config_.tasks) {
    if (s.kind != TaskSpec::Kind::kRegrasp) continue;
    grasp_gait_ = PlanTaskGait(s);
    break;
  }
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : config_.grasp.points) centroid += p / kNumFingers;
  if (grasp_gait_.valid)
    for (int i = 0; i < kNumFingers; ++i)
      grasp_points_[i] =
          RotateAbout(config_.grasp.points[i], centroid, grasp_gait_.axis, grasp_gait_.offset[i]);
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const Vec3& p = grasp_points_[i];
    const Vec3 out =
        (p - centroid).norm() > 1e-9 ? Vec3((p - centroid).normalized()) : Vec3::Zero();
    primitive_[i] = std::make_unique<FingerPositionControl>(p + config_.grasp.standoff * out, false,
                                                            config_.convergence);
    pre_approach_[i] = true;
    replanning_[i] = false;
    lost_since_[i] = -1.0;
    nominal_tip_[i] = last_contact_tip_[i] = p;
    last_contact_object_[i] = Vec3::Zero();
    last_contact_has_pose_[i] = false;
    replan_t_[i] = 0.0;
    replan_tries_[i] = 0;
  }
  object_.reset();
  motion_base_rotation_ = motion_base_translation_ = Vec3::Zero();
  has_pose_ = false;
  pose_stamp_ = -1.0;
  regrasp_active_ = false;
  last_ = LocalOutput{};
  reset_ = true;
}

void ManipulationController::UpdatePose(const SensorFrame& frame) {
  // vision fused with the grip contacts (PoseEstimator, owned by the local controller)
  if (!local_.UpdateEstimate(frame)) return;
  pose_ = local_.estimate();
  has_pose_ = true;
  pose_stamp_ = frame.object.stamp;
}

FingerView ManipulationController::View(const SensorFrame& frame, Finger f) const {
  const int i = Index(f);
  FingerView v;
  v.t = frame.t;
  v.tip = model_->TipPosition(f, HandModel::Slice(frame.q, f));
  v.tactile = frame.tactile[i];
  v.force_desired = last_.finger[i].force_desired;
  v.direction = last_.finger[i].direction;
  return v;
}

std::unique_ptr<FingerPrimitive> ManipulationController::Grip(bool manipulating) const {
  return std::make_unique<FingerCompositeControl>(-1.0, manipulating, convergence_);
}

void ManipulationController::SetManipulating(const std::array<bool, kNumFingers>& fingers) {
  for (int i = 0; i < kNumFingers; ++i) {
    if (auto* c = dynamic_cast<FingerCompositeControl*>(primitive_[i].get()))
      c->set_manipulating(fingers[i]);
  }
}

void ManipulationController::StepGrasp(const SensorFrame& frame) {
  int touched = 0;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    // on from the pre-point once there, touching, or stalled on the way (a link in the way)
    const bool stalled = frame.t - phase_t_ >= kMaxPreApproachTime;
    if (pre_approach_[i] &&
        (primitive_[i]->Converged() || frame.tactile[i].in_contact || stalled)) {
      // from the pre-point straight at the set point, on through it until the touch
      const Vec3& p = grasp_points_[i];
      const Vec3 tip = model_->TipPosition(f, HandModel::Slice(frame.q, f));
      primitive_[i] = std::make_unique<FingerCompositeControl>(p, p - tip, config_.grasp.overshoot,
                                                               -1.0, false, config_.convergence);
      pre_approach_[i] = false;
    }
    const auto* c = dynamic_cast<const FingerCompositeControl*>(primitive_[i].get());
    if (c && c->touched()) ++touched;
  }
  phase_ = touched == 0            ? TaskPhase::kApproach
           : touched < kNumFingers ? TaskPhase::kContact
                                   : TaskPhase::kGrasp;
  if (phase_ != TaskPhase::kGrasp) return;
  const bool stable = std::all_of(primitive_.begin(), primitive_.end(),
                                  [](const auto& p) { return p->Converged(); });
  if (!stable) {
    stable_since_ = -1.0;
    return;
  }
  if (stable_since_ < 0) stable_since_ = frame.t;
  if (frame.t - stable_since_ >= config_.grasp.stable_time) {
    phase_ = TaskPhase::kReleaseRequested;
    phase_t_ = frame.t;
  }
}

void ManipulationController::FinishMotion() {
  if (!object_) return;
  reference_ = object_->last_target();
  Vec3 r, p;
  object_->Desired(&r, &p);
  motion_base_rotation_ += r;
  motion_base_translation_ += p;
  object_.reset();
}

void ManipulationController::NextTask(const SensorFrame& frame) {
  FinishMotion();
  regrasp_active_ = false;
  ++task_index_;
  StartTask(frame);
}

void ManipulationController::StartTask(const SensorFrame& frame) {
  task_t_ = frame.t;
  convergence_ = config_.convergence;
  settle_since_ = -1.0;
  // every task starts from a four-finger grip holding the set pose
  for (int i = 0; i < kNumFingers; ++i)
    if (!primitive_[i] || primitive_[i]->role() != FingerRole::kGrip) primitive_[i] = Grip(true);
  SetManipulating(kAll);
  object_.reset();
  if (task_index_ >= config_.tasks.size()) {
    phase_ = TaskPhase::kEnd;
    return;
  }
  const TaskSpec& s = config_.tasks[task_index_];
  task_timeout_ = s.timeout >= 0 ? s.timeout : DefaultTimeout(s);
  motion_base_rotation_ = motion_base_translation_ = Vec3::Zero();
  ++motion_id_;
  phase_ = s.kind == TaskSpec::Kind::kHold ? TaskPhase::kHold : TaskPhase::kTask;
  switch (s.kind) {
    case TaskSpec::Kind::kHold:
      break;
    case TaskSpec::Kind::kManipulate: {
      std::array<bool, kNumFingers> m{};
      for (Finger f : s.fingers) m[Index(f)] = true;
      SetManipulating(m);
      object_ = std::make_unique<ObjectCompositeManipulation>(
          ObjectMotionProfile(s.motion, s.interpolation), s.fingers);
      object_->Start(reference_, frame.t);
      break;
    }
    case TaskSpec::Kind::kRegrasp: {
      gait_ = PlanTaskGait(s);
      RegraspConfig rc = s.regrasp;
      rc.order = gait_.order;
      if (s.rotate) rc.periods = gait_.steps;
      step_duration_ = s.rotate ? gait_.step_duration : s.step_duration;
      if (s.timeout < 0) task_timeout_ = DefaultTimeout(s, rc.periods, step_duration_);
      // the comfortable contacts: where the fingers hold now, turned from the grasp's own
      // offset to this gait's, about the object's estimated centre
      Vec3 centre = Vec3::Zero();
      for (const Vec3& p : nominal_tip_) centre += p / kNumFingers;
      if (has_pose_) centre = pose_.translation();
      for (int i = 0; i < kNumFingers; ++i) {
        Vec3 p = nominal_tip_[i];
        if (grasp_gait_.valid) p = RotateAbout(p, centre, grasp_gait_.axis, -grasp_gait_.offset[i]);
        comfortable_[i] = gait_.valid ? RotateAbout(p, centre, gait_.axis, gait_.offset[i]) : p;
      }
      period_start_ = frame.t;
      overhead_ = -1.0;
      if (s.rotate) convergence_.dwell = config_.gait.guard_dwell;
      regrasp_ = RegraspPlanner(rc);
      regrasp_.Start();
      regrasp_active_ = true;
      StartRegraspAction(frame);
      break;
    }
    case TaskSpec::Kind::kCTask: {
      if (!s.ctask.motion.empty()) {
        std::set<Finger> fingers;
        for (Finger f : kAllFingers)
          for (const PTask& p : s.ctask.fingers[Index(f)])
            if (p.manipulating) fingers.insert(f);
        object_ = std::make_unique<ObjectCompositeManipulation>(
            ObjectMotionProfile(s.ctask.motion, s.ctask.interpolation), fingers);
        object_->Start(reference_, frame.t);
      }
      for (Finger f : kAllFingers) {
        ptask_index_[Index(f)] = 0;
        if (!s.ctask.fingers[Index(f)].empty()) StartPTask(frame, f);
      }
      break;
    }
  }
}

GaitPlan ManipulationController::PlanTaskGait(const TaskSpec& s) const {
  const RotationCommand c =
      s.rotate ? s.command : CommandOfSteps(s.step_rotation, s.regrasp.cycles, s.step_duration);
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : config_.grasp.points) centroid += p / kNumFingers;
  const JointVector posture =
      config_.grasp.has_posture ? config_.grasp.posture : JointVector::Zero();
  // a fixed-step task (c.step > 0) keeps its step: the reach sets the contacts and the order
  return PlanGait(*model_, config_.grasp.points, centroid, posture, c, config_.gait);
}

void ManipulationController::StartRegraspAction(const SensorFrame& frame) {
  const RegraspAction& a = regrasp_.action();
  action_t_ = frame.t;
  std::array<bool, kNumFingers> holding{};
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const Vec3 tip = model_->TipPosition(f, HandModel::Slice(frame.q, f));
    if (i == a.explorer && a.kind == ActionKind::kExplore) {
      // touch with the small force where it is
      primitive_[i] = std::make_unique<FingerHybridControl>(tip, config_.explore_force,
                                                            convergence_, config_.explore_ramp);
    } else if (i == a.explorer && a.kind == ActionKind::kRotate) {
      // slide back to the comfortable contact while the others rotate
      primitive_[i] = std::make_unique<FingerHybridControl>(comfortable_[i], config_.explore_force,
                                                            convergence_);
    } else if (primitive_[i]->role() != FingerRole::kGrip) {
      primitive_[i] = Grip(true);
    }
    holding[i] = primitive_[i]->role() == FingerRole::kGrip &&
                 (a.kind != ActionKind::kRotate || a.rotating[i]);
  }
  SetManipulating(holding);
  if (a.kind == ActionKind::kRotate) {
    std::set<Finger> fingers;
    for (Finger f : kAllFingers)
      if (a.rotating[Index(f)]) fingers.insert(f);
    object_ = std::make_unique<ObjectCompositeManipulation>(
        ObjectMotionProfile({{gait_.axis * gait_.step, Vec3::Zero(), step_duration_}},
                            Interpolation::kMinimumJerk),
        fingers);
    object_->Start(reference_, frame.t);
  }
}

void ManipulationController::StepRegrasp(const SensorFrame& frame) {
  const TaskSpec& s = config_.tasks[task_index_];
  if (regrasp_.done()) {
    // back in S1 (all grip) after the last grip action: hold there a moment before the next
    // task, so the plan's final state is a state the hand was in, not just a label
    if (frame.t - action_t_ >= s.final_hold) NextTask(frame);
    return;
  }
  const RegraspAction& a = regrasp_.action();
  RegraspEvents e;
  if (a.explorer >= 0) {
    const bool conv = primitive_[a.explorer]->Converged();
    e.explorer_settled = conv;
    // at speed (rotate tasks), the others rotate as soon as the explorer has let go; it
    // settles on its small force while they do
    const auto* h = dynamic_cast<const FingerHybridControl*>(primitive_[a.explorer].get());
    if (s.rotate && a.kind == ActionKind::kExplore && h && h->Released()) e.explorer_settled = true;
    e.explorer_at_goal = conv;
    e.grip_settled = conv && primitive_[a.explorer]->role() == FingerRole::kGrip;
  }
  e.motion_done = object_ && object_->Done();
  const double budget = s.action_timeout + (a.kind == ActionKind::kRotate ? step_duration_ : 0);
  e.timeout = frame.t - action_t_ > budget;
  if (!regrasp_.Update(e)) return;
  if (a.kind == ActionKind::kRotate) FinishMotion();
  if (s.rotate && a.kind == ActionKind::kGrip) AdaptStepDuration(frame);
  if (regrasp_.done()) {
    action_t_ = frame.t;
    return;
  }
  StartRegraspAction(frame);
}

void ManipulationController::AdaptStepDuration(const SensorFrame& frame) {
  // a period (explore, rotate, grip) took `period`, of which the rotation step_duration_: what
  // else it took (settling, sliding back, re-gripping) comes off the next steps, so the mean
  // rate is the commanded one as far as the shortest step allows
  const double period = frame.t - period_start_;
  const double waited = std::max(0.0, period - step_duration_);
  overhead_ = overhead_ < 0 ? waited : 0.5 * (overhead_ + waited);
  const double target = gait_.step / config_.tasks[task_index_].command.rate;
  step_duration_ = std::max(config_.gait.min_step_duration, target - overhead_);
  period_start_ = frame.t;
}

void ManipulationController::StartPTask(const SensorFrame& frame, Finger f) {
  const int i = Index(f);
  const PTask& p = config_.tasks[task_index_].ctask.fingers[i][ptask_index_[i]];
  ptask_t_[i] = frame.t;
  const Vec3 goal = p.absolute ? p.point : Vec3(nominal_tip_[i] + p.point);
  const Vec3 tip = model_->TipPosition(f, HandModel::Slice(frame.q, f));
  const ConvergenceConfig& c = config_.convergence;
  switch (p.primitive) {
    case PrimitiveKind::kPosition:
      primitive_[i] =
          std::make_unique<FingerPositionControl>(goal, p.transition == Transition::kContact, c);
      break;
    case PrimitiveKind::kComposite:
      if (p.entry.in_contact)
        primitive_[i] = std::make_unique<FingerCompositeControl>(p.force, p.manipulating, c);
      else
        primitive_[i] = std::make_unique<FingerCompositeControl>(
            goal, goal - tip, config_.grasp.overshoot, p.force, p.manipulating, c);
      break;
    case PrimitiveKind::kHybrid:
      primitive_[i] = std::make_unique<FingerHybridControl>(
          goal, p.force < 0 ? config_.explore_force : p.force, c, config_.explore_ramp);
      break;
    default:
      primitive_[i] = std::make_unique<FingerPositionControl>(tip, false, c);
      break;
  }
}

bool ManipulationController::PTaskDone(const SensorFrame& frame, Finger f) const {
  const int i = Index(f);
  const PTask& p = config_.tasks[task_index_].ctask.fingers[i][ptask_index_[i]];
  const double elapsed = frame.t - ptask_t_[i];
  if (p.transition != Transition::kTime && p.duration > 0 && elapsed >= p.duration) return true;
  switch (p.transition) {
    case Transition::kContact:
      return frame.tactile[i].in_contact;
    case Transition::kLostContact:
      return !frame.tactile[i].in_contact;
    case Transition::kReached:
    case Transition::kForceSettled:
      return primitive_[i]->Converged();
    case Transition::kMotionDone:
      return !object_ || object_->Done();
    case Transition::kTime:
      return elapsed >= p.duration;
    case Transition::kNone:
      return false;
  }
  return false;
}

void ManipulationController::StepCTask(const SensorFrame& frame) {
  const CTask& task = config_.tasks[task_index_].ctask;
  bool finished = true;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const auto& seq = task.fingers[i];
    if (ptask_index_[i] < seq.size() && PTaskDone(frame, f)) {
      ++ptask_index_[i];
      if (ptask_index_[i] < seq.size()) StartPTask(frame, f);
    }
    const bool runs_to_end =
        ptask_index_[i] + 1 == seq.size() && seq.back().transition == Transition::kNone;
    finished = finished && (ptask_index_[i] >= seq.size() || runs_to_end);
  }
  if (finished && (!object_ || object_->Done())) NextTask(frame);
}

void ManipulationController::StartReapproach(const SensorFrame& frame, Finger f) {
  const int i = Index(f);
  const Vec3 tip = model_->TipPosition(f, HandModel::Slice(frame.q, f));
  // where the contact is now: the last one, carried by the object's estimated displacement
  Vec3 goal = last_contact_tip_[i];
  if (has_pose_ && last_contact_has_pose_[i]) goal += pose_.translation() - last_contact_object_[i];
  // along the last force direction; retries reach one overshoot further each
  Vec3 dir = last_.finger[i].direction;
  if (dir.isZero()) dir = goal - tip;
  const double overshoot = config_.grasp.overshoot * (1 + replan_tries_[i]);
  primitive_[i] = std::make_unique<FingerCompositeControl>(goal, dir, overshoot, -1.0, false,
                                                           config_.convergence);
  replanning_[i] = true;
  replan_t_[i] = frame.t;
  lost_since_[i] = -1.0;
}

void ManipulationController::CheckLostContacts(const SensorFrame& frame) {
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const auto* c = dynamic_cast<const FingerCompositeControl*>(primitive_[i].get());
    if (!c) continue;
    if (replanning_[i]) {
      // no touch yet where the contact should be: the object is elsewhere; look again
      if (!c->touched() && frame.t - replan_t_[i] >= config_.replan_retry &&
          replan_tries_[i] < kMaxReapproachRetries) {
        ++replan_tries_[i];
        StartReapproach(frame, f);
      }
      continue;
    }
    if (!c->touched()) continue;
    if (frame.tactile[i].in_contact) {
      lost_since_[i] = -1.0;
      last_contact_tip_[i] = model_->TipPosition(f, HandModel::Slice(frame.q, f));
      last_contact_object_[i] = pose_.translation();
      last_contact_has_pose_[i] = has_pose_;
      continue;
    }
    if (lost_since_[i] < 0) lost_since_[i] = frame.t;
    if (!config_.auto_replan || frame.t - lost_since_[i] < config_.replan_delay) continue;
    replan_tries_[i] = 0;
    StartReapproach(frame, f);
  }
}

void ManipulationController::Fault(TaskFault fault) {
  fault_ = fault;
  phase_ = TaskPhase::kEnd;
  FinishMotion();
  regrasp_active_ = false;
  std::fill(replanning_.begin(), replanning_.end(), false);
}

void ManipulationController::CheckTimeouts(const SensorFrame& frame) {
  if (phase_ != TaskPhase::kTask && phase_ != TaskPhase::kHold) return;
  if (frame.t - task_t_ > task_timeout_) {
    Fault(TaskFault::kTask);
    return;
  }
  const bool replanning =
      std::any_of(replanning_.begin(), replanning_.end(), [](bool b) { return b; });
  if (!replanning) {
    replan_since_ = -1.0;
  } else if (replan_since_ < 0) {
    replan_since_ = frame.t;
  } else if (frame.t - replan_since_ > config_.replan_timeout) {
    Fault(TaskFault::kReplan);
  }
}

void ManipulationController::StepTask(const SensorFrame& frame) {
  CheckLostContacts(frame);
  bool waiting = false;
  for (int i = 0; i < kNumFingers; ++i) {
    if (!replanning_[i]) continue;
    if (primitive_[i]->Converged()) {
      replanning_[i] = false;
      primitive_[i] = Grip(true);
    } else {
      waiting = true;
    }
  }
  CheckTimeouts(frame);
  if (waiting || phase_ == TaskPhase::kEnd) return;
  const TaskSpec& s = config_.tasks[task_index_];
  switch (s.kind) {
    case TaskSpec::Kind::kHold:
      if (frame.t - task_t_ >= s.duration) NextTask(frame);
      break;
    case TaskSpec::Kind::kManipulate:
      if (!object_->Done()) break;
      if (settle_since_ < 0) settle_since_ = frame.t;
      if (frame.t - settle_since_ >= s.settle) NextTask(frame);
      break;
    case TaskSpec::Kind::kRegrasp:
      StepRegrasp(frame);
      break;
    case TaskSpec::Kind::kCTask:
      StepCTask(frame);
      break;
  }
}

ControlCommand ManipulationController::Step(const SensorFrame& frame) {
  if (!reset_) Reset(frame);
  UpdatePose(frame);
  switch (phase_) {
    case TaskPhase::kApproach:
    case TaskPhase::kContact:
    case TaskPhase::kGrasp:
      StepGrasp(frame);
      if (phase_ <= TaskPhase::kGrasp && frame.t - phase_t_ > config_.grasp.timeout)
        Fault(TaskFault::kGrasp);
      break;
    case TaskPhase::kReleaseRequested: {
      // the hand-over is done once the wait is over and the grip still holds the object
      int touching = 0;
      for (const TactileReading& tac : frame.tactile) touching += tac.in_contact ? 1 : 0;
      const double waited = frame.t - phase_t_;
      if (waited >= config_.grasp.release_wait && touching >= 2) {
        // the object is the hand's: hold it where it is, fingers where they are comfortable
        reference_ = pose_;
        for (Finger f : kAllFingers)
          nominal_tip_[Index(f)] = model_->TipPosition(f, HandModel::Slice(frame.q, f));
        local_.SetPosture(frame.q);
        StartTask(frame);
      } else if (waited > config_.grasp.release_timeout) {
        Fault(TaskFault::kRelease);
      }
      break;
    }
    case TaskPhase::kEnd:
      break;
    default:
      StepTask(frame);
      break;
  }

  std::array<FingerAssignment, kNumFingers> assignment{};
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    if (primitive_[i]) assignment[i] = primitive_[i]->Assign(View(frame, f));
  }
  const bool released = phase_ >= TaskPhase::kHold && has_pose_;
  const bool paused = std::any_of(replanning_.begin(), replanning_.end(), [](bool b) { return b; });
  ObjectTarget target;
  if (released && object_) {
    target = object_->Target(pose_, frame.t, paused);
  } else if (released) {
    target.active = true;
    target.estimate = pose_;
    target.target = target.previous = reference_;
  }
  last_ = local_.Step(frame, target, assignment);

  ControlCommand cmd;
  cmd.q_desired = last_.q_desired;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    FingerStatus& st = cmd.finger[i];
    if (!primitive_[i]) continue;
    st.role = primitive_[i]->role();
    st.primitive = Code(assignment[i].law == PrimitiveKind::kPosition ? PrimitiveKind::kPosition
                                                                      : primitive_[i]->kind());
    if (assignment[i].law == PrimitiveKind::kPosition) st.role = FingerRole::kFree;
    st.force_desired = last_.finger[i].force_desired;
  }
  cmd.task_phase = Code(paused && phase_ >= TaskPhase::kHold ? TaskPhase::kReplan : phase_);
  cmd.task_state = Code(regrasp_state());
  cmd.release_object = phase_ >= TaskPhase::kReleaseRequested;
  if (object_) {
    Vec3 r, p;
    object_->Desired(&r, &p);
    cmd.motion_active = true;
    cmd.motion_rotation = motion_base_rotation_ + r;
    cmd.motion_translation = motion_base_translation_ + p;
  } else {
    cmd.motion_active = regrasp_active_;
    cmd.motion_rotation = motion_base_rotation_;
    cmd.motion_translation = motion_base_translation_;
  }
  cmd.motion_id = motion_id_;
  cmd.fault = Code(fault_);
  cmd.pending = phase_ != TaskPhase::kEnd;
  cmd.target_valid = target.active;
  cmd.target = target.target;
  return cmd;
}

std::string ManipulationController::Describe() const {
  std::string s(ToString(phase_));
  if (fault_ != TaskFault::kNone) s += std::string(" (") + std::string(ToString(fault_)) + ")";
  if (phase_ == TaskPhase::kTask || phase_ == TaskPhase::kHold) {
    const TaskSpec& t = config_.tasks[task_index_];
    if (!t.name.empty()) s += ": " + t.name;
    if (regrasp_active_)
      s += " [" + std::string(ToString(regrasp_.state())) + ", " +
           std::string(regrasp_.action().name) + "]";
  }
  for (int i = 0; i < kNumFingers; ++i)
    if (replanning_[i]) s += std::string(" (") + kFingerLetter[i] + " re-approaching)";
  return s;
}

}  // namespace inhand
