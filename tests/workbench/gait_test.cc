// The finger-gait scenarios (paper Fig. 4, 9, 10, §III.B): snapshots of the Fig. 9 and Fig. 10
// traces, and acceptance from ground truth (exploration force, the regrasp state sequence, the
// large-scale rotation, recovery from a knocked-off finger).
//
// Goldens: tests/workbench/golden/fig9_ring_exploration.csv, fig10_finger_gait.csv (trace
// decimation 25). Regenerate them deliberately, and say why in the commit, with:
//   INHAND_UPDATE_GOLDEN=1 ctest --preset default -R GaitSnapshot
#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/task/phases.h"
#include "core/task/regrasp_planner.h"
#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"
#include "tests/workbench/gait_measure.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

namespace fs = std::filesystem;

// The same binary on the same machine reproduces a trace exactly; the tolerances absorb
// floating-point differences between compilers and CPUs (positions 0.5 mm, forces 0.05 N,
// joints 5 mrad) while the FSM state, phase, roles and primitives must match exactly.
void ExpectMatchesGolden(const std::string& name) {
  testing::ExpectTraceMatchesGolden(
      name,
      "finger/T/point_true/*=5e-4,finger/F/point_true/*=5e-4,finger/M/point_true/*=5e-4,"
      "finger/R/point_true/*=5e-4,finger/T/role=0,finger/F/role=0,finger/M/role=0,"
      "finger/R/role=0,finger/T/primitive=0,finger/F/primitive=0,finger/M/primitive=0,"
      "finger/R/primitive=0,finger/T/contact=0,finger/F/contact=0,finger/M/contact=0,"
      "finger/R/contact=0,task/state=0,task/action=0,task/phase=0");
}

TEST(GaitSnapshot, Fig9RingExplorationTraceMatchesTheGolden) {
  ExpectMatchesGolden("fig9_ring_exploration");
}

TEST(GaitSnapshot, Fig10FingerGaitTraceMatchesTheGolden) {
  ExpectMatchesGolden("fig10_finger_gait");
}

// Fig. 9: the ring finger explores with 0.1 N while T, F, M hold the sphere with planned forces.
// The target over the whole exploration, the switch down from the grip force included
// (metrics.json, true contact force), and a tighter bound once the explorer has settled.
TEST(GaitAcceptance, Fig9RingExploresAtTheSmallForce) {
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper("fig9_ring_exploration", dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_LE(testing::Metric(r, "fingers.R.explore_force_rms_error_N"), 0.03);
  // from the true contact force, once the ring finger has been exploring for 1 s
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  const auto& role = t.Column("finger/R/role");
  const auto& f = t.Column("finger/R/force_true");
  const auto& f_des = t.Column("finger/R/force_des");
  double start = -1, sq = 0;
  size_t n = 0;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (role[i] != 2) continue;
    if (start < 0) start = t.time()[i];
    if (t.time()[i] < start + 1.0) continue;
    sq += (f[i] - f_des[i]) * (f[i] - f_des[i]);
    ++n;
  }
  ASSERT_GT(n, 1000u);
  EXPECT_LE(std::sqrt(sq / n), 0.01);
}

// Fig. 10: one period of role switching, R, M, F, T exploring in turn, every change through S1
TEST(GaitAcceptance, Fig10OnePeriodOfRoleSwitching) {
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper("fig10_finger_gait", dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_EQ(r.state_sequence, "S1 S2 S1 S3 S1 S4 S1 S5 S1");
  // the trace names the action the FSM runs (task/action), each in its entry state: per
  // explorer (R, M, F, T) exploration, rotation by the other three, grip (paper Fig. 4)
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  const auto& action = t.Column("task/action");
  const auto& state = t.Column("task/state");
  std::string actions;
  for (size_t i = 0; i < t.rows(); ++i) {
    const int a = static_cast<int>(std::lround(action[i]));
    if (a == 0) continue;
    ASSERT_GE(a, 1);
    ASSERT_LE(a, 13);
    EXPECT_EQ(std::lround(state[i]), Code(RegraspActions()[a - 1].entry))
        << ActionName(a) << " at t = " << t.time()[i];
    const std::string name(ActionName(a));  // "A4 R Exploration"
    if (i == 0 || std::lround(action[i - 1]) != a)
      actions += (actions.empty() ? "" : " ") + name.substr(0, name.find(' '));
  }
  EXPECT_EQ(actions, "A4 A2 A3 A7 A5 A6 A10 A8 A9 A13 A11 A12");
  EXPECT_EQ(testing::Metric(r, "regrasp.cycles_completed"), 1.0);
  // four 10 deg steps, from the true pose
  EXPECT_NEAR(testing::Metric(r, "rotation.cumulative_x_rad"), 4 * 0.1745, 0.05);
}

// Large-scale rotation: repeated gait cycles turn the sphere by more than 2 pi about x and the
// cylinder by more than pi about its axis (x), with and without 0.5 cm vision noise (seeded),
// from the true pose
struct LargeScaleCase {
  const char* scenario;
  double min_rotation;  // [rad]
  double cycles;
};

class LargeScale : public ::testing::TestWithParam<LargeScaleCase> {};

TEST_P(LargeScale, TurnsTheObjectFarBeyondTheWorkspace) {
  const LargeScaleCase& c = GetParam();
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper(c.scenario, dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_GE(testing::Metric(r, "rotation.cumulative_x_rad"), c.min_rotation);
  EXPECT_EQ(testing::Metric(r, "regrasp.cycles_completed"), c.cycles);
  EXPECT_GT(testing::Metric(r, "rotation.rate_about_axis_rad_per_s"), 0.05);
  // every action ends on its guard, none waits for its timeout (2-3 s): the longest of these
  // runs is 1.23 s (the noisy sphere's 1 s rotation steps); the cylinder's thumb re-grip (A12)
  // once waited 3 s for a force its finger could not press (GaitLimits::grip_stall_time)
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  const auto& action = t.Column("task/action");
  double longest = 0.0, since = 0.0;
  for (size_t i = 1; i < t.rows(); ++i) {
    if (action[i] == action[i - 1]) continue;
    if (action[i - 1] > 0) longest = std::max(longest, t.time()[i] - since);
    since = t.time()[i];
  }
  EXPECT_LT(longest, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Paper, LargeScale,
                         ::testing::Values(LargeScaleCase{"large_scale_sphere_x", 2 * M_PI, 10},
                                           LargeScaleCase{"large_scale_sphere_x_noisy", 2 * M_PI,
                                                          10},
                                           LargeScaleCase{"large_scale_cylinder_x", M_PI, 5},
                                           LargeScaleCase{"large_scale_cylinder_x_noisy", M_PI, 5}),
                         [](const auto& info) { return std::string(info.param.scenario); });

// Fig. 5 end to end: human handover -> approach -> contact -> grasp -> release -> hold ->
// small-scale manipulation -> regrasp -> large-scale manipulation -> end, in one run
TEST(GaitAcceptance, StatechartFromTheHandoverToTheEnd) {
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper("statechart_sphere", dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_EQ(testing::Metric(r, "released"), 1.0);
  std::string cycle = " S2 S1 S3 S1 S4 S1 S5 S1";
  EXPECT_EQ(r.state_sequence, "S1" + cycle + cycle + cycle);
  EXPECT_NEAR(testing::Metric(r, "rotation.cumulative_x_rad"), 12 * 0.1745, 0.1);
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  const auto& phase = t.Column("task/phase");
  const auto& holding = t.Column("human/holding");
  const auto& motion = t.Column("task/motion_active");
  const auto& state = t.Column("task/state");
  std::vector<std::string_view> phases;
  bool held_in_approach = false, released_after_request = false;
  bool small_scale = false;
  for (size_t i = 0; i < t.rows(); ++i) {
    const int p = static_cast<int>(std::lround(phase[i]));
    if (phases.empty() || phases.back() != PhaseName(p)) phases.push_back(PhaseName(p));
    const bool requested = p >= Code(TaskPhase::kReleaseRequested);
    if (p == Code(TaskPhase::kApproach) && holding[i] > 0.5) held_in_approach = true;
    if (requested && holding[i] < 0.5 && !released_after_request) released_after_request = true;
    EXPECT_FALSE(!requested && holding[i] < 0.5) << "the human let go before the grasp was stable";
    // the small-scale task: motion tracked outside the regrasp FSM
    if (p == Code(TaskPhase::kTask) && motion[i] > 0.5 &&
        StateName(static_cast<int>(std::lround(state[i]))) == ToString(RegraspState::kNone))
      small_scale = true;
  }
  EXPECT_TRUE(held_in_approach);
  EXPECT_TRUE(released_after_request);
  EXPECT_TRUE(small_scale);
  // approach, contact, grasp, release requested, hold, tasks, the last hold, end
  EXPECT_THAT(phases, ::testing::ElementsAre("approach", "contact", "grasp", "release requested",
                                             "hold", "task", "hold", "end"));
}

// Contingency: an impulse knocks F off; auto-replan re-approaches it while the others hold, its
// true force comes back to the desired one, and the regrasp period afterwards completes
TEST(GaitAcceptance, KnockedOffFingerIsRecoveredByAutoReplan) {
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper("contingency_knock_finger", dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_EQ(r.state_sequence, "S1 S2 S1 S3 S1 S4 S1 S5 S1");
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  const auto& time = t.time();
  const auto& phase = t.Column("task/phase");
  const auto& f_true = t.Column("finger/F/force_true");
  const auto& f_des = t.Column("finger/F/force_des");
  constexpr double kKnock = 2.5;  // the disturbance in the scenario
  double lost = -1, replan_start = -1, replan_end = -1;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (time[i] < kKnock) continue;
    if (lost < 0 && f_true[i] < 1e-3) lost = time[i];
    if (std::lround(phase[i]) == Code(TaskPhase::kReplan)) {
      if (replan_start < 0) replan_start = time[i];
      replan_end = time[i];
    }
  }
  ASSERT_GT(lost, 0) << "the knock did not take F off the object";
  ASSERT_GT(replan_start, 0) << "no auto-replan after the knock";
  EXPECT_LT(replan_start - lost, 0.2);
  // the replan ends once F's force has settled in its band (today about 1.1 s after the knock)
  EXPECT_LT(replan_end, kKnock + 1.5) << "the re-grip took too long";
  // from 0.2 s after the re-grip until the regrasp task starts, F holds its planned force
  double sq = 0;
  int n = 0;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (time[i] < replan_end + 0.2 || std::lround(phase[i]) != 5) continue;
    sq += std::pow((f_true[i] - f_des[i]) / f_des[i], 2);
    ++n;
  }
  ASSERT_GT(n, 10);
  EXPECT_LT(std::sqrt(sq / n), 0.25);
}

// Contingency, harder: a longer push (12 N for 30 ms) takes F (and often M) off the sphere and
// the hand recovers. The grip fingers back off at most composite.max_retract_speed, so the
// grasp resists the push and carries the sphere ~1.6 cm (3 cm with the compliant grasp of
// before, which held only by chance: 4 of 18 runs perturbed in rotation_gain and push time).
// The re-approach retries are shown on that compliant grasp: without them (replan_retry 10 s:
// no retry before the sphere has fallen) the same push ends with the sphere on the floor.
TEST(GaitAcceptance, ReapproachRetriesUntilItFindsTheObjectAgain) {
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper("contingency_push_far", dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_EQ(r.state_sequence, "S1 S2 S1 S3 S1 S4 S1 S5 S1");
  // pushed further than contingency_knock_finger's 0.9 cm (1.6 cm)
  EXPECT_GT(testing::Metric(r, "max_displacement_after_release_m"), 0.012);
  // F was knocked off, and auto-replan brought it back into the grasp
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  const auto& time = t.time();
  const auto& phase = t.Column("task/phase");
  const auto& f_true = t.Column("finger/F/force_true");
  double lost = -1, replan_end = -1;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (time[i] < 2.5) continue;
    if (lost < 0 && f_true[i] < 1e-3) lost = time[i];
    if (std::lround(phase[i]) == Code(TaskPhase::kReplan)) replan_end = time[i];
  }
  ASSERT_GT(lost, 0) << "the push did not take F off the object";
  ASSERT_GT(replan_end, lost) << "no auto-replan after the push";

  const auto no_retry =
      testing::RunPaper("contingency_push_far", testing::FreshDir("run"),
                        {"controller.replan_retry=10", "controller.composite.max_retract_speed=0"});
  ASSERT_TRUE(no_retry.ok) << no_retry.error;
  EXPECT_GT(testing::Metric(no_retry, "max_displacement_after_release_m"), 0.02);
  EXPECT_EQ(testing::Metric(no_retry, "dropped"), 1.0);
}

// A rotation in the user's terms, {type: rotate, axis, angle, rate}: about -x, where the paper's
// fixed layout (comfortable contacts -15 deg about x) dropped the sphere in its first cycle, the
// derived gait turns it 2 pi with 0.5 cm vision noise (the whole axis x seed matrix is the long
// GaitMatrix test)
TEST(GaitAcceptance, RotateTaskTurnsTheSphereAboutMinusX) {
  const std::string dir = testing::FreshDir("run");
  const auto r = testing::RunPaper("gait_sphere", dir, {"controller.tasks[1].axis=[-1,0,0]"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  const auto m = testing::MeasureRotation(dir + "/trace.csv", Eigen::Vector3d(-1, 0, 0));
  EXPECT_GE(m.about_axis, 2 * M_PI);
  EXPECT_GT(m.full_turn, 0);
  // the axis stays put: the tilt off it over the gait (from the first action) stays within
  // issue 10's 0.1 rad (0.091 rad)
  EXPECT_LE(m.max_drift, 0.1);
  // the finger order about -x is the paper's reversed: R, T, F, M (S2 S5 S4 S3)
  EXPECT_EQ(r.state_sequence.substr(0, 26), "S1 S2 S1 S5 S1 S4 S1 S3 S1");
}

}  // namespace
}  // namespace inhand
