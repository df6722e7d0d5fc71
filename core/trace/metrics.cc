#include "core/trace/metrics.h"

#include <cmath>
#include <cstdio>

#include "core/task/phases.h"
#include "core/trace/columns.h"

namespace inhand {
namespace {

using trace::Name;
namespace tc = trace;

// a pad touches the object above this true normal force [N]
constexpr double kTouchForce = 1e-3;
// an explorer's force has settled once it first comes this close to the set one [N] (the
// band of issue 10's acceptance)
constexpr double kSettleBand = 0.03;

double GeodesicAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

}  // namespace

std::string MetricText(const MetricValue& v) {
  if (std::holds_alternative<std::nullptr_t>(v)) return "null";
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const double* d = std::get_if<double>(&v)) return Format("%.6g", *d);
  return std::get<std::string>(v);
}

double MetricNumber(const MetricList& m, const std::string& key) {
  for (const auto& [k, v] : m) {
    if (k != key) continue;
    if (const bool* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
    if (const double* d = std::get_if<double>(&v)) return *d;
  }
  return NAN;
}

MetricsAccumulator::MetricsAccumulator(const std::vector<std::string>& columns, MetricsOptions o)
    : options_(o), columns_(columns) {
  pos_ = Col(Name(tc::Col::kObjPos));
  quat_ = Col(Name(tc::Col::kObjQuat));
  rel_ = Col(Name(tc::Col::kRelRot));
  des_rot_ = Col(Name(tc::Col::kDesRot));
  des_trans_ = Col(Name(tc::Col::kDesTrans));
  active_ = Col(Name(tc::Col::kMotionActive));
  motion_id_ = Col(Name(tc::Col::kMotionId));
  holding_ = Col(Name(tc::Col::kHolding));
  state_ = Col(Name(tc::Col::kState));
  cum_ = Col(Name(tc::Col::kCumRot));
  other_ = Col(Name(tc::Col::kOtherContacts));
  phase_ = Col(Name(tc::Col::kPhase));
  fault_ = Col(Name(tc::Col::kFault));
  pending_ = Col(Name(tc::Col::kPending));
  for (Finger f : kAllFingers) {
    force_true_[Index(f)] = Col(Name(tc::Col::kForceTrue, f));
    force_des_[Index(f)] = Col(Name(tc::Col::kForceDes, f));
    role_[Index(f)] = Col(Name(tc::Col::kRole, f));
    point_true_[Index(f)] = Col(Name(tc::Col::kPointTrue, f));
  }
}

int MetricsAccumulator::Col(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

double MetricsAccumulator::Time(double t) const {
  // k dt, written as k / (1 / dt) where that is a whole number, so 7.692 prints as 7.692
  const double dt = options_.timestep;
  if (dt <= 0) return t;
  const double k = std::round(t / dt), per_second = std::round(1.0 / dt);
  return std::abs(per_second * dt - 1.0) < 1e-9 ? k / per_second : k * dt;
}

double OffAxisAngle(const Quat& rotation, const Vec3& axis) {
  // swing-twist: rotation = swing * twist, twist about `axis`; the swing is what no rotation
  // about the axis explains. Path-independent, unlike the integrated angular velocity's
  // off-axis part, which a wobble while turning leaves non-zero where the orientation is exact
  const Vec3 v(rotation.x(), rotation.y(), rotation.z());
  const Vec3 p = axis * axis.dot(v);
  Quat twist(rotation.w(), p.x(), p.y(), p.z());
  if (twist.norm() < 1e-12) return M_PI;  // a half turn about an axis at right angles
  twist.normalize();
  const Quat swing = rotation * twist.conjugate();
  return 2.0 * std::acos(std::min(1.0, std::abs(swing.w())));
}

void MetricsAccumulator::Add(const std::vector<double>& r) {
  const double t = r[t_];
  if (rows_ == 0) t_first_ = t;
  t_last_ = t;
  ++rows_;
  const Vec3 pos = pos_ >= 0 ? Vec3(r[pos_], r[pos_ + 1], r[pos_ + 2]) : Vec3::Zero();
  const Quat q = quat_ >= 0 ? Quat(r[quat_], r[quat_ + 1], r[quat_ + 2], r[quat_ + 3]).normalized()
                            : Quat::Identity();

  // release and drop
  const bool holding = holding_ >= 0 && r[holding_] > 0.5;
  if (!holding && !released_) {
    released_ = true;
    release_time_ = t;
    release_pos_ = pos;
  }
  int touching = 0;
  for (Finger f : kAllFingers)
    if (force_true_[Index(f)] >= 0 && r[force_true_[Index(f)]] > kTouchForce) ++touching;
  if (released_ && !dropped_) {
    max_disp_ = std::max(max_disp_, (pos - release_pos_).norm());
    const double fall = release_pos_.z() - pos.z();
    max_fall_ = std::max(max_fall_, fall);
    few_contacts_since_ = touching >= 2 ? -1 : (few_contacts_since_ < 0 ? t : few_contacts_since_);
    if (fall > options_.drop_height) {
      dropped_ = true;
      drop_at_ = t;
      drop_reason_ = "the object centre fell " + Format("%.1f", 100 * fall) +
                     " cm below its height at the release";
    } else if (few_contacts_since_ >= 0 && t - few_contacts_since_ >= options_.drop_time) {
      dropped_ = true;
      drop_at_ = t;
      drop_reason_ = "fewer than two fingertip pads touched the object for " +
                     Format("%.2g", options_.drop_time) + " s";
    }
  }
  // how the controller's work stands
  const int phase = phase_ >= 0 ? static_cast<int>(std::lround(r[phase_])) : 0;
  if (phase != Code(TaskPhase::kEnd)) working_phase_ = phase;
  last_phase_ = phase;
  if (fault_ >= 0 && fault_code_ == 0 && r[fault_] > 0.5) {
    fault_code_ = static_cast<int>(std::lround(r[fault_]));
    fault_at_ = t;
    fault_phase_ = working_phase_;
  }
  pending_last_ = pending_ >= 0 && r[pending_] > 0.5;
  if (other_ >= 0) max_other_contacts_ = std::max(max_other_contacts_, static_cast<int>(r[other_]));

  // tracking of the desired object motion, from the true pose
  const bool active = active_ >= 0 && r[active_] > 0.5;
  const double motion_id = motion_id_ >= 0 ? r[motion_id_] : 0.0;
  const Vec3 cum = cum_ >= 0 ? Vec3(r[cum_], r[cum_ + 1], r[cum_ + 2]) : Vec3::Zero();
  if (active && (!was_active_ || motion_id != last_motion_id_)) {
    motion_start_pos_ = pos;
    motion_start_cum_ = cum;
    motion_start_q_ = q;
  }
  last_motion_id_ = motion_id;
  if (active && rel_ >= 0 && des_rot_ >= 0 && !dropped_) {
    const Vec3 des(r[des_rot_], r[des_rot_ + 1], r[des_rot_ + 2]);
    const Vec3 act(r[rel_], r[rel_ + 1], r[rel_ + 2]);
    const double e = GeodesicAngle(RotationFromVector(des), RotationFromVector(act));
    rot_sq_ += e * e;
    rot_max_ = std::max(rot_max_, e);
    rot_final_ = e;
    // the commanded axis: of the largest desired rotation; each row's own for its projection
    if (des.norm() > 1e-9) row_axis_ = des.normalized();
    if (des.norm() > peak_des_rot_) {
      peak_des_rot_ = des.norm();
      axis_ = row_axis_;
    }
    des_last_ = des;
    if (period_start_ < 0) {
      period_start_ = t;
      period_start_cum_ = motion_start_cum_;
    }
    period_end_ = t;
    period_end_cum_ = cum;
    if (!row_axis_.isZero()) {
      const Vec3 turned = cum - motion_start_cum_;
      const double about = row_axis_.dot(turned);
      peak_about_ = std::abs(about) > std::abs(peak_about_) ? about : peak_about_;
      off_axis_ = OffAxisAngle(q * motion_start_q_.conjugate(), row_axis_);
      max_off_axis_ = std::max(max_off_axis_, off_axis_);
    }
    const Vec3 dtr =
        des_trans_ >= 0 ? Vec3(r[des_trans_], r[des_trans_ + 1], r[des_trans_ + 2]) : Vec3::Zero();
    const double pe = (pos - (motion_start_pos_ + dtr)).norm();
    pos_sq_ += pe * pe;
    pos_max_ = std::max(pos_max_, pe);
    pos_final_ = pe;
    ++active_rows_;
  }
  was_active_ = active;

  // forces against the desired ones, by role
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    if (force_true_[i] < 0 || force_des_[i] < 0 || role_[i] < 0 || !released_ || dropped_) continue;
    const double err = r[force_true_[i]] - r[force_des_[i]];
    const int role = static_cast<int>(std::lround(r[role_[i]]));
    if (role == static_cast<int>(FingerRole::kGrip) && r[force_des_[i]] > 0) {
      grip_sq_[i] += err * err;
      grip_des_sum_[i] += r[force_des_[i]];
      ++grip_n_[i];
    } else if (role == static_cast<int>(FingerRole::kExplore) && r[force_des_[i]] > 0) {
      explore_sq_[i] += err * err;
      ++explore_n_[i];
      const bool touch = r[force_true_[i]] > kTouchForce;
      if (touch) ++explore_touch_[i];
      if (!exploring_[i]) {
        exploring_[i] = true;
        settled_[i] = false;
        episode_start_[i] = t;
        ++episodes_;
      }
      episode_last_[i] = t;
      if (!settled_[i] && std::abs(err) <= kSettleBand) {
        settled_[i] = true;
        settle_sum_ += t - episode_start_[i];
      }
      if (settled_[i]) {
        settled_sq_[i] += err * err;
        ++settled_n_[i];
        if (touch) ++settled_touch_[i];
      }
      continue;
    }
    // an episode that never settled: all of it was release
    if (exploring_[i] && !settled_[i]) settle_sum_ += episode_last_[i] - episode_start_[i];
    exploring_[i] = false;
  }

  // contact travel on the object, in the object frame
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    if (point_true_[i] < 0 || force_true_[i] < 0) continue;
    if (r[force_true_[i]] <= kTouchForce) {
      had_point_[i] = false;
      continue;
    }
    const Vec3 pw(r[point_true_[i]], r[point_true_[i] + 1], r[point_true_[i] + 2]);
    const Vec3 po = q.conjugate() * (pw - pos);
    if (had_point_[i] && released_ && !dropped_) travel_[i] += (po - last_point_obj_[i]).norm();
    last_point_obj_[i] = po;
    had_point_[i] = true;
  }

  // regrasp FSM states and cumulative rotation
  if (state_ >= 0) {
    const int s = static_cast<int>(std::lround(r[state_]));
    if (s > 0) {
      if (regrasp_start_ < 0) regrasp_start_ = t;
      regrasp_end_ = t;
      if (states_.empty() || states_.back() != s) {
        if (!states_.empty() && states_.back() == 5 && s == 1) ++cycles_;
        states_.push_back(s);
      }
    }
  }
  if (cum_ >= 0 && !dropped_) cum_final_ = cum;  // a dropped object rolling is no manipulation
}

Outcome MetricsAccumulator::outcome() const {
  Outcome o;
  const auto phase_name = [](int p) { return "'" + std::string(PhaseName(p)) + "'"; };
  if (dropped_ && (fault_code_ == 0 || drop_at_ <= fault_at_)) {
    o.status = "dropped";
    o.time = Time(drop_at_);
    o.reason = drop_reason_;
  } else if (fault_code_ != 0) {
    o.status = released_ ? "stuck" : "never_released";
    o.time = Time(fault_at_);
    o.reason = std::string(FaultName(fault_code_)) + " in phase " + phase_name(fault_phase_);
  } else if (!released_) {
    o.status = "never_released";
    o.time = Time(t_last_);
    o.reason = "the human still held the object when the run ended (phase " +
               phase_name(last_phase_) + ")";
  } else if (pending_last_) {
    o.status = "stuck";
    o.time = Time(t_last_);
    o.reason = "the run ended with tasks unfinished (phase " + phase_name(last_phase_) + ")";
  }
  return o;
}

MetricList MetricsAccumulator::Values() const {
  MetricList m;
  const auto time_or_null = [this](double t) -> MetricValue {
    if (t < 0) return nullptr;
    return Time(t);
  };
  const Outcome o = outcome();
  m.emplace_back("outcome.status", o.status);
  m.emplace_back("outcome.time_s", time_or_null(o.time));
  m.emplace_back("outcome.reason", o.reason.empty() ? MetricValue(nullptr) : o.reason);
  m.emplace_back("duration_s", Time(t_last_ - t_first_));
  m.emplace_back("released", released_);
  m.emplace_back("release_time_s", time_or_null(release_time_));
  m.emplace_back("dropped", dropped_);
  m.emplace_back("drop_time_s", time_or_null(drop_at_));
  m.emplace_back("max_displacement_after_release_m", max_disp_);
  m.emplace_back("max_fall_below_release_m", max_fall_);
  m.emplace_back("max_non_pad_contacts", static_cast<double>(max_other_contacts_));
  if (active_rows_) {
    m.emplace_back("orientation.rms_error_rad", std::sqrt(rot_sq_ / active_rows_));
    m.emplace_back("orientation.max_error_rad", rot_max_);
    m.emplace_back("orientation.final_error_rad", rot_final_);
    m.emplace_back("orientation.peak_desired_rad", peak_des_rot_);
    m.emplace_back("orientation.peak_actual_rad",
                   axis_.isZero() ? MetricValue(nullptr) : MetricValue(peak_about_));
    m.emplace_back("position.rms_drift_m", std::sqrt(pos_sq_ / active_rows_));
    m.emplace_back("position.max_drift_m", pos_max_);
    m.emplace_back("position.final_drift_m", pos_final_);
  }
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const std::string p = std::string("fingers.") + Letter(f) + ".";
    if (grip_n_[i]) {
      const double rms = std::sqrt(grip_sq_[i] / grip_n_[i]);
      m.emplace_back(p + "grip_force_rms_error_N", rms);
      m.emplace_back(p + "grip_force_rms_error_rel", rms / (grip_des_sum_[i] / grip_n_[i]));
    }
    if (explore_n_[i]) {
      m.emplace_back(p + "explore_force_rms_error_N", std::sqrt(explore_sq_[i] / explore_n_[i]));
      m.emplace_back(p + "explore_contact_fraction",
                     static_cast<double>(explore_touch_[i]) / explore_n_[i]);
    }
    m.emplace_back(p + "contact_travel_on_object_m", travel_[i]);
  }
  // every exploring finger together: the share of its exploring rows it touched the object,
  // its true force's RMS error about the set one
  size_t explore_n = 0, explore_touch = 0;
  double explore_sq = 0;
  for (int i = 0; i < kNumFingers; ++i) {
    explore_n += explore_n_[i];
    explore_touch += explore_touch_[i];
    explore_sq += explore_sq_[i];
  }
  if (explore_n) {
    m.emplace_back("explore.contact_fraction", static_cast<double>(explore_touch) / explore_n);
    m.emplace_back("explore.force_rms_error_N", std::sqrt(explore_sq / explore_n));
    // the release from the grip force against the rest (sliding, dwell): which of the two the
    // error comes from
    double settle = settle_sum_;
    size_t settled_n = 0, settled_touch = 0;
    double settled_sq = 0;
    for (int i = 0; i < kNumFingers; ++i) {
      if (exploring_[i] && !settled_[i]) settle += episode_last_[i] - episode_start_[i];
      settled_n += settled_n_[i];
      settled_touch += settled_touch_[i];
      settled_sq += settled_sq_[i];
    }
    m.emplace_back("explore.settle_time_s", settle / static_cast<double>(episodes_));
    m.emplace_back("explore.settled_contact_fraction",
                   settled_n ? MetricValue(static_cast<double>(settled_touch) / settled_n)
                             : MetricValue(nullptr));
    m.emplace_back(
        "explore.settled_force_rms_error_N",
        settled_n ? MetricValue(std::sqrt(settled_sq / settled_n)) : MetricValue(nullptr));
  }
  if (cum_ >= 0) {
    // about the commanded axis over the manipulation period; null where nothing was commanded
    const bool axis = !axis_.isZero();
    const auto or_null = [axis](double v) { return axis ? MetricValue(v) : MetricValue(nullptr); };
    const Vec3 turned = period_end_cum_ - period_start_cum_;
    const double about = axis_.dot(turned);
    const double period = period_start_ >= 0 ? period_end_ - period_start_ : 0.0;
    m.emplace_back("rotation.commanded_axis.x", or_null(axis_.x()));
    m.emplace_back("rotation.commanded_axis.y", or_null(axis_.y()));
    m.emplace_back("rotation.commanded_axis.z", or_null(axis_.z()));
    m.emplace_back("rotation.about_axis_rad", or_null(about));
    m.emplace_back("rotation.desired_about_axis_rad", or_null(axis_.dot(des_last_)));
    m.emplace_back("rotation.peak_about_axis_rad", or_null(peak_about_));
    m.emplace_back("rotation.off_axis_final_rad", or_null(off_axis_));
    m.emplace_back("rotation.off_axis_max_rad", or_null(max_off_axis_));
    m.emplace_back("rotation.manipulation_period_s",
                   period_start_ >= 0 ? MetricValue(Time(period)) : MetricValue(nullptr));
    m.emplace_back("rotation.rate_about_axis_rad_per_s",
                   axis && period > 0 ? MetricValue(about / period) : MetricValue(nullptr));
    m.emplace_back("rotation.cumulative_x_rad", cum_final_.x());
    m.emplace_back("rotation.cumulative_y_rad", cum_final_.y());
    m.emplace_back("rotation.cumulative_z_rad", cum_final_.z());
  }
  if (!states_.empty()) {
    m.emplace_back("regrasp.cycles_completed", static_cast<double>(cycles_));
    m.emplace_back("regrasp.duration_s", Time(regrasp_end_ - regrasp_start_));
  }
  return m;
}

std::string MetricsAccumulator::StateSequence() const {
  std::string s;
  for (int st : states_) s += (s.empty() ? "S" : " S") + std::to_string(st);
  return s;
}

}  // namespace inhand
