// Manipulation metrics from ground truth in a trace, never from what the controller believed:
// fed one trace row at a time (bounded memory) during a run, or from a trace file afterwards;
// both give the same numbers. Column names as in core/trace/COLUMNS.md.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/common/types.h"

namespace inhand {

struct MetricsOptions {
  double drop_distance = 0.05;  // object this far from where it was released: dropped [m]
  double drop_time = 0.25;      // fewer than two pads touching for this long: dropped [s]
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const std::vector<std::string>& columns, MetricsOptions o = {});
  void Add(const std::vector<double>& row);
  // ordered key/value pairs; keys are '.'-separated for nesting in metrics.json
  std::vector<std::pair<std::string, double>> Numbers() const;
  // regrasp FSM states visited, compressed: "S1 S2 S1 ..."
  std::string StateSequence() const;
  bool dropped() const { return dropped_; }

 private:
  int Col(const std::string& name) const;  // -1 if absent
  MetricsOptions options_;
  std::vector<std::string> columns_;
  // column indices
  int t_ = 0, pos_ = -1, quat_ = -1, rel_ = -1, des_rot_ = -1, des_trans_ = -1, active_ = -1,
      motion_id_ = -1, holding_ = -1, state_ = -1, cum_ = -1, other_ = -1;
  std::array<int, kNumFingers> force_true_{}, force_des_{}, role_{}, point_true_{};

  // state
  size_t rows_ = 0;
  double t_first_ = 0, t_last_ = 0;
  bool released_ = false, dropped_ = false;
  double release_time_ = -1, drop_at_ = -1, few_contacts_since_ = -1;
  Vec3 release_pos_ = Vec3::Zero();
  double max_disp_ = 0;
  // orientation / position tracking while a motion is active
  bool was_active_ = false;
  double last_motion_id_ = 0;
  Vec3 motion_start_pos_ = Vec3::Zero();
  double rot_sq_ = 0, rot_max_ = 0, rot_final_ = 0, pos_sq_ = 0, pos_max_ = 0, pos_final_ = 0;
  size_t active_rows_ = 0;
  double peak_des_rot_ = 0, peak_true_rot_ = 0;
  // forces
  std::array<double, kNumFingers> grip_sq_{}, grip_des_sum_{}, explore_sq_{};
  std::array<size_t, kNumFingers> grip_n_{}, explore_n_{};
  // contact travel on the object surface (slip and roll), object frame
  std::array<double, kNumFingers> travel_{};
  std::array<bool, kNumFingers> had_point_{};
  std::array<Vec3, kNumFingers> last_point_obj_{};
  int max_other_contacts_ = 0;
  // regrasp
  std::vector<int> states_;
  int cycles_ = 0;
  double regrasp_start_ = -1, regrasp_end_ = -1;
  Vec3 cum_final_ = Vec3::Zero(), cum_max_abs_ = Vec3::Zero();
};

}  // namespace inhand
