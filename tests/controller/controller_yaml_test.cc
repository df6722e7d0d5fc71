// The YAML side of the task description: bad CTasks and controller blocks fail with the file,
// the line and the key path of the problem.
#include "core/scenario/controller_yaml.h"

#include <gtest/gtest.h>

#include "tests/controller/test_util.h"

namespace inhand::scenario {
namespace {

constexpr const char* kGrasp = R"(type: manipulation
grasp:
  points: {T: [0.097, 0, 0.02], F: [0.081, 0.022, 0.084], M: [0.076, 0, 0.091], R: [0.081, -0.022, 0.084]}
)";

// builds the controller from `text` (a controller block, file "task.yaml"); returns the error
std::string Error(const std::string& text) {
  auto sources = std::make_shared<Sources>();
  sources->main_file = "task.yaml";
  const Reader r(YAML::Load(text), "controller", sources, nullptr);
  try {
    BuildController(r, testing::Hand());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerYaml, BuildsAManipulationController) {
  EXPECT_EQ(Error(std::string(kGrasp) + R"(tasks:
  - {type: hold, duration: 1}
  - type: manipulate
    motion: [{rotation: [0.2, 0, 0], duration: 2}]
  - {type: regrasp, cycles: 2}
)"),
            "");
}

TEST(ControllerYaml, UnknownPrimitiveNamesFileAndLine) {
  const std::string e = Error(std::string(kGrasp) + R"(tasks:
  - type: ctask
    fingers:
      R:
        - {primitive: wiggle, until: time, duration: 1}
)");
  EXPECT_NE(e.find("task.yaml:8: controller.tasks[0].fingers.R[0].primitive: must be one of"),
            std::string::npos)
      << e;
}

TEST(ControllerYaml, FingerNotInTheHand) {
  const std::string e = Error(std::string(kGrasp) + R"(tasks:
  - type: ctask
    fingers:
      X:
        - {primitive: hybrid, until: reached}
)");
  EXPECT_NE(e.find("task.yaml:8: controller.tasks[0].fingers.X: 'X' is not a finger"),
            std::string::npos)
      << e;
}

TEST(ControllerYaml, UnreachableStateAndMissingTransition) {
  std::string e = Error(std::string(kGrasp) + R"(tasks:
  - type: ctask
    fingers:
      R:
        - primitive: hybrid
          entry: {contact: true, role: explore}
          until: reached
)");
  EXPECT_NE(e.find("task.yaml:9: controller.tasks[0].fingers.R[0].entry: entry state "
                   "{contact, explore} is unreachable"),
            std::string::npos)
      << e;
  e = Error(std::string(kGrasp) + R"(tasks:
  - type: ctask
    fingers:
      M:
        - {primitive: hybrid}
        - {primitive: composite, entry: {role: explore}, until: force_settled}
)");
  EXPECT_NE(e.find("task.yaml:8: controller.tasks[0].fingers.M[0].until: missing transition"),
            std::string::npos)
      << e;
}

TEST(ControllerYaml, EveryFingerNeedsASetPoint) {
  const std::string e = Error(R"(type: manipulation
grasp:
  points: {T: [0.097, 0, 0.02], F: [0.081, 0.022, 0.084], M: [0.076, 0, 0.091]}
)");
  EXPECT_NE(e.find("controller.grasp.points.R: missing"), std::string::npos) << e;
}

TEST(ControllerYaml, GaitLimitsAreCheckedWhereTheyAreWritten) {
  EXPECT_EQ(Error(std::string(kGrasp) + "gait: {guard_dwell: 0.03, release_band: 0.15}\n"), "");
  const std::string e = Error(std::string(kGrasp) + "gait: {max_step: 0.1, min_step: 0.2}\n");
  EXPECT_NE(e.find("task.yaml:4: controller.gait.min_step: must not exceed max_step"),
            std::string::npos)
      << e;
  const std::string r = Error(std::string(kGrasp) + "gait: {release_band: -1}\n");
  EXPECT_NE(r.find("controller.gait.release_band"), std::string::npos) << r;
  EXPECT_EQ(Error(std::string(kGrasp) + "gait: {off_axis_gain: 0.08}\n"), "");
  const std::string g = Error(std::string(kGrasp) + "gait: {off_axis_gain: 2}\n");
  EXPECT_NE(g.find("controller.gait.off_axis_gain"), std::string::npos) << g;
  EXPECT_EQ(Error(std::string(kGrasp) + "gait: {pair_order: false, down: [0, 0, 1]}\n"), "");
  const std::string d = Error(std::string(kGrasp) + "gait: {down: [0, 0, 0]}\n");
  EXPECT_NE(d.find("controller.gait.down: must not be zero"), std::string::npos) << d;
  const std::string c = Error(std::string(kGrasp) + "gait: {circle_angle: 2}\n");
  EXPECT_NE(c.find("controller.gait.circle_angle"), std::string::npos) << c;
}

TEST(ControllerYaml, TheEstimatorsAssumedVisionNoiseIsOneSigmaOrOnePerPalmAxis) {
  EXPECT_EQ(Error(std::string(kGrasp) + "estimator: {orientation_sigma: 0.05}\n"), "");
  EXPECT_EQ(Error(std::string(kGrasp) + "estimator: {orientation_sigma: [0.05, 0.05, -1]}\n"), "");
  const std::string e =
      Error(std::string(kGrasp) + "estimator: {orientation_sigma: [0.05, 2, 0]}\n");
  EXPECT_NE(e.find("task.yaml:4: controller.estimator.orientation_sigma"), std::string::npos) << e;
  const std::string d = Error(std::string(kGrasp) + "estimator: {innovation_time: -1}\n");
  EXPECT_NE(d.find("controller.estimator.innovation_time"), std::string::npos) << d;
}

TEST(ControllerYaml, TheGripSolverIsAnOptionWithABoundedPyramid) {
  EXPECT_EQ(Error(std::string(kGrasp) + "grip_solver: true\ngrip_edges: 8\n"), "");
  const std::string e = Error(std::string(kGrasp) + "grip_solver: true\ngrip_edges: 2\n");
  EXPECT_NE(e.find("task.yaml:5: controller.grip_edges"), std::string::npos) << e;
  const std::string b = Error(std::string(kGrasp) + "grip_solver: maybe\n");
  EXPECT_NE(b.find("task.yaml:4: controller.grip_solver"), std::string::npos) << b;
}

TEST(ControllerYaml, TheTangentialForceLoopHasAGainABoundAndAPart) {
  EXPECT_EQ(Error(std::string(kGrasp) +
                  "tangential_gain: 20\ntangential_max_offset: 0.01\ntangential_part: internal\n"),
            "");
  const std::string e = Error(std::string(kGrasp) + "tangential_gain: -1\n");
  EXPECT_NE(e.find("task.yaml:4: controller.tangential_gain"), std::string::npos) << e;
  const std::string b = Error(std::string(kGrasp) + "tangential_max_offset: 0\n");
  EXPECT_NE(b.find("task.yaml:4: controller.tangential_max_offset"), std::string::npos) << b;
  const std::string p = Error(std::string(kGrasp) + "tangential_part: moment\n");
  EXPECT_NE(p.find("task.yaml:4: controller.tangential_part"), std::string::npos) << p;
  EXPECT_EQ(Error(std::string(kGrasp) +
                  "tangential_gain: 20\ntangential_grasp_only: true\ntangential_hold_time: 2\n"),
            "");
  const std::string h = Error(std::string(kGrasp) + "tangential_hold_time: -1\n");
  EXPECT_NE(h.find("task.yaml:4: controller.tangential_hold_time"), std::string::npos) << h;
  const std::string g = Error(std::string(kGrasp) + "tangential_grasp_only: 2\n");
  EXPECT_NE(g.find("task.yaml:4: controller.tangential_grasp_only"), std::string::npos) << g;
}

}  // namespace
}  // namespace inhand::scenario
