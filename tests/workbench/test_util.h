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

// the current test raises MuJoCo warnings on purpose (tests/workbench/mujoco_guard.cc fails any
// other test that does)
void AllowMujocoWarnings();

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

// Snapshot tolerances, by unit. The same binary on the same machine reproduces a trace exactly;
// these absorb floating-point differences between compilers and CPUs while still catching any
// change in behaviour. Every pattern names columns of one unit only (a prefix such as
// "finger/*" spans newtons, metres and codes: it once held contact points to 5 cm); columns
// listed nowhere (commanded values, task codes) must match to 1e-9.
struct UnitTolerance {
  const char* unit;
  double abs;
  std::vector<std::string> columns;  // names, or prefixes ending in '*'
};

// each finger's column `suffix` ("force*" -> "finger/T/force*", ...)
inline std::vector<std::string> PerFinger(const std::string& suffix) {
  std::vector<std::string> out;
  for (const char* f : {"T", "F", "M", "R"})
    out.push_back(std::string("finger/") + f + "/" + suffix);
  return out;
}

inline const std::vector<UnitTolerance>& SnapshotUnits() {
  static const std::vector<UnitTolerance> units = [] {
    std::vector<UnitTolerance> u = {
        {"m", 5e-4, {"obj/true/pos/*", "obj/est/pos/*", "obj/target/pos/*"}},
        {"N", 0.05, PerFinger("force*")},  // force, force_des, force_true
        {"rad", 5e-3, {"joint/*", "obj/true/rel_rot/*", "obj/true/cum_rot/*", "task/des_rot/*"}},
        {"1 (unit quaternion)", 5e-3, {"obj/true/quat/*", "obj/est/quat/*", "obj/target/quat/*"}},
        {"m/s", 5e-3, {"obj/true/vel/*"}},
        {"rad/s", 0.05, {"obj/true/angvel/*"}},
        {"code", 0.0, {"task/state", "task/phase"}},
    };
    for (const std::string& c : PerFinger("point*"))
      u[0].columns.push_back(c);  // point, point_true
    for (const char* code : {"contact", "role", "primitive"})
      for (const std::string& c : PerFinger(code)) u.back().columns.push_back(c);
    return u;
  }();
  return units;
}

// SnapshotUnits as "column=abs,..." (ParseTolerances)
inline std::string SnapshotTolerances() {
  std::string out;
  for (const auto& u : SnapshotUnits())
    for (const auto& c : u.columns)
      out += (out.empty() ? "" : ",") + c + "=" + std::to_string(u.abs);
  return out;
}

// Runs scenarios/paper/<name>.yaml with the trace decimated 25x and compares it with
// tests/workbench/golden/<name>.csv within SnapshotTolerances() plus `extra` (later entries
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
  const auto tol = ParseTolerances(SnapshotTolerances() + "," + extra);
  const auto d =
      DiffTraces(TraceTable::ReadCsv(dir + "/trace.csv"), TraceTable::ReadCsv(golden), tol, 1e-9);
  EXPECT_TRUE(d.equal) << d.summary << "\n  " << (d.notes.empty() ? "" : d.notes.front());
}

}  // namespace inhand::testing
