#include "core/control/local_controller.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/control/contact_slip.h"
#include "core/control/moment_balance.h"

namespace inhand {

LocalManipulationController::LocalManipulationController(const HandModel& model,
                                                         const LocalControllerConfig& config)
    : model_(model),
      config_(config),
      position_planner_(config.position),
      force_planner_(config.force),
      grip_solver_(GripSolverConfig{.mu = config.force.mu_min / config.force.friction_margin,
                                    .edges = config.grip_edges,
                                    .min_force = config.force.min_force,
                                    .max_force = config.force.max_force}),
      composite_(config.composite),
      ik_(model_, config.ik),
      estimator_(config.estimator) {}

void LocalManipulationController::Reset(const SensorFrame& frame) {
  q_des_ = frame.q.cwiseMax(model_.Lower()).cwiseMin(model_.Upper());
  posture_ = q_servo_ = q_des_;
  tangent_offset_.fill(Vec3::Zero());
  last_t_ = frame.t;
  estimator_.Reset();
  resultant_integral_ = load_ = velocity_ = Vec3::Zero();
  load_ratio_ = 0.0;
  force_bound_.fill(-1.0);
  undelivered_ = bound_undelivered_ = Vec3::Zero();
  gripping_.fill(false);
  rigid_.fill(false);
  leans_.fill(false);
  was_carrying_.fill(false);
  grip_set_ = 0;
  tip_point_valid_.fill(false);
  pad_point_valid_.fill(false);
  contact_sigma_.fill(0.0);
  kinematics_valid_ = false;
  distal_valid_.fill(false);
  slip_speed_.fill(0.0);
  slip_.fill(1.0);
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    tip_[i] = model_.TipPosition(f, HandModel::Slice(frame.q, f));
    state_[i] = FingerLawState{};
    state_[i].x_ref = state_[i].x_cmd = model_.TipPosition(f, HandModel::Slice(q_des_, f));
    law_[i] = PrimitiveKind::kNone;
    contact_[i] = tip_[i];
    normal_[i] = direction_[i] = Vec3::Zero();
    contact_time_[i] = -1e300;
    planned_force_[i] = 0.0;
  }
}

void LocalManipulationController::UpdateKinematics(const JointVector& q) {
  if (kinematics_valid_ && q == kinematics_q_) return;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    frames_[i] = model_.Frames(f, HandModel::Slice(q, f));
    jacobian_[i] = model_.Jacobian(f, frames_[i]);
  }
  kinematics_q_ = q;
  kinematics_valid_ = true;
}

double PadWalkGain(double normal_rate, double point_sigma, double tip_radius, double dt) {
  if (!(normal_rate > 0 && point_sigma > 0 && dt > 0 && tip_radius > 0)) return 1.0;
  const double q = std::pow(normal_rate * dt, 2);
  const double r = std::pow(point_sigma / tip_radius, 2);
  return std::min(1.0, (-q + std::sqrt(q * q + 4 * q * r)) / (2 * r));
}

double NormalFilterWeight(double normal_filter, double normal_rate, double point_sigma,
                          double tip_radius, double dt) {
  // normal_filter <= 1, so the exact sensor's gain 1 leaves it as it is
  return std::min(normal_filter, PadWalkGain(normal_rate, point_sigma, tip_radius, dt));
}

// link_lean's test: the distal joint d no farther from the contact's tangent plane than the tip
// centre c, i.e. (c - d)·n < 0 with n the sensed normal into the object
bool LocalManipulationController::LinkLeans(const SensorFrame& frame, int i) const {
  return frame.tactile[i].in_contact && !normal_[i].isZero() &&
         (tip_[i] - frames_[i][kJointsPerFinger - 1].translation()).dot(normal_[i]) < 0.0;
}

void LocalManipulationController::UpdateContacts(const SensorFrame& frame, double dt) {
  UpdateKinematics(frame.q);
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    tip_[i] = frames_[i][kJointsPerFinger].translation();
    const TactileReading& tac = frame.tactile[i];
    if (!tac.in_contact) {
      pad_point_valid_[i] = false;
      continue;
    }
    const double w = NormalFilterWeight(config_.normal_filter, config_.normal_rate, tac.point_sigma,
                                        model_.tip_radius(f), dt);
    // the contact point: the sample where it is exact, else filtered on the pad (point_filter)
    const double g = config_.point_filter ? PadWalkGain(config_.normal_rate, tac.point_sigma,
                                                        model_.tip_radius(f), dt)
                                          : 1.0;
    contact_sigma_[i] = tac.point_sigma * (g < 1.0 ? std::sqrt(g / (2.0 - g)) : 1.0);
    if (g >= 1.0) {
      contact_[i] = tac.point;
      pad_point_valid_[i] = false;
    } else {
      const Pose& tip = frames_[i][kJointsPerFinger];
      const Vec3 sample = tip.inverse() * tac.point;
      pad_point_[i] =
          pad_point_valid_[i] ? Vec3(pad_point_[i] + g * (sample - pad_point_[i])) : sample;
      pad_point_valid_[i] = true;
      contact_[i] = tip * pad_point_[i];
    }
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

void LocalManipulationController::UpdateSlip(const SensorFrame& frame, double dt) {
  if (config_.slip_speed <= 0) return;
  const double w =
      config_.slip_filter_time > 0 ? std::min(1.0, dt / config_.slip_filter_time) : 1.0;
  const double relax =
      config_.slip_relax_time > 0 ? std::min(1.0, dt / config_.slip_relax_time) : 1.0;
  std::array<Pose, kNumFingers> tips;
  std::array<bool, kNumFingers> grip{};
  SlipContacts contacts;
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const TactileReading& tac = frame.tactile[i];
    // only a grip contact slips in the sense of G1 (an explorer slides on purpose)
    grip[i] = tac.in_contact && law_[i] == PrimitiveKind::kComposite;
    if (!grip[i]) continue;
    tips[i] = frames_[i][kJointsPerFinger];
    if (!tip_point_valid_[i]) continue;
    contacts.use[i] = true;
    contacts.before[i] = slip_point_[i];
    contacts.after[i] = tips[i] * tip_point_[i];
    contacts.normal[i] = normal_[i];
  }
  // relative: the slide against the motion the other contacts fit (contact_slip.h)
  const SlipEstimate relative =
      config_.slip_relative && dt > 0 ? ContactSlip(contacts) : SlipEstimate{};
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const TactileReading& tac = frame.tactile[i];
    if (!grip[i]) {
      tip_point_valid_[i] = false;
      slip_speed_[i] = 0.0;
      slip_[i] += relax * (1.0 - slip_[i]);
      continue;
    }
    const Vec3 local = tips[i].inverse() * tac.point;
    if (tip_point_valid_[i] && dt > 0) {
      // the contact point's run over the fingertip, or its slide on the object
      const double run = config_.slip_relative
                             ? (relative.valid[i] ? relative.slide[i].norm() : 0.0)
                             : (local - tip_point_[i]).norm();
      slip_speed_[i] += w * (run / dt - slip_speed_[i]);
    }
    tip_point_[i] = local;
    slip_point_[i] = tac.point;
    tip_point_valid_[i] = true;
    if (slip_speed_[i] > config_.slip_speed)
      slip_[i] = std::min(config_.max_slip, slip_[i] + config_.slip_rise * dt);
    else
      slip_[i] += relax * (1.0 - slip_[i]);
  }
}

void LocalManipulationController::UpdateVelocity(
    const SensorFrame& frame, const std::array<FingerAssignment, kNumFingers>& assignment,
    double dt) {
  // the object's unexpected velocity from the grip tips that touched it last tick and still
  // do: a tip in sticking contact moves with the object, so its displacement less the one it
  // was commanded (the planned object motion at its contact, eq. 2) is the object's motion
  // nobody asked for (a released weight sagging, a push; and a correction of the pose error,
  // which the damping then slows down like a D term on that error); v is only read by that
  // damping, so without it (resultant_d 0, the default) nothing is computed
  if (dt <= 0 || config_.resultant_d <= 0) return;
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int i = 0; i < kNumFingers; ++i) {
    if (!gripping_[i] || assignment[i].law != PrimitiveKind::kComposite ||
        !frame.tactile[i].in_contact)
      continue;
    sum += tip_[i] - tip_last_[i] - commanded_[i];
    ++n;
  }
  const Vec3 sample = n > 0 ? Vec3(sum / (n * dt)) : Vec3::Zero();
  const double w = config_.velocity_time > 0 ? std::min(1.0, dt / config_.velocity_time) : 1.0;
  velocity_ += w * (sample - velocity_);
}

bool LocalManipulationController::UpdateEstimate(const SensorFrame& frame) {
  std::array<bool, kNumFingers> grip{};
  std::array<Vec3, kNumFingers> points{};
  for (int i = 0; i < kNumFingers; ++i) {
    grip[i] = law_[i] == PrimitiveKind::kComposite && frame.tactile[i].in_contact;
    points[i] = frame.tactile[i].point;
  }
  const PoseEstimatorConfig& e = estimator_.config();
  if (!e.tactile || !e.rolling) return estimator_.Update(frame.object, grip, points);
  // the fingertip frames (forward kinematics) only where the rolling fit reads them
  UpdateKinematics(frame.q);
  PoseEstimator::Tips tips;
  for (int i = 0; i < kNumFingers; ++i) tips[i] = frames_[i][kJointsPerFinger];
  return estimator_.Update(frame.object, grip, points, tips);
}

double LocalManipulationController::ForceBound(Finger f, const SensorFrame& frame) const {
  const int i = Index(f);
  if (normal_[i].isZero()) return -1.0;
  const FingerBound b =
      FingerForceBound(model_, f, HandModel::Slice(frame.q, f), contact_[i], normal_[i],
                       config_.force.mu_min / config_.force.friction_margin, config_.servo.kp,
                       config_.composite.max_force_offset);
  const double v = b.Value(config_.finger_bound);
  return std::isfinite(v) ? v : -1.0;
}

ForcePlan LocalManipulationController::PlanForces(
    const SensorFrame& frame, const std::array<FingerAssignment, kNumFingers>& assignment,
    const Vec3& resultant, std::array<int, kNumFingers>* slot) {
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
    if (config_.normal_directions || config_.grip_solver) c.direction = normal_[i];
    c.slip = slip_[i];
    c.point_sigma = contact_sigma_[i];
    if (config_.grip_stick > 0 && contact_sigma_[i] > 0 && planned_force_[i] > 0)
      c.stick = config_.grip_stick * std::min(1.0, planned_force_[i] / config_.force.max_force);
    force_bound_[i] = -1.0;
    if (config_.finger_bound > 0 && c.fixed_force < 0)
      c.max_force = force_bound_[i] = ForceBound(f, frame);
    (*slot)[i] = static_cast<int>(contacts.size());
    contacts.push_back(c);
  }
  ForcePlan plan = PlanContacts(contacts, resultant, *slot);
  if (config_.finger_bound <= 0 || !plan.valid) return plan;
  // the part of the resultant the fingers at their bounds leave undelivered: what the plan
  // lacks against the same plan without the bounds (finger_bound_windup)
  bool binding = false;
  for (std::size_t k = 0; k < contacts.size(); ++k)
    binding |= contacts[k].max_force >= 0 && plan.magnitude[k] >= contacts[k].max_force - 1e-6;
  bound_undelivered_.setZero();
  if (!binding) return plan;
  for (PlannedContact& c : contacts) c.max_force = -1.0;
  const ForcePlan free = PlanContacts(contacts, resultant, *slot);
  if (free.valid) {
    const Vec3 e = plan.undelivered - free.undelivered;
    if (e.dot(plan.undelivered) > 0) bound_undelivered_ = e;
  }
  return plan;
}

ForcePlan LocalManipulationController::PlanContacts(
    std::vector<PlannedContact> contacts, const Vec3& resultant,
    const std::array<int, kNumFingers>& slot) const {
  if (config_.grip_solver) {
    const ForcePlan plan = SolveGrip(contacts, resultant);
    if (plan.valid) return plan;
  }
  if (config_.normal_directions && config_.balance_moments) {
    // the normal forces the last plan pressed with (a new contact: the grip level)
    std::vector<BalanceContact> balance(contacts.size());
    for (Finger f : kAllFingers) {
      const int i = Index(f), k = slot[i];
      if (k < 0) continue;
      const PlannedContact& c = contacts[k];
      balance[k].point = c.point;
      balance[k].normal = c.direction;
      balance[k].adjustable = c.fixed_force < 0;
      balance[k].force = c.fixed_force >= 0      ? c.fixed_force
                         : planned_force_[i] > 0 ? planned_force_[i]
                                                 : config_.force.grip_force;
    }
    Vec3 load = Vec3::Zero();
    if (config_.balance_load) {
      load = resultant;
      for (const BalanceContact& c : balance) load -= c.force * c.normal;
    }
    const std::vector<Vec3> u =
        BalanceMoments(balance, estimator_.pose().translation(),
                       config_.force.mu_min / config_.force.friction_margin, load);
    for (std::size_t k = 0; k < contacts.size(); ++k)
      if (balance[k].adjustable) contacts[k].direction = u[k];
  }
  return force_planner_.Plan(contacts, resultant);
}

ForcePlan LocalManipulationController::SolveGrip(const std::vector<PlannedContact>& contacts,
                                                 const Vec3& resultant) const {
  ForcePlan plan;
  // the floor follows the load (LocalControllerConfig::load_floor) and the slip seen at the
  // contact (s_i): two reasons for the same floor, the larger counts
  const double floor =
      config_.load_floor > 0 ? std::pow(std::max(1.0, load_ratio_), config_.load_floor) : 1.0;
  std::vector<GripContact> grip(contacts.size());
  int adjustable = 0;
  double slip = 0.0, sigma = 0.0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const PlannedContact& c = contacts[k];
    grip[k].point = c.point;
    grip[k].normal = c.direction;
    grip[k].fixed_force = c.fixed_force;
    grip[k].min_force = config_.force.min_force * std::max(c.slip, floor);
    grip[k].max_normal = c.max_force;
    grip[k].stick = c.stick;
    if (c.fixed_force < 0) {
      ++adjustable;
      slip += c.slip;
      sigma += c.point_sigma;
    }
  }
  if (adjustable < 2) return plan;
  plan.centroid = GripSolver::Centroid(grip);
  // the load acts at the object: its moment about the centroid the solver balances about
  const Vec3 moment = (estimator_.pose().translation() - plan.centroid).cross(resultant);
  plan.grip_level = config_.force.grip_force * slip / adjustable;
  const double band = config_.moment_band ? plan.grip_level * sigma : 0.0;
  const GripSolution s = grip_solver_.Solve(grip, resultant, moment, plan.grip_level, band);
  plan.direction.resize(contacts.size());
  plan.magnitude.resize(contacts.size());
  plan.friction_load = resultant;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Vec3& f = s.force[k];
    const Vec3 n = f.dot(grip[k].normal) > 0 ? grip[k].normal : Vec3(f.normalized());
    // the finger pushes along the planned force; its sensor reads the normal part
    plan.direction[k] = f.norm() > 1e-9 ? Vec3(f.normalized()) : n;
    plan.magnitude[k] = s.normal[k];
    plan.resultant_force += f;
    plan.resultant_moment += (contacts[k].point - plan.centroid).cross(f);
    plan.friction_load -= s.normal[k] * n;
  }
  if (s.residual_force > grip_solver_.config().tolerance)
    plan.undelivered = resultant - plan.resultant_force;
  plan.saturated = !s.feasible;
  plan.valid = true;
  return plan;
}

void LocalManipulationController::TangentialErrors(
    const SensorFrame& frame, const std::array<FingerAssignment, kNumFingers>& assignment,
    const ForcePlan& plan, const std::array<int, kNumFingers>& slot,
    std::array<bool, kNumFingers>* active, std::array<Vec3, kNumFingers>* error) const {
  std::array<Vec3, kNumFingers> point{};
  for (Finger f : kAllFingers) {
    const int i = Index(f), k = slot[i];
    const TactileReading& tac = frame.tactile[i];
    const Vec3& n = normal_[i];
    if (k < 0 || assignment[i].law != PrimitiveKind::kComposite || !tac.in_contact || n.isZero())
      continue;
    const Vec3& u = plan.direction[k];
    if (u.dot(n) <= 0.1) continue;
    // the planned force on the object: its normal part is what the sensor is to read
    const Vec3 planned = plan.magnitude[k] / u.dot(n) * u;
    const Vec3 estimate =
        ServoContactForce(model_, f, HandModel::Slice(frame.q, f), HandModel::Slice(q_servo_, f),
                          config_.servo.kp, contact_[i]);
    (*error)[i] = TangentialError(planned, estimate, n);
    point[i] = contact_[i];
    (*active)[i] = true;
  }
  RemoveTangentialWrench(config_.tangential_part, estimator_.pose().translation(), point, normal_,
                         *active, error);
}

ResultantReach LocalManipulationController::Reach(
    const SensorFrame& frame, const std::array<FingerAssignment, kNumFingers>& assignment) const {
  // the planned grip contacts touching now, their sensed normals and forces
  std::vector<Vec3> normals;
  std::vector<double> forces;
  for (int i = 0; i < kNumFingers; ++i) {
    const TactileReading& tac = frame.tactile[i];
    if (assignment[i].law != PrimitiveKind::kComposite || assignment[i].force >= 0 ||
        !tac.in_contact || normal_[i].isZero())
      continue;
    normals.push_back(normal_[i]);
    forces.push_back(tac.force);
  }
  return NormalReach(normals, forces, config_.force.mu_min / config_.force.friction_margin,
                     config_.resultant_span, config_.span_friction);
}

void LocalManipulationController::UpdateLoadRatio(
    const SensorFrame& frame, const std::array<FingerAssignment, kNumFingers>& assignment) {
  // C = μ n g: the friction the light grip (n planned contacts at grip_force) can carry in the
  // assumed cone; ρ = |L| / C (LocalControllerConfig::load_floor)
  load_ratio_ = 0.0;
  if (config_.load_floor <= 0) return;
  int n = 0;
  for (int i = 0; i < kNumFingers; ++i)
    n += assignment[i].law == PrimitiveKind::kComposite && assignment[i].force < 0 &&
         frame.t - contact_time_[i] <= config_.max_lost_time;
  const double capacity =
      config_.force.mu_min / config_.force.friction_margin * n * config_.force.grip_force;
  if (n >= 2 && capacity > 0) load_ratio_ = load_.norm() / capacity;
}

double LocalManipulationController::ServoStiffness(const TipJacobian& J, const Vec3& u) const {
  if (config_.servo.kp <= 0 || u.isZero()) return 0.0;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(J * J.transpose());
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return 0.0;
  const double compliance = u.dot(ldlt.solve(u));  // u^T (J J^T)^-1 u
  return compliance > 0 ? config_.servo.kp * compliance : 0.0;
}

LocalOutput LocalManipulationController::Step(
    const SensorFrame& frame, const ObjectTarget& object,
    const std::array<FingerAssignment, kNumFingers>& assignment) {
  const double dt = std::max(0.0, frame.t - last_t_);
  last_t_ = frame.t;
  // the grip's fingers by role: one leaving it (a regrasp) ends the grasp the estimator's
  // carry bias was learned on (fingers joining it at the grasp keep it: nothing learned yet)
  int grip_set = 0;
  for (int i = 0; i < kNumFingers; ++i)
    if (assignment[i].law == PrimitiveKind::kComposite) grip_set |= 1 << i;
  if (grip_set_ & ~grip_set) estimator_.ForgetCarryBias();
  grip_set_ = grip_set;
  UpdateContacts(frame, dt);
  UpdateVelocity(frame, assignment, dt);
  UpdateSlip(frame, dt);

  // position planner: this cycle's desired motion and the pose error, both as eq. (1)-(2)
  Pose m_ff = Pose::Identity(), m_fb = Pose::Identity();
  Vec3 resultant = Vec3::Zero();
  if (object.active) {
    m_ff =
        position_planner_.LimitStep(PositionPlanner::ObjectMotion(object.previous, object.target));
    m_fb = position_planner_.Feedback(object.estimate, object.target, object.axis,
                                      object.off_axis_gain);
    const Vec3 e = object.target.translation() - object.estimate.translation();
    // the translation feedback's noise deadband (LocalControllerConfig::noise_deadband)
    const double s = config_.noise_deadband * estimator_.position_noise().norm();
    if (s > 0) m_fb.translation() *= e.squaredNorm() / (e.squaredNorm() + s * s);
    // the inferred load: the integral (what holding the object has needed), low-passed; the
    // bound on the resultant follows it with a margin, from max_resultant up to max_force
    const double w = config_.load_time > 0 ? std::min(1.0, dt / config_.load_time) : 1.0;
    load_ += w * (resultant_integral_ - load_);
    UpdateLoadRatio(frame, assignment);
    const double bound =
        std::min(config_.force.max_force,
                 std::max(config_.max_resultant, config_.resultant_margin * load_.norm()));
    // load take-up: damping of the object's unexpected motion, taken over by the integral
    const Vec3 damping = -config_.resultant_d * velocity_;
    const Vec3 step = config_.resultant_i * dt * e;
    const Vec3 uptake =
        config_.uptake_time > 0 ? Vec3((dt / config_.uptake_time) * damping) : Vec3::Zero();
    resultant_integral_ += step;
    resultant_integral_ += uptake;
    if (config_.finger_bound > 0 && config_.finger_bound_windup > 0 && !undelivered_.isZero()) {
      // anti-windup (finger_bound_windup): no further integration along what the last plan
      // could not deliver, and that part taken back out
      const Vec3 d = undelivered_.normalized();
      resultant_integral_ -= std::max(0.0, (step + uptake).dot(d)) * d +
                             std::min(1.0, dt / config_.finger_bound_windup) * undelivered_;
    }
    if (resultant_integral_.norm() > bound)
      resultant_integral_ *= bound / resultant_integral_.norm();
    // anti-windup (resultant_span): the integral keeps only what the grip normals reach or
    // the grip's friction can give, and so does the resultant
    ResultantReach reach;
    if (config_.resultant_span > 0) {
      reach = Reach(frame, assignment);
      resultant_integral_ = reach.Clamp(resultant_integral_);
    }
    resultant = config_.resultant_p * e + resultant_integral_ + damping;
    if (resultant.norm() > bound) resultant *= bound / resultant.norm();
    if (config_.resultant_span > 0) resultant = reach.Clamp(resultant);
  } else {
    resultant_integral_.setZero();
    load_.setZero();
    load_ratio_ = 0.0;
  }

  LocalOutput out;
  std::array<int, kNumFingers> slot;
  out.plan = PlanForces(frame, assignment, resultant, &slot);
  if (config_.finger_bound > 0) undelivered_ = out.plan.valid ? bound_undelivered_ : Vec3::Zero();
  std::array<bool, kNumFingers> tangential{};
  std::array<Vec3, kNumFingers> tangent_error{};
  // the release relief runs the loop only before the hand has an object target
  const bool relief_over = config_.tangential_grasp_only && object.active;
  if (config_.tangential_gain > 0 && config_.servo.kp > 0 && out.plan.valid && !relief_over)
    TangentialErrors(frame, assignment, out.plan, slot, &tangential, &tangent_error);

  // the grip fingers carrying the object's motion this tick (composite, target active,
  // manipulating); link_lean looks at each one's last link as the grasp starts carrying (no
  // finger carried last tick; not a finger rejoining after a replan), and one that leans over
  // its contact's tangent plane latches every grip finger until its manipulation ends
  std::array<bool, kNumFingers> carries{};
  const bool grasp_starts =
      std::none_of(was_carrying_.begin(), was_carrying_.end(), [](bool c) { return c; });
  bool leaned = false;
  for (int i = 0; i < kNumFingers; ++i) {
    const FingerAssignment& a = assignment[i];
    carries[i] = a.law == PrimitiveKind::kComposite && object.active && a.manipulating;
    leans_[i] =
        carries[i] &&
        (was_carrying_[i] ? leans_[i] : grasp_starts && config_.link_lean && LinkLeans(frame, i));
    was_carrying_[i] = carries[i];
    leaned = leaned || leans_[i];
  }
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const FingerAssignment& a = assignment[i];
    FingerLawState& s = state_[i];
    FingerOutput& fo = out.finger[i];
    fo.law = a.law;
    const TactileReading& tac = frame.tactile[i];
    const double f_meas = tac.in_contact ? tac.force : 0.0;
    // link_reaction latches a carrying finger from its link skin's touch on, link_lean every
    // one from the start (this finger moves with the object); both clear when it stops
    const bool moving = carries[i];
    rigid_[i] = moving && (rigid_[i] || leaned ||
                           (config_.link_reaction && frame.link_tactile[i].in_contact));

    // force direction: planned through the centroid, else the normal estimate, else the last
    Vec3 u = direction_[i];
    double f_des = a.force;
    if (slot[i] >= 0 && out.plan.valid) {
      u = out.plan.direction[slot[i]];
      f_des = out.plan.magnitude[slot[i]];
    }
    {
      const double planned = slot[i] >= 0 && out.plan.valid ? f_des : 0.0;
      // with load rows the directions depend on the forces they are planned for, and taking
      // the last plan's forces as they are alternates between two plans every tick (F, R
      // 1.4 <-> 1.95 N, M 1.5 <-> 0.65 N at 250 g): the balance reads their mean instead
      planned_force_[i] = config_.balance_load && planned > 0 && planned_force_[i] > 0
                              ? 0.5 * (planned_force_[i] + planned)
                              : planned;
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
        composite_.StartForce(&s, tip_[i], u, f_des, f_meas,
                              a.law == PrimitiveKind::kHybrid && config_.servo_release
                                  ? ServoStiffness(jacobian_[i], u)
                                  : 0.0);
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
        if (moving) {
          // the moved point: the contact, or towards the tip centre (rolling_motion)
          Vec3 p = tac.in_contact ? contact_[i] : tip_[i];
          const double k = rigid_[i] ? 1.0 : config_.rolling_motion;
          if (k > 0) p += k * (tip_[i] - p);
          dp_ff = PositionPlanner::Displacement(object.estimate, m_ff, p);
          dp_fb = PositionPlanner::Displacement(object.estimate, m_fb, p);
        }
        // the tangential loop (servo_force.h): the force channel along the sensed normal, the
        // planned friction by the offset
        const Vec3 channel = tangential[i] ? normal_[i] : u;
        double compliance = 0.0;
        Vec3 push = Vec3::Zero();
        const TipJacobian& J = jacobian_[i];
        if (config_.servo_kp > 0 || config_.stiffness_push > 0) {
          const Vec3 cu = J * (J.transpose() * channel);  // kp x the tip compliance times u
          const double along = channel.dot(cu);
          if (config_.servo_kp > 0) compliance = along / config_.servo_kp;
          if (config_.stiffness_push > 0 && along > 1e-12)
            push = channel + config_.stiffness_push * (cu / along - channel);
        }
        composite_.Composite(&s, tip_[i], dp_ff, dp_fb, channel, f_des, f_meas, dt, compliance,
                             push, object.direction_time);
        if (tangential[i]) {
          tangent_offset_[i] = TangentialForceStep(tangent_offset_[i], tangent_error[i], normal_[i],
                                                   J, config_.servo.kp, config_.tangential_gain, dt,
                                                   config_.tangential_max_offset);
        } else {
          // no plan or no contact: the offset goes at the loop's own rate; after the release
          // relief it stays, fading with the hold time
          const double rate = relief_over && config_.tangential_hold_time > 0
                                  ? 1.0 / config_.tangential_hold_time
                                  : config_.tangential_gain;
          tangent_offset_[i] *= std::max(0.0, 1.0 - rate * dt);
        }
        s.x_cmd += tangent_offset_[i];
        commanded_[i] = dp_ff;  // the object motion this contact was asked to follow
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
    if (a.law != PrimitiveKind::kComposite) tangent_offset_[i].setZero();
    if (!u.isZero()) direction_[i] = u;
    fo.x_cmd = s.x_cmd;
    gripping_[i] = a.law == PrimitiveKind::kComposite && tac.in_contact;
    tip_last_[i] = tip_[i];

    if (a.law != PrimitiveKind::kNone) {
      // link_motion: the distal joint of the last command moved with the object like the contact
      const bool link = (config_.link_motion || rigid_[i]) && moving;
      Vec3 link_target = Vec3::Zero();
      if (link) {
        const FingerJoints q_cmd = HandModel::Slice(q_des_, f);
        const Vec3 d =
            distal_valid_[i] && q_cmd == distal_q_[i] ? distal_[i] : ik_.DistalJoint(f, q_cmd);
        link_target = d + PositionPlanner::Displacement(object.estimate, m_ff, d) +
                      PositionPlanner::Displacement(object.estimate, m_fb, d);
      }
      const IkResult r = ik_.Solve(f, s.x_cmd, HandModel::Slice(q_des_, f),
                                   HandModel::Slice(posture_, f), link ? &link_target : nullptr);
      HandModel::Place(f, r.q, &q_des_);
      distal_q_[i] = r.q;
      distal_[i] = r.distal;
      distal_valid_[i] = true;
      fo.ik_residual = r.residual;
    }
    // the servo feedforward of the explorer's tangential motion (ServoModel); q_des_ stays
    // the IK's own solution (its next seed)
    FingerJoints q_out = HandModel::Slice(q_des_, f);
    const ServoModel& servo = config_.servo;
    if (a.law == PrimitiveKind::kHybrid && config_.servo_feedforward && servo.kp > 0) {
      const FingerJoints q = HandModel::Slice(frame.q, f);
      // the DLS step is linear in the tip motion: one solve for both torques
      q_out += ik_.DlsStep(f, q, servo.damping * s.v_ref + servo.armature * s.a_ref) / servo.kp;
      q_out = q_out.cwiseMax(model_.Lower(f)).cwiseMin(model_.Upper(f));
    }
    HandModel::Place(f, q_out, &out.q_desired);
  }
  q_servo_ = out.q_desired;
  return out;
}

}  // namespace inhand
