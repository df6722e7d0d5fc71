// MetricsAccumulator on synthetic trace rows: the outcome (drop by height and by lost pads,
// faults, unfinished tasks, never released), rotation about the commanded axis past half a
// turn, values that are true/false and null, times as multiples of the timestep.
#include "core/trace/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "core/task/phases.h"

namespace inhand {
namespace {

const std::vector<std::string> kColumns = {"time",
                                           "obj/true/pos/x",
                                           "obj/true/pos/y",
                                           "obj/true/pos/z",
                                           "obj/true/quat/w",
                                           "obj/true/quat/x",
                                           "obj/true/quat/y",
                                           "obj/true/quat/z",
                                           "obj/true/rel_rot/x",
                                           "obj/true/rel_rot/y",
                                           "obj/true/rel_rot/z",
                                           "obj/true/cum_rot/x",
                                           "obj/true/cum_rot/y",
                                           "obj/true/cum_rot/z",
                                           "task/des_rot/x",
                                           "task/des_rot/y",
                                           "task/des_rot/z",
                                           "task/motion_active",
                                           "task/motion_id",
                                           "task/phase",
                                           "task/fault",
                                           "task/pending",
                                           "finger/T/force_true",
                                           "finger/F/force_true",
                                           "finger/M/force_true",
                                           "finger/R/force_true",
                                           "finger/M/force_des",
                                           "finger/M/role",
                                           "finger/R/force_des",
                                           "finger/R/role",
                                           "human/holding"};

// one row from named values; everything else 0
std::vector<double> Row(const std::map<std::string, double>& v) {
  std::vector<double> r(kColumns.size(), 0.0);
  for (size_t i = 0; i < kColumns.size(); ++i) {
    auto it = v.find(kColumns[i]);
    if (it != v.end()) r[i] = it->second;
  }
  return r;
}

// a held object released at t = 0.5, all four pads touching, tasks running until `end`
void Feed(MetricsAccumulator* m, double end, double dt,
          const std::function<void(double, std::map<std::string, double>*)>& edit = {}) {
  for (int k = 0; std::lround(k * dt * 1e6) <= std::lround(end * 1e6); ++k) {
    const double t = k * dt;  // accumulates like a simulation clock
    std::map<std::string, double> v = {{"time", t},
                                       {"obj/true/pos/z", 0.055},
                                       {"obj/true/quat/w", 1.0},
                                       {"human/holding", t < 0.5 ? 1.0 : 0.0},
                                       {"task/phase", Code(TaskPhase::kTask)},
                                       {"task/pending", 1.0}};
    for (const char* f : {"T", "F", "M", "R"}) v[std::string("finger/") + f + "/force_true"] = 1;
    if (edit) edit(t, &v);
    m->Add(Row(v));
  }
}

std::string Status(const MetricList& m) {
  for (const auto& [k, v] : m)
    if (k == "outcome.status") return std::get<std::string>(v);
  return "";
}

TEST(Metrics, FinishedTasksAreOk) {
  MetricsAccumulator m(kColumns);
  Feed(&m, 2.0, 0.002, [](double t, auto* v) {
    if (t > 1.5) (*v)["task/phase"] = Code(TaskPhase::kEnd), (*v)["task/pending"] = 0;
  });
  const MetricList values = m.Values();
  EXPECT_EQ(Status(values), "ok");
  EXPECT_EQ(m.outcome().time, -1.0);
  // flags are booleans and "no value" is null, not 1.0 and -1.0
  for (const auto& [k, v] : values) {
    if (k == "released") {
      EXPECT_EQ(std::get<bool>(v), true);
    }
    if (k == "dropped") {
      EXPECT_EQ(std::get<bool>(v), false);
    }
    if (k == "drop_time_s") {
      EXPECT_TRUE(std::holds_alternative<std::nullptr_t>(v));
    }
    if (k == "outcome.time_s") {
      EXPECT_TRUE(std::holds_alternative<std::nullptr_t>(v));
    }
  }
  // times are whole timesteps: 0.5 exactly, not 0.50000000000000033
  EXPECT_EQ(MetricNumber(values, "release_time_s"), 0.5);
  EXPECT_EQ(MetricText(values[0].second), "ok");
}

TEST(Metrics, AFallOfThreeCentimetresBelowTheReleaseHeightIsADrop) {
  MetricsAccumulator m(kColumns);
  // slides 2.9 cm: held; then 3.1 cm at t = 1.2
  Feed(&m, 2.0, 0.002, [](double t, auto* v) {
    (*v)["obj/true/pos/z"] = 0.055 - (t > 1.2 ? 0.031 : t > 0.8 ? 0.029 : 0.0);
  });
  const Outcome o = m.outcome();
  EXPECT_EQ(o.status, "dropped");
  EXPECT_NEAR(o.time, 1.202, 1e-9);
  EXPECT_NE(o.reason.find("3.1 cm below"), std::string::npos) << o.reason;
}

TEST(Metrics, FewerThanTwoPadsForHalfASecondIsADrop) {
  MetricsAccumulator m(kColumns);
  // only T touches from t = 1.0 (0.4 s at 1.0..1.4 would not count, 0.5 s does)
  Feed(&m, 2.0, 0.002, [](double t, auto* v) {
    if (t >= 1.0)
      for (const char* f : {"F", "M", "R"}) (*v)[std::string("finger/") + f + "/force_true"] = 0;
  });
  EXPECT_EQ(m.outcome().status, "dropped");
  EXPECT_NEAR(m.outcome().time, 1.5, 1e-9);
  MetricsAccumulator brief(kColumns);
  Feed(&brief, 2.0, 0.002, [](double t, auto* v) {
    if (t >= 1.0 && t < 1.4)
      for (const char* f : {"F", "M", "R"}) (*v)[std::string("finger/") + f + "/force_true"] = 0;
    if (t > 1.9) (*v)["task/phase"] = Code(TaskPhase::kEnd), (*v)["task/pending"] = 0;
  });
  EXPECT_EQ(brief.outcome().status, "ok");
}

TEST(Metrics, AFaultIsStuckAndUnfinishedTasksAreStuck) {
  MetricsAccumulator m(kColumns);
  Feed(&m, 2.0, 0.002, [](double t, auto* v) {
    if (t >= 1.5)
      (*v)["task/phase"] = Code(TaskPhase::kEnd), (*v)["task/fault"] = Code(TaskFault::kReplan);
  });
  EXPECT_EQ(m.outcome().status, "stuck");
  EXPECT_NEAR(m.outcome().time, 1.5, 1e-9);
  EXPECT_EQ(m.outcome().reason, "auto-replan timeout in phase 'task'");

  MetricsAccumulator unfinished(kColumns);
  Feed(&unfinished, 2.0, 0.002);
  EXPECT_EQ(unfinished.outcome().status, "stuck");
  EXPECT_NE(unfinished.outcome().reason.find("unfinished"), std::string::npos);
}

TEST(Metrics, AGraspThatNeverBecomesStableIsNeverReleased) {
  MetricsAccumulator m(kColumns);
  Feed(&m, 2.0, 0.002, [](double t, auto* v) {
    (*v)["human/holding"] = 1.0;
    (*v)["task/phase"] = t < 1.0 ? Code(TaskPhase::kContact) : Code(TaskPhase::kEnd);
    if (t >= 1.0) (*v)["task/fault"] = Code(TaskFault::kGrasp);
  });
  EXPECT_EQ(m.outcome().status, "never_released");
  EXPECT_EQ(m.outcome().reason, "grasp timeout in phase 'contact'");
  MetricsAccumulator held(kColumns);
  Feed(&held, 2.0, 0.002, [](double, auto* v) { (*v)["human/holding"] = 1.0; });
  EXPECT_EQ(held.outcome().status, "never_released");
}

TEST(Metrics, RotationIsMeasuredAboutTheCommandedAxisPastHalfATurn) {
  // desired 7 rad about y over 7 s; the object turns 6.9 rad about y and drifts 0.05 about x
  MetricsAccumulator m(kColumns);
  Feed(&m, 8.0, 0.002, [](double t, auto* v) {
    const bool active = t >= 1.0;
    const double s = std::clamp(t - 1.0, 0.0, 7.0);
    (*v)["task/motion_active"] = active;
    (*v)["task/motion_id"] = 1;
    (*v)["task/des_rot/y"] = s;
    (*v)["obj/true/cum_rot/y"] = 0.3 + s * 6.9 / 7.0;  // turned 0.3 before the motion
    (*v)["obj/true/cum_rot/x"] = 0.05 * s / 7.0;
    // the rotation vector wraps at pi; the metrics must not use it for the axis angle
    const double a = std::remainder(s * 6.9 / 7.0, 2 * M_PI);
    (*v)["obj/true/rel_rot/y"] = a;
    // the orientation: tilted 0.05 s / 7 about x after turning about y, from a start 0.3 about y
    const Quat q = Quat(Eigen::AngleAxisd(0.05 * s / 7.0, Vec3::UnitX())) *
                   Quat(Eigen::AngleAxisd(0.3 + s * 6.9 / 7.0, Vec3::UnitY()));
    (*v)["obj/true/quat/w"] = q.w(), (*v)["obj/true/quat/x"] = q.x();
    (*v)["obj/true/quat/y"] = q.y(), (*v)["obj/true/quat/z"] = q.z();
    if (t > 7.9) (*v)["task/phase"] = Code(TaskPhase::kEnd), (*v)["task/pending"] = 0;
  });
  const MetricList v = m.Values();
  EXPECT_EQ(MetricNumber(v, "rotation.commanded_axis.y"), 1.0);
  EXPECT_NEAR(MetricNumber(v, "rotation.about_axis_rad"), 6.9, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "rotation.peak_about_axis_rad"), 6.9, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "orientation.peak_actual_rad"), 6.9, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "rotation.desired_about_axis_rad"), 7.0, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "rotation.manipulation_period_s"), 7.0, 1e-9);
  EXPECT_NEAR(MetricNumber(v, "rotation.rate_about_axis_rad_per_s"), 6.9 / 7.0, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "rotation.off_axis_final_rad"), 0.05, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "rotation.off_axis_max_rad"), 0.05, 1e-3);
  EXPECT_EQ(Status(v), "ok");
}

TEST(Metrics, OffAxisDriftIsTheOrientationsTiltNotTheIntegratedRateOffTheAxis) {
  // turning about z while wobbling +-0.1 rad about x and y: the integrated angular velocity
  // picks up an off-axis part, the orientation ends a pure turn about z (and never tilts more
  // than the wobble)
  EXPECT_NEAR(OffAxisAngle(Quat(Eigen::AngleAxisd(2.0, Vec3::UnitZ())), Vec3::UnitZ()), 0.0, 1e-12);
  const Quat tilted =
      Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX())) * Quat(Eigen::AngleAxisd(2.5, Vec3::UnitZ()));
  EXPECT_NEAR(OffAxisAngle(tilted, Vec3::UnitZ()), 0.1, 1e-9);
  EXPECT_NEAR(OffAxisAngle(tilted, -Vec3::UnitZ()), 0.1, 1e-9);  // either sense of the axis
  MetricsAccumulator m(kColumns);
  Feed(&m, 4.0, 0.002, [](double t, auto* v) {
    const double s = std::clamp(t - 1.0, 0.0, 3.0);
    (*v)["task/motion_active"] = t >= 1.0;
    (*v)["task/motion_id"] = 1;
    (*v)["task/des_rot/z"] = s;
    (*v)["obj/true/cum_rot/z"] = s;
    (*v)["obj/true/cum_rot/x"] = 0.3 * s / 3.0;  // what integrating a wobble left behind
    const double w = 0.1 * std::sin(2 * M_PI * s / 3.0);
    const Quat q =
        Quat(Eigen::AngleAxisd(w, Vec3::UnitX())) * Quat(Eigen::AngleAxisd(s, Vec3::UnitZ()));
    (*v)["obj/true/quat/w"] = q.w(), (*v)["obj/true/quat/x"] = q.x();
    (*v)["obj/true/quat/y"] = q.y(), (*v)["obj/true/quat/z"] = q.z();
    if (t > 3.9) (*v)["task/phase"] = Code(TaskPhase::kEnd), (*v)["task/pending"] = 0;
  });
  const MetricList v = m.Values();
  EXPECT_NEAR(MetricNumber(v, "rotation.off_axis_max_rad"), 0.1, 2e-3);
  EXPECT_NEAR(MetricNumber(v, "rotation.off_axis_final_rad"), 0.0, 1e-6);
}

// R explores 1-2 s and M 2-3 s, both at 0.1 N set, their true forces r_force(t) and m_force;
// grip rows (role 1, 1 N) before and after, which do not count
MetricList Explorers(const std::function<double(double)>& r_force, double m_force) {
  MetricsAccumulator m(kColumns);
  Feed(&m, 3.5, 0.002, [&](double t, auto* v) {
    (*v)["finger/M/role"] = (*v)["finger/R/role"] = 1;
    (*v)["finger/M/force_des"] = (*v)["finger/R/force_des"] = 1;
    if (t >= 1.0 && t < 2.0) {
      (*v)["finger/R/role"] = 2, (*v)["finger/R/force_des"] = 0.1;
      (*v)["finger/R/force_true"] = r_force(t);
    }
    if (t >= 2.0 && t < 3.0) {
      (*v)["finger/M/role"] = 2, (*v)["finger/M/force_des"] = 0.1;
      (*v)["finger/M/force_true"] = m_force;
    }
  });
  return m.Values();
}

TEST(Metrics, ExplorersTouchForAShareOfTheirExploringRowsWithAForceError) {
  // R touches in three rows of four (a fourth at 0.5 mN is no touch); M at 0.13 N, always
  int row = 0;
  const MetricList v = Explorers([&row](double) { return row++ % 4 == 3 ? 5e-4 : 0.1; }, 0.13);
  EXPECT_NEAR(MetricNumber(v, "fingers.R.explore_contact_fraction"), 0.75, 0.01);
  EXPECT_NEAR(MetricNumber(v, "fingers.R.explore_force_rms_error_N"), 0.05, 1e-3);
  EXPECT_NEAR(MetricNumber(v, "fingers.M.explore_contact_fraction"), 1.0, 1e-12);
  EXPECT_NEAR(MetricNumber(v, "fingers.M.explore_force_rms_error_N"), 0.03, 1e-9);
  EXPECT_TRUE(std::isnan(MetricNumber(v, "fingers.T.explore_contact_fraction")));
  // together: half the exploring rows each
  EXPECT_NEAR(MetricNumber(v, "explore.contact_fraction"), 0.875, 0.01);
  EXPECT_NEAR(MetricNumber(v, "explore.force_rms_error_N"),
              std::sqrt(0.5 * 0.05 * 0.05 + 0.5 * 0.03 * 0.03), 1e-3);
}

TEST(Metrics, ExplorersSettleOnceTheirForceFirstComesWithinTheBand) {
  // R is released from 1 N to 0.1 N over 0.1 s (within 0.03 N from 1.0967 s, the row at
  // 1.098 s), then touches at 0.1 N in three rows of four; M at 0.2 N never settles (all of its
  // 1 s counts as release)
  int row = 0;
  const MetricList v = Explorers(
      [&row](double t) {
        return t < 1.1 ? std::max(0.1, 1.0 - 9.0 * (t - 1.0)) : row++ % 4 == 3 ? 0.0 : 0.1;
      },
      0.2);
  EXPECT_NEAR(MetricNumber(v, "explore.settle_time_s"), 0.5 * (0.098 + 0.998), 2e-3);
  EXPECT_NEAR(MetricNumber(v, "explore.settled_contact_fraction"), 0.75, 0.01);
  EXPECT_NEAR(MetricNumber(v, "explore.settled_force_rms_error_N"), 0.05, 1e-3);
}

TEST(Metrics, NoExplorationGivesNoExplorationMetrics) {
  MetricsAccumulator m(kColumns);
  Feed(&m, 2.0, 0.002);
  EXPECT_TRUE(std::isnan(MetricNumber(m.Values(), "explore.contact_fraction")));
  EXPECT_TRUE(std::isnan(MetricNumber(m.Values(), "explore.force_rms_error_N")));
}

TEST(Metrics, NoCommandedRotationGivesNullAxisMetrics) {
  MetricsAccumulator m(kColumns);
  Feed(&m, 2.0, 0.002, [](double t, auto* v) { (*v)["task/motion_active"] = t > 1.0; });
  for (const auto& [k, val] : m.Values())
    if (k == "rotation.about_axis_rad" || k == "rotation.commanded_axis.x") {
      EXPECT_TRUE(std::holds_alternative<std::nullptr_t>(val)) << k;
    }
}

}  // namespace
}  // namespace inhand
