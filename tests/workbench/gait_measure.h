// Ground-truth measures of a commanded rotation (issue 10), from a run's trace: the rotation
// about the commanded axis, how far the axis itself has tilted during the gait (from its first
// action, as metrics.json's rotation.off_axis_max_rad), how far the object rolled off the axis
// in the hand-over before it (release to first action), and the mean rate over the first 2 pi.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/trace/metrics.h"
#include "core/trace/trace_table.h"

namespace inhand::testing {

struct RotationMeasure {
  double about_axis = 0.0;     // cumulative true rotation about the commanded axis [rad]
  double max_drift = 0.0;      // largest tilt of the commanded axis since the gait's start [rad]
  double handover_tilt = 0.0;  // largest tilt off the axis from the release to that start [rad]
  double start = -1.0;         // the gait's first action [s]
  double full_turn = -1.0;     // when 2 pi about the axis was reached [s], -1 never
  double rate = 0.0;           // 2 pi / (full_turn - start) [rad/s]
};

inline RotationMeasure MeasureRotation(const std::string& trace, Eigen::Vector3d axis) {
  axis.normalize();
  const TraceTable t = TraceTable::ReadCsv(trace);
  const auto& time = t.time();
  const auto& holding = t.Column("human/holding");
  const auto& state = t.Column("task/state");
  const auto& qw = t.Column("obj/true/quat/w");
  const auto& qx = t.Column("obj/true/quat/x");
  const auto& qy = t.Column("obj/true/quat/y");
  const auto& qz = t.Column("obj/true/quat/z");
  const auto& cx = t.Column("obj/true/cum_rot/x");
  const auto& cy = t.Column("obj/true/cum_rot/y");
  const auto& cz = t.Column("obj/true/cum_rot/z");
  RotationMeasure m;
  bool released = false;
  Eigen::Quaterniond q_release = Eigen::Quaterniond::Identity(), q_start = q_release;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (holding[i] > 0.5) continue;
    const Eigen::Quaterniond q(qw[i], qx[i], qy[i], qz[i]);
    if (!released) q_release = q;
    released = true;
    if (m.start < 0 && state[i] > 0) {
      m.start = time[i];
      q_start = q;
    }
    if (m.start < 0) {
      m.handover_tilt = std::max(m.handover_tilt, OffAxisAngle(q * q_release.conjugate(), axis));
    } else {
      m.max_drift = std::max(m.max_drift, OffAxisAngle(q * q_start.conjugate(), axis));
    }
    m.about_axis = Eigen::Vector3d(cx[i], cy[i], cz[i]).dot(axis);
    if (m.full_turn < 0 && m.about_axis >= 2 * M_PI) m.full_turn = time[i];
  }
  if (m.full_turn > m.start && m.start >= 0) m.rate = 2 * M_PI / (m.full_turn - m.start);
  return m;
}

}  // namespace inhand::testing
