#include "core/control/local_controller.h"

#include <algorithm>

namespace inhand {

LocalManipulationController::LocalManipulationController(const HandModel& model,
                                                         const LocalControllerConfig& config)
    : model_(model),
      config_(config),
      position_planner_(config.position),
      force_planner_(config.force),
      composite_(config.composite),
      ik_(model_, config.ik),
      estimator_(config.estimator) {}

void LocalManipulationController::Reset(const SensorFrame& frame) {
  q_des_ = frame.q.cwiseMax(model_.Lower()).cwiseMin(model_.Upper());
  posture_ = q_des_;
  last_t_ = frame.t;
  estimator_.Reset();
  resultant_integral_ = load_ = Vec3::Zero();
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    tip_[i] = model_.TipPosition(f, HandModel::Slice(frame.q, f));
    state_[i] = FingerLawState{};
    state_[i].x_ref = state_[i].x_cmd = model_.TipPosition(f, HandModel::Slice(q_des_, f));
    law_[i] = PrimitiveKind::kNone;
    contact_[i] = tip_[i];
    normal_[i] = direction_[i] = Vec3::Zero();
    contact_time_[i] = -1e300;
  }
}

void LocalManipulationController::UpdateContacts(const SensorFrame& frame) {
  const double w = config_.normal_filter;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    tip_[i] = model_.TipPosition(f, HandModel::Slice(frame.q, f));
    const TactileReading& tac = frame.tactile[i];
    if (!tac.in_contact) continue;
    contact_[i] = tac.point;
    contact_time_[i] = frame.t;
    // normal estimate from the hand's own geometry: the tip sphere touches the object where
    // both surfaces share a normal, so tip centre -> contact point points into the object
    const Vec3 d = tac.point - tip_[i];
    if (d.norm() > 0.3 * model_.tip_radius(f)) {
      const Vec3 sample = d.normalized();
      normal_[i] = normal_[i].isZero() ? sample : Vec3(((1 - w) * normal_[i] + w * sample));
      normal_[i].normalize();
    }
  }
}

bool LocalManipulationController::UpdateEstimate(const SensorFrame& frame) {
  std::array<bool, kNumFingers> grip{};
  std::array<Vec3, kNumFingers> points{};
  for (int i = 0; i < kNumFingers; ++i) {
    grip[i] = law_[i] == PrimitiveKind::kComposite && frame.tactile[i].in_contact;
    points[i] = frame.tactile[i].point;
  }
  return estimator_.Update(frame.object, grip, points);
}

ForcePlan LocalManipulationController::PlanForces(
    const SensorFrame& frame, const std::array<FingerAssignment, kNumFingers>& assignment,
    const Vec3& resultant, std::array<int, kNumFingers>* slot) const {
  std::vector<PlannedContact> contacts;
  slot->fill(-1);
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const FingerAssignment& a = assignment[i];
    if (a.law != PrimitiveKind::kComposite && a.law != PrimitiveKind::kHybrid) continue;
    if (frame.t - contact_time_[i] > config_.max_lost_time) continue;
    PlannedContact c;
    c.point = contact_[i];
    if (a.law == PrimitiveKind::kHybrid || a.force >= 0) c.fixed_force = std::max(0.0, a.force);
    if (config_.normal_directions) c.direction = normal_[i];
    (*slot)[i] = static_cast<int>(contacts.size());
    contacts.push_back(c);
  }
  return force_planner_.Plan(contacts, resultant);
}

LocalOutput LocalManipulationController::Step(
    const SensorFrame& frame, const ObjectTarget& object,
    const std::array<FingerAssignment, kNumFingers>& assignment) {
  const double dt = std::max(0.0, frame.t - last_t_);
  last_t_ = frame.t;
  UpdateContacts(frame);

  // position planner: this cycle's desired motion and the pose error, both as eq. (1)-(2)
  Pose m_ff = Pose::Identity(), m_fb = Pose::Identity();
  Vec3 resultant = Vec3::Zero();
  if (object.active) {
    m_ff =
        position_planner_.LimitStep(PositionPlanner::ObjectMotion(object.previous, object.target));
    m_fb = position_planner_.Feedback(object.estimate, object.target);
    const Vec3 e = object.target.translation() - object.estimate.translation();
    // the inferred load: the integral (what holding the object has needed), low-passed; the
    // bound on the resultant follows it with a margin, from max_resultant up to max_force
    const double w = config_.load_time > 0 ? std::min(1.0, dt / config_.load_time) : 1.0;
    load_ += w * (resultant_integral_ - load_);
    const double bound =
        std::min(config_.force.max_force,
                 std::max(config_.max_resultant, config_.resultant_margin * load_.norm()));
    resultant_integral_ += config_.resultant_i * dt * e;
    if (resultant_integral_.norm() > bound)
      resultant_integral_ *= bound / resultant_integral_.norm();
    resultant = config_.resultant_p * e + resultant_integral_;
    if (resultant.norm() > bound) resultant *= bound / resultant.norm();
  } else {
    resultant_integral_.setZero();
    load_.setZero();
  }

  LocalOutput out;
  std::array<int, kNumFingers> slot;
  out.plan = PlanForces(frame, assignment, resultant, &slot);

  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const FingerAssignment& a = assignment[i];
    FingerLawState& s = state_[i];
    FingerOutput& fo = out.finger[i];
    fo.law = a.law;
    const TactileReading& tac = frame.tactile[i];
    const double f_meas = tac.in_contact ? tac.force : 0.0;

    // force direction: planned through the centroid, else the normal estimate, else the last
    Vec3 u = direction_[i];
    double f_des = a.force;
    if (slot[i] >= 0 && out.plan.valid) {
      u = out.plan.direction[slot[i]];
      f_des = out.plan.magnitude[slot[i]];
    }
    if (a.law == PrimitiveKind::kHybrid) {
      if (!normal_[i].isZero()) u = normal_[i];
      f_des = a.force;
    }
    if (u.isZero()) u = normal_[i];
    if (f_des < 0) f_des = config_.force.grip_force;

    if (a.law != law_[i]) {
      if (a.law == PrimitiveKind::kPosition) composite_.StartPosition(&s, tip_[i]);
      if (a.law == PrimitiveKind::kComposite || a.law == PrimitiveKind::kHybrid)
        composite_.StartForce(&s, tip_[i], u, f_des, f_meas);
      law_[i] = a.law;
    }

    switch (a.law) {
      case PrimitiveKind::kNone:
        s.x_cmd = model_.TipPosition(f, HandModel::Slice(q_des_, f));
        break;
      case PrimitiveKind::kPosition:
        composite_.Position(&s, a.goal, dt);
        break;
      case PrimitiveKind::kComposite: {
        Vec3 dp_ff = Vec3::Zero(), dp_fb = Vec3::Zero();
        if (object.active && a.manipulating) {
          const Vec3 p = tac.in_contact ? tac.point : tip_[i];
          dp_ff = PositionPlanner::Displacement(object.estimate, m_ff, p);
          dp_fb = PositionPlanner::Displacement(object.estimate, m_fb, p);
        }
        composite_.Composite(&s, tip_[i], dp_ff, dp_fb, u, f_des, f_meas, dt);
        fo.direction = u;
        fo.force_desired = f_des;
        break;
      }
      case PrimitiveKind::kHybrid:
        composite_.Hybrid(&s, tip_[i], a.goal, u, f_des, f_meas, dt);
        fo.direction = u;
        fo.force_desired = f_des;
        break;
    }
    if (!u.isZero()) direction_[i] = u;
    fo.x_cmd = s.x_cmd;

    if (a.law != PrimitiveKind::kNone) {
      const IkResult r =
          ik_.Solve(f, s.x_cmd, HandModel::Slice(q_des_, f), HandModel::Slice(posture_, f));
      HandModel::Place(f, r.q, &q_des_);
      fo.ik_residual = r.residual;
    }
  }
  out.q_desired = q_des_;
  return out;
}

}  // namespace inhand
