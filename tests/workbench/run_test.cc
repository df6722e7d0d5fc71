// Whole runs: the hold scenarios' acceptance from ground truth, determinism, the snapshot of
// the hold trace, and what a failed run leaves behind.
#include <gmock/gmock.h>

#include <filesystem>

#include "core/trace/metrics.h"
#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class HoldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(HoldTest, HandTakesTheObjectAndHoldsItAfterRelease) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/" + GetParam() + ".yaml"));
  const auto r = testing::RunQuiet(s, testing::FreshDir("run"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(testing::Metric(r, "released"), 1.0) << "the controller never reported a stable grasp";
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  EXPECT_LT(testing::Metric(r, "max_displacement_after_release_m"), 0.01);
  // held for at least 5 s after the release
  EXPECT_GE(testing::Metric(r, "duration_s") - testing::Metric(r, "release_time_s"), 5.0 - 1e-6);
}

INSTANTIATE_TEST_SUITE_P(PaperObjects, HoldTest, ::testing::Values("hold_sphere", "hold_cylinder"));

TEST(Determinism, SameScenarioAndSeedGiveAnIdenticalTrace) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"),
                                   {"duration=2.5", "noise.vision.position_sigma=0.005",
                                    "noise.tactile.force_sigma=0.02", "noise.joints.sigma=0.001"});
  const std::string a = testing::FreshDir("a"), b = testing::FreshDir("b");
  ASSERT_TRUE(testing::RunQuiet(s, a).ok);
  ASSERT_TRUE(testing::RunQuiet(s, b).ok);
  EXPECT_EQ(testing::ReadFile(a + "/trace.csv"), testing::ReadFile(b + "/trace.csv"));
  // and a different seed gives a different one
  const auto s2 =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"),
                        {"duration=2.5", "noise.vision.position_sigma=0.005", "seed=2"});
  const std::string c = testing::FreshDir("c");
  ASSERT_TRUE(testing::RunQuiet(s2, c).ok);
  EXPECT_NE(testing::ReadFile(a + "/trace.csv"), testing::ReadFile(c + "/trace.csv"));
}

TEST(Metrics, FromTheTraceFileEqualTheOnesComputedDuringTheRun) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"duration=3"});
  const std::string dir = testing::FreshDir("m");
  const auto r = testing::RunQuiet(s, dir);
  ASSERT_TRUE(r.ok);
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  MetricsAccumulator m(t.names());
  std::vector<double> row(t.cols());
  for (size_t i = 0; i < t.rows(); ++i) {
    for (size_t c = 0; c < t.cols(); ++c) row[c] = t.Column(c)[i];
    m.Add(row);
  }
  EXPECT_EQ(m.Numbers(), r.metrics);
}

// The golden trace is tests/workbench/golden/hold_sphere.csv; tolerances and how to
// regenerate it: testing::ExpectTraceMatchesGolden.
TEST(Snapshot, HoldSphereTraceMatchesTheGolden) {
  testing::ExpectTraceMatchesGolden("hold_sphere");
}

TEST(FailedRun, DivergenceStopsWithAMessageKeepsThePartialTraceAndNothingLooksComplete) {
  // an absurd kick on the object makes the simulation blow up
  const auto s = testing::LoadWith(testing::Data("diverge.yaml"));
  const std::string dir = testing::FreshDir("fail");
  const auto r = testing::RunQuiet(s, dir);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, HasSubstr("diverged"));
  EXPECT_TRUE(fs::exists(dir + "/trace.partial.csv"));
  EXPECT_FALSE(fs::exists(dir + "/trace.csv"));
  EXPECT_FALSE(fs::exists(dir + "/metrics.json"));
  const std::string manifest = testing::ReadFile(dir + "/manifest.json");
  EXPECT_THAT(manifest, HasSubstr("\"status\": \"failed\""));
  EXPECT_THAT(manifest, HasSubstr("diverged"));
  EXPECT_GT(TraceTable::ReadCsv(dir + "/trace.partial.csv").rows(), 10u);
}

TEST(RunFolder, HoldsEverythingAndTheManifestSaysComplete) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"duration=1"});
  const std::string dir = testing::FreshDir("folder");
  ASSERT_TRUE(testing::RunQuiet(s, dir).ok);
  for (const char* f :
       {"scenario.resolved.yaml", "scene.xml", "trace.csv", "metrics.json", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  const std::string manifest = testing::ReadFile(dir + "/manifest.json");
  EXPECT_THAT(manifest, HasSubstr("\"status\": \"complete\""));
  EXPECT_THAT(manifest, HasSubstr("\"seed\": 1"));
  EXPECT_THAT(manifest, HasSubstr("\"git_revision\""));
  EXPECT_THAT(manifest, HasSubstr("\"mujoco_version\": 222"));
  EXPECT_FALSE(fs::exists("MUJOCO_LOG.TXT"));
}

}  // namespace
}  // namespace inhand
