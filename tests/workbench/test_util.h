// Helpers for the workbench tests: MuJoCo guards, temporary run folders, short scenario runs.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/workbench.h"
#include "core/scenario/scenario.h"
#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"

namespace inhand::testing {

inline std::string Source(const std::string& rel) {
  return std::string(INHAND_SOURCE_DIR) + "/" + rel;
}
inline std::string Data(const std::string& rel) {
  return std::string(INHAND_TEST_DATA) + "/" + rel;
}

// a fresh folder under the test's working directory, removed first if it exists
inline std::string FreshDir(const std::string& name) {
  const auto info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p = std::filesystem::current_path() / "test_out" /
                                  (std::string(info->test_suite_name()) + "." + info->name()) /
                                  name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline scenario::Scenario LoadWith(const std::string& file,
                                   const std::vector<std::string>& sets = {}) {
  std::vector<scenario::Override> o;
  for (const auto& s : sets) o.push_back(scenario::ParseOverride(s));
  return scenario::LoadScenario(file, o);
}

inline app::RunResult RunQuiet(const scenario::Scenario& s, const std::string& out) {
  app::RunOptions o;
  o.out_dir = out;
  o.figures = false;
  return app::Run(s, o);
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// a number or flag (true 1, false 0) of the run's metrics; NaN (and a failure) otherwise
inline double Metric(const app::RunResult& r, const std::string& key) {
  const double v = MetricNumber(r.metrics, key);
  if (std::isnan(v)) ADD_FAILURE() << "no number metric " << key;
  return v;
}

// a scenario of scenarios/paper/, run into `dir`
inline app::RunResult RunPaper(const std::string& name, const std::string& dir,
                               const std::vector<std::string>& sets = {}) {
  return RunQuiet(LoadWith(Source("scenarios/paper/" + name + ".yaml"), sets), dir);
}

// Snapshot tolerances. The same binary on the same machine reproduces a trace exactly; these
// absorb floating-point differences between compilers and CPUs (positions 0.5 mm, forces
// 0.05 N, joints and orientations 5 mrad) while still catching any change in behaviour.
inline constexpr const char* kSnapshotTolerances =
    "obj/*=5e-4,finger/*=0.05,joint/*=5e-3,obj/true/quat/*=5e-3,obj/est/quat/*=5e-3,"
    "obj/target/quat/*=5e-3,obj/true/rel_rot/*=5e-3,obj/true/cum_rot/*=5e-3,"
    "task/des_rot/*=5e-3,obj/true/vel/*=5e-3,obj/true/angvel/*=0.05,"
    "finger/T/point/*=5e-4,finger/F/point/*=5e-4,finger/M/point/*=5e-4,finger/R/point/*=5e-4";

// Runs scenarios/paper/<name>.yaml with the trace decimated 25x and compares it with
// tests/workbench/golden/<name>.csv within kSnapshotTolerances plus `extra` (later entries
// win). INHAND_UPDATE_GOLDEN=1 rewrites the golden instead: a deliberate act, to be reviewed
// and explained in the commit.
inline void ExpectTraceMatchesGolden(const std::string& name, const std::string& extra = "") {
  const std::string dir = FreshDir("snap_" + name);
  const auto run = RunPaper(name, dir, {"outputs.trace_decimation=25"});
  ASSERT_TRUE(run.ok) << run.error;
  const std::string golden = std::string(INHAND_GOLDEN_DIR) + "/" + name + ".csv";
  if (std::getenv("INHAND_UPDATE_GOLDEN")) {
    std::filesystem::copy_file(dir + "/trace.csv", golden,
                               std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden trace rewritten: " << golden;
  }
  const auto tol = ParseTolerances(std::string(kSnapshotTolerances) + "," + extra);
  const auto d =
      DiffTraces(TraceTable::ReadCsv(dir + "/trace.csv"), TraceTable::ReadCsv(golden), tol, 1e-9);
  EXPECT_TRUE(d.equal) << d.summary << "\n  " << (d.notes.empty() ? "" : d.notes.front());
}

}  // namespace inhand::testing
