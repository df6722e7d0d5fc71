// Manipulation metrics from ground truth in a trace, never from what the controller believed:
// fed one trace row at a time (bounded memory) during a run, or from a trace file afterwards;
// both give the same numbers. Columns found by core/trace/columns.h (COLUMNS.md).
//
// The run's outcome, first of all:
//   dropped         the object centre fell `drop_height` below its height at the release, or
//                   fewer than two fingertip pads touched it for `drop_time`, after the release
//   never_released  the human still held the object at the end (a grasp that never became
//                   stable, a grasp or release timeout)
//   stuck           a task or an auto-replan episode ran past its timeout
//                   (task/fault), or the run ended with the controller's tasks unfinished
//   ok              none of these
// whichever happened first; with the time [s] and a reason in words.
//
// Rotations are measured about the commanded axis (the direction of the largest desired
// rotation, task/des_rot), from the integrated true rotation (obj/true/cum_rot, unwrapped), over
// the manipulation period (the rows with task/motion_active set).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/common/types.h"

namespace inhand {

// one value of metrics.json: null (no value), true/false, a number or text
using MetricValue = std::variant<std::nullptr_t, bool, double, std::string>;
using MetricList = std::vector<std::pair<std::string, MetricValue>>;
// "null", "true", "0.0029", the text
std::string MetricText(const MetricValue& v);
// the number of a metric (true 1, false 0); NaN for null, text or a missing key
// the angle of the part of `rotation` that is not about unit `axis` (the swing of its
// swing-twist decomposition) [rad]: how far an orientation is from a pure turn about the axis
double OffAxisAngle(const Quat& rotation, const Vec3& axis);
double MetricNumber(const MetricList& m, const std::string& key);

struct MetricsOptions {
  double drop_height = 0.03;  // centre this far below its release height: dropped [m]
  double drop_time = 0.5;     // fewer than two pads touching this long after release [s]
  double timestep = 0.001;    // reported times are multiples of this [s]
};

struct Outcome {
  std::string status = "ok";  // ok, dropped, stuck, never_released
  double time = -1.0;         // when it happened [s]; < 0: no time (ok)
  std::string reason;
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const std::vector<std::string>& columns, MetricsOptions o = {});
  void Add(const std::vector<double>& row);
  // ordered key/value pairs; keys are '.'-separated for nesting in metrics.json
  MetricList Values() const;
  Outcome outcome() const;
  // regrasp FSM states visited, compressed: "S1 S2 S1 ..."
  std::string StateSequence() const;
  bool dropped() const { return dropped_; }

 private:
  int Col(const std::string& name) const;  // -1 if absent
  double Time(double t) const;             // t as a multiple of the timestep
  MetricsOptions options_;
  std::vector<std::string> columns_;
  // column indices
  int t_ = 0, pos_ = -1, quat_ = -1, rel_ = -1, des_rot_ = -1, des_trans_ = -1, active_ = -1,
      motion_id_ = -1, holding_ = -1, state_ = -1, cum_ = -1, other_ = -1, phase_ = -1, fault_ = -1,
      pending_ = -1;
  std::array<int, kNumFingers> force_true_{}, force_des_{}, role_{}, point_true_{};

  // state
  size_t rows_ = 0;
  double t_first_ = 0, t_last_ = 0;
  bool released_ = false, dropped_ = false;
  double release_time_ = -1, drop_at_ = -1, few_contacts_since_ = -1;
  std::string drop_reason_;
  Vec3 release_pos_ = Vec3::Zero();
  double max_disp_ = 0, max_fall_ = 0;
  // how the controller's work stands (task/fault, task/pending, task/phase)
  int fault_code_ = 0, fault_phase_ = 0, last_phase_ = 0, working_phase_ = 0;
  double fault_at_ = -1;
  bool pending_last_ = false;
  // orientation / position tracking while a motion is active
  bool was_active_ = false;
  double last_motion_id_ = 0;
  Vec3 motion_start_pos_ = Vec3::Zero(), motion_start_cum_ = Vec3::Zero();
  double rot_sq_ = 0, rot_max_ = 0, rot_final_ = 0, pos_sq_ = 0, pos_max_ = 0, pos_final_ = 0;
  size_t active_rows_ = 0;
  double peak_des_rot_ = 0, peak_about_ = 0, max_off_axis_ = 0, off_axis_ = 0;
  Quat motion_start_q_ = Quat::Identity();
  // the commanded axis (direction of the largest desired rotation), the last one seen, the
  // manipulation period and the integrated rotation at its ends
  Vec3 axis_ = Vec3::Zero(), row_axis_ = Vec3::Zero(), des_last_ = Vec3::Zero();
  double period_start_ = -1, period_end_ = -1;
  Vec3 period_start_cum_ = Vec3::Zero(), period_end_cum_ = Vec3::Zero();
  // forces
  std::array<double, kNumFingers> grip_sq_{}, grip_des_sum_{}, explore_sq_{};
  std::array<size_t, kNumFingers> grip_n_{}, explore_n_{}, explore_touch_{};
  // explore episodes (contiguous explore-role rows of a finger): the release part until the
  // true force first comes within kSettleBand of the set one, then the settled part
  std::array<bool, kNumFingers> exploring_{}, settled_{};
  std::array<double, kNumFingers> episode_start_{}, episode_last_{}, settled_sq_{};
  std::array<size_t, kNumFingers> settled_n_{}, settled_touch_{};
  size_t episodes_ = 0;
  double settle_sum_ = 0;  // of the episodes closed so far [s]
  // contact travel on the object surface (slip and roll), object frame
  std::array<double, kNumFingers> travel_{};
  std::array<bool, kNumFingers> had_point_{};
  std::array<Vec3, kNumFingers> last_point_obj_{};
  int max_other_contacts_ = 0;
  // regrasp
  std::vector<int> states_;
  int cycles_ = 0;
  double regrasp_start_ = -1, regrasp_end_ = -1;
  Vec3 cum_final_ = Vec3::Zero();
};

}  // namespace inhand
