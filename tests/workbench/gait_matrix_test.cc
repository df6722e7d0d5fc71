// The axis x seed matrix of issue 10 (label `long`, `ctest --preset long`): the 2.5 cm, 50 g
// sphere turned 2 pi about +-x, +-y, +-z and (1, 1, 0)/sqrt 2 with 0.5 cm vision noise, seeds
// 1-5, on one gait controller configuration (scenarios/paper/gait_sphere.yaml), from ground
// truth: no drop, >= 2 pi about the commanded axis, the axis tilted <= 0.1 rad over the gait
// (from its first action, as rotation.off_axis_max_rad; the roll the hand-over leaves before it
// is printed, not asserted: it belongs to the grasp, not to the gait), and the mean
// rate over the whole 2 pi >= 0.3 rad/s about x and z, >= 0.2 rad/s about y.
// Issue 10's item 2, contacts that stay put (the exploring fingers touch the object in >= 95 %
// of their exploring rows and hold their 0.1 N within 0.03 N RMS, metrics.json explore.*, true
// contact force), is its own test, DISABLED_ExplorersKeepTheirContact: it is blocked by MuJoCo
// 2.2's convex contact model, which lifts a sliding 0.1 N tip off the surface with no
// controller at all (ContactSlide in contact_slide_test.cc, docs/gaits.md). Run it with
//   build/default/tests/workbench/gait_matrix_test --gtest_also_run_disabled_tests
//       --gtest_filter='*Explorers*'
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "tests/workbench/gait_measure.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

struct Case {
  const char* name;
  double x, y, z;
  double min_rate;  // [rad/s]
};

constexpr Case kAxes[] = {{"PlusX", 1, 0, 0, 0.3},
                          {"MinusX", -1, 0, 0, 0.3},
                          {"PlusY", 0, 1, 0, 0.2},
                          {"MinusY", 0, -1, 0, 0.2},
                          {"PlusZ", 0, 0, 1, 0.3},
                          {"MinusZ", 0, 0, -1, 0.3},
                          {"XY", M_SQRT1_2, M_SQRT1_2, 0, 0.2}};

class GaitMatrix : public ::testing::TestWithParam<std::tuple<Case, int>> {
 protected:
  // gait_sphere turned about the case's axis with its seed, in a fresh folder (*dir)
  auto Run(std::string* dir) const {
    const auto& [c, seed] = GetParam();
    std::ostringstream axis;
    axis << "controller.tasks[1].axis=[" << c.x << "," << c.y << "," << c.z << "]";
    *dir = testing::FreshDir("run");
    return testing::RunPaper("gait_sphere", *dir, {axis.str(), "seed=" + std::to_string(seed)});
  }
};

TEST_P(GaitMatrix, TurnsTheSphereTwoPiAboutTheCommandedAxis) {
  const auto& [c, seed] = GetParam();
  std::string dir;
  const auto r = Run(&dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(testing::Metric(r, "dropped"), 0.0);
  const auto m = testing::MeasureRotation(dir + "/trace.csv", Eigen::Vector3d(c.x, c.y, c.z));
  EXPECT_GE(m.about_axis, 2 * M_PI);
  EXPECT_LE(m.max_drift, 0.1);
  EXPECT_GE(m.rate, c.min_rate);
  const double touch = testing::Metric(r, "explore.contact_fraction");
  const double force = testing::Metric(r, "explore.force_rms_error_N");
  // where the explorers' error comes from: the release from the grip force, or after it
  std::printf(
      "%s seed %d: %.3f rad about the axis, drift %.3f rad (hand-over roll %.3f), rate %.3f "
      "rad/s, explorers touching %.2f, force error %.3f N RMS (release %.3f s, then touching "
      "%.2f, %.3f N RMS)\n",
      c.name, seed, m.about_axis, m.max_drift, m.handover_tilt, m.rate, touch, force,
      testing::Metric(r, "explore.settle_time_s"),
      testing::Metric(r, "explore.settled_contact_fraction"),
      testing::Metric(r, "explore.settled_force_rms_error_N"));
}

// issue 10 item 2 (see the file's head): blocked by the engine, so disabled, not loosened
TEST_P(GaitMatrix, DISABLED_ExplorersKeepTheirContact) {
  std::string dir;
  const auto r = Run(&dir);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(testing::Metric(r, "explore.contact_fraction"), 0.95);
  EXPECT_LE(testing::Metric(r, "explore.force_rms_error_N"), 0.03);
}

INSTANTIATE_TEST_SUITE_P(Sphere, GaitMatrix,
                         ::testing::Combine(::testing::ValuesIn(kAxes), ::testing::Range(1, 6)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) + "_seed" +
                                  std::to_string(std::get<1>(info.param));
                         });

}  // namespace
}  // namespace inhand
