// A MuJoCo warning fails the test that raised it (as in the render tests), unless the test calls
// testing::AllowMujocoWarnings() because it drives the simulation past MuJoCo's limits on
// purpose. The warnings are counted per test; the global tear-down fails the run (ctest runs each
// test in a process of its own, so that is the test) and stderr names the test and the warning.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/sim/world.h"
#include "tests/workbench/test_util.h"

namespace inhand::testing {
namespace {

bool g_allowed = false;

class MujocoWarningGuard : public ::testing::EmptyTestEventListener {
 public:
  void OnTestStart(const ::testing::TestInfo&) override {
    sim::InstallMujocoHandlers();
    g_allowed = false;
    before_ = sim::MujocoWarningCount();
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const int n = sim::MujocoWarningCount() - before_;
    if (n > 0 && !g_allowed) {
      std::fprintf(stderr, "%s.%s: %d MuJoCo warning(s), the last: %s\n", info.test_suite_name(),
                   info.name(), n, sim::LastMujocoWarning().c_str());
      ++failed_;
    }
  }
  int failed() const { return failed_; }

 private:
  int before_ = 0;
  int failed_ = 0;
};

MujocoWarningGuard* g_guard = nullptr;

class MujocoWarningCheck : public ::testing::Environment {
 public:
  void TearDown() override {
    EXPECT_EQ(g_guard->failed(), 0) << "tests raised MuJoCo warnings (see above)";
  }
};

const bool kInstalled = [] {
  g_guard = new MujocoWarningGuard;
  ::testing::UnitTest::GetInstance()->listeners().Append(g_guard);  // gtest owns it
  ::testing::AddGlobalTestEnvironment(new MujocoWarningCheck);
  return true;
}();

}  // namespace

void AllowMujocoWarnings() { g_allowed = true; }

}  // namespace inhand::testing
