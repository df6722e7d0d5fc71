// Paper Fig. 8 (action primitive I): the local manipulation controller rotates the sphere
// 0 -> 0.2 -> 0 rad about x, noise-free and with 0.5 cm vision position noise. The issue's
// acceptance from the run's ground-truth metrics, and snapshots of both traces.
#include <gmock/gmock.h>

#include <cmath>
#include <filesystem>

#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

namespace fs = std::filesystem;

app::RunResult RunScenario(const std::string& name,
                           const std::vector<std::string>& overrides = {}) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/" + name + ".yaml"), overrides);
  return testing::RunQuiet(s, testing::FreshDir(name));
}

TEST(Fig8, SphereRotatesAboutXAndBackWithinTheTargets) {
  const auto r = RunScenario("fig8_sphere_rotate_x");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "released"), 1.0);
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_LE(testing::Metric(r, "orientation.rms_error_rad"), 0.02);
  EXPECT_LE(testing::Metric(r, "orientation.final_error_rad"), 0.01);
  EXPECT_GE(testing::Metric(r, "orientation.peak_actual_rad"), 0.18);  // it did turn
  for (char f : {'T', 'F', 'M', 'R'})
    EXPECT_LE(testing::Metric(r, std::string("fingers.") + f + ".grip_force_rms_error_rel"), 0.2)
        << f;
}

// 0.5 cm vision position noise (seeded), the sphere and the cylinder
class Fig8Noisy : public ::testing::TestWithParam<std::string> {};

TEST_P(Fig8Noisy, RotatesWithinTheNoisyTargets) {
  const auto r = RunScenario(GetParam());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "released"), 1.0);
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_LE(testing::Metric(r, "orientation.rms_error_rad"), 0.05);
  EXPECT_GE(testing::Metric(r, "orientation.peak_actual_rad"), 0.15);
  for (char f : {'T', 'F', 'M', 'R'})
    EXPECT_LE(testing::Metric(r, std::string("fingers.") + f + ".grip_force_rms_error_rel"), 0.2)
        << f;
}

INSTANTIATE_TEST_SUITE_P(Paper, Fig8Noisy,
                         ::testing::Values("fig8_sphere_rotate_x_noisy",
                                           "fig8_cylinder_rotate_x_noisy"));

// The issue's further local scenarios, noise-free, on the same gains: the cylinder about its
// axis, the sphere about y and z, and 3 mm translations along x, y and z.
class LocalManipulation : public ::testing::TestWithParam<std::string> {};

TEST_P(LocalManipulation, MeetsTheNoiseFreeTargets) {
  const auto r = testing::RunPaper(GetParam(), testing::FreshDir("run"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
  EXPECT_EQ(testing::Metric(r, "released"), 1.0);
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_LE(testing::Metric(r, "orientation.rms_error_rad"), 0.02);
  EXPECT_LE(testing::Metric(r, "orientation.final_error_rad"), 0.01);
  // translations: the true position follows the desired one (the rotations report their drift
  // in metrics.json without a target: the cylinder's is 1.7 mm)
  if (GetParam() == "local_translate") {
    EXPECT_LE(testing::Metric(r, "position.rms_drift_m"), 0.001);
  }
  for (const char* f : {"T", "F", "M", "R"})
    EXPECT_LE(testing::Metric(r, std::string("fingers.") + f + ".grip_force_rms_error_rel"), 0.2)
        << f;
}

INSTANTIATE_TEST_SUITE_P(Paper, LocalManipulation,
                         ::testing::Values("fig8_cylinder_rotate_x", "local_rotate_y",
                                           "local_rotate_z", "local_translate"));

// Refresh after an intended change in behaviour:
//   INHAND_UPDATE_GOLDEN=1 ctest --preset default -R Fig8Snapshot
// Tolerances as for the hold snapshot (run_test.cc): the same binary on the same machine
// reproduces the trace exactly; they absorb floating-point differences between compilers and
// CPUs (positions 0.5 mm, forces 0.05 N, joints 5 mrad, rotations 5 mrad) and still catch a
// change in behaviour. The noisy run is seeded (seed 1), so its vision noise is the same.
class Fig8Snapshot : public ::testing::TestWithParam<std::string> {};

TEST_P(Fig8Snapshot, TraceMatchesTheGolden) { testing::ExpectTraceMatchesGolden(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Paper, Fig8Snapshot,
                         ::testing::Values("fig8_sphere_rotate_x", "fig8_sphere_rotate_x_noisy"));

}  // namespace
}  // namespace inhand
