// Helpers for the workbench tests: MuJoCo guards, temporary run folders, short scenario runs.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/workbench.h"
#include "core/scenario/scenario.h"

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

}  // namespace inhand::testing
