#include "core/trace/metrics.h"

#include <cmath>

namespace inhand {
namespace {

Eigen::Matrix3d RotationFromVector(const Vec3& v) {
  const double a = v.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, v / a).toRotationMatrix();
}

double GeodesicAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

MetricsAccumulator::MetricsAccumulator(const std::vector<std::string>& columns, MetricsOptions o)
    : options_(o), columns_(columns) {
  pos_ = Col("obj/true/pos/x");
  quat_ = Col("obj/true/quat/w");
  rel_ = Col("obj/true/rel_rot/x");
  des_rot_ = Col("task/des_rot/x");
  des_trans_ = Col("task/des_trans/x");
  active_ = Col("task/motion_active");
  motion_id_ = Col("task/motion_id");
  holding_ = Col("human/holding");
  state_ = Col("task/state");
  cum_ = Col("obj/true/cum_rot/x");
  other_ = Col("contact/other");
  for (Finger f : kAllFingers) {
    const std::string p = std::string("finger/") + Letter(f) + "/";
    force_true_[Index(f)] = Col(p + "force_true");
    force_des_[Index(f)] = Col(p + "force_des");
    role_[Index(f)] = Col(p + "role");
    point_true_[Index(f)] = Col(p + "point_true/x");
  }
}

int MetricsAccumulator::Col(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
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
    if (force_true_[Index(f)] >= 0 && r[force_true_[Index(f)]] > 1e-3) ++touching;
  if (released_ && !dropped_) {
    max_disp_ = std::max(max_disp_, (pos - release_pos_).norm());
    few_contacts_since_ = touching >= 2 ? -1 : (few_contacts_since_ < 0 ? t : few_contacts_since_);
    if ((pos - release_pos_).norm() > options_.drop_distance ||
        (few_contacts_since_ >= 0 && t - few_contacts_since_ >= options_.drop_time)) {
      dropped_ = true;
      drop_at_ = t;
    }
  }
  if (other_ >= 0) max_other_contacts_ = std::max(max_other_contacts_, static_cast<int>(r[other_]));

  // tracking of the desired object motion, from the true pose
  const bool active = active_ >= 0 && r[active_] > 0.5;
  const double motion_id = motion_id_ >= 0 ? r[motion_id_] : 0.0;
  if (active && (!was_active_ || motion_id != last_motion_id_)) motion_start_pos_ = pos;
  last_motion_id_ = motion_id;
  if (active && rel_ >= 0 && des_rot_ >= 0 && !dropped_) {
    const Vec3 des(r[des_rot_], r[des_rot_ + 1], r[des_rot_ + 2]);
    const Vec3 act(r[rel_], r[rel_ + 1], r[rel_ + 2]);
    const double e = GeodesicAngle(RotationFromVector(des), RotationFromVector(act));
    rot_sq_ += e * e;
    rot_max_ = std::max(rot_max_, e);
    rot_final_ = e;
    peak_des_rot_ = std::max(peak_des_rot_, des.norm());
    peak_true_rot_ = std::max(peak_true_rot_, act.norm());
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
    }
  }

  // contact travel on the object, in the object frame
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    if (point_true_[i] < 0 || force_true_[i] < 0) continue;
    if (r[force_true_[i]] <= 1e-3) {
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
  if (cum_ >= 0 && !dropped_) {  // a dropped object rolling on the floor is no manipulation
    cum_final_ = Vec3(r[cum_], r[cum_ + 1], r[cum_ + 2]);
    cum_max_abs_ = cum_max_abs_.cwiseMax(cum_final_.cwiseAbs());
  }
}

std::vector<std::pair<std::string, double>> MetricsAccumulator::Numbers() const {
  std::vector<std::pair<std::string, double>> m;
  m.emplace_back("duration_s", t_last_ - t_first_);
  m.emplace_back("released", released_ ? 1 : 0);
  m.emplace_back("release_time_s", release_time_);
  m.emplace_back("dropped", dropped_ ? 1 : 0);
  m.emplace_back("drop_time_s", drop_at_);
  m.emplace_back("max_displacement_after_release_m", max_disp_);
  m.emplace_back("max_non_pad_contacts", max_other_contacts_);
  if (active_rows_) {
    m.emplace_back("orientation.rms_error_rad", std::sqrt(rot_sq_ / active_rows_));
    m.emplace_back("orientation.max_error_rad", rot_max_);
    m.emplace_back("orientation.final_error_rad", rot_final_);
    m.emplace_back("orientation.peak_desired_rad", peak_des_rot_);
    m.emplace_back("orientation.peak_actual_rad", peak_true_rot_);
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
    if (explore_n_[i])
      m.emplace_back(p + "explore_force_rms_error_N", std::sqrt(explore_sq_[i] / explore_n_[i]));
    m.emplace_back(p + "contact_travel_on_object_m", travel_[i]);
  }
  if (cum_ >= 0) {
    m.emplace_back("rotation.cumulative_x_rad", cum_final_.x());
    m.emplace_back("rotation.cumulative_y_rad", cum_final_.y());
    m.emplace_back("rotation.cumulative_z_rad", cum_final_.z());
  }
  if (!states_.empty()) {
    m.emplace_back("regrasp.cycles_completed", cycles_);
    const double span = regrasp_end_ - regrasp_start_;
    if (span > 0 && cum_ >= 0) {
      m.emplace_back("regrasp.rate_x_rad_per_s", cum_final_.x() / span);
      m.emplace_back("regrasp.duration_s", span);
    }
  }
  return m;
}

std::string MetricsAccumulator::StateSequence() const {
  std::string s;
  for (int st : states_) s += (s.empty() ? "S" : " S") + std::to_string(st);
  return s;
}

}  // namespace inhand
