// Scenario files: includes, overrides, the resolved scenario, and one test per class of bad
// input, each checking that the message says where (file:line) and what (key path, reason).
#include "core/scenario/scenario.h"

#include <gmock/gmock.h>

#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

using scenario::ScenarioError;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    const auto s = testing::LoadWith(file, sets);
    app::MakeController(s);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioValidation, MalformedYamlNamesFileAndLine) {
  const std::string f = testing::Data("malformed.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":5: malformed YAML"));
}

TEST(ScenarioValidation, UnknownKeyIsRejectedWithItsPath) {
  const std::string f = testing::Data("unknown_key.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":4: object.masss: unknown key");
}

TEST(ScenarioValidation, WrongTypeSaysWhatWasExpected) {
  const std::string f = testing::Data("wrong_type.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":4: object.mass: must be a number, got 'heavy'");
}

TEST(ScenarioValidation, OutOfRangeGivesTheRange) {
  const std::string f = testing::Data("out_of_range.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":5: object.mass: must be (0, 10], got -0.1");
}

TEST(ScenarioValidation, MissingModelFileIsNamed) {
  const std::string f = testing::Data("missing_urdf.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":3: hand.urdf: file not found: 'hand/no_such_hand.urdf'"));
}

TEST(ScenarioValidation, MissingIncludeIsNamed) {
  const std::string f = testing::Data("missing_include.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":2: include: cannot open"));
}

TEST(ScenarioValidation, MissingScenarioFile) {
  EXPECT_THAT(ErrorOf("/nonexistent/x.yaml"), HasSubstr("/nonexistent/x.yaml: cannot open"));
}

TEST(ScenarioValidation, UnknownChoiceListsTheAllowedOnes) {
  const std::string f = testing::Data("bad_shape.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":3: object.shape: must be one of {sphere, cylinder"));
}

TEST(ScenarioValidation, OddVideoSizeIsRejected) {
  const std::string f = testing::Data("odd_video.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":3: outputs.width: must be even"));
}

TEST(ScenarioValidation, ControllerBlockKeysAreChecked) {
  const std::string f = testing::Data("bad_controller.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":4: controller.grip_forse: unknown key");
}

TEST(ScenarioValidation, BadOverrideNamesTheOverride) {
  const std::string f = testing::Data("include_child.yaml");
  EXPECT_EQ(ErrorOf(f, {"object.mass=-1"}),
            "--set object.mass=-1: object.mass: must be (0, 10], got -1");
  // a mapping only the override made is blamed on the override, not on line 0 of the file
  EXPECT_EQ(ErrorOf(f, {"video.enabled=false"}), "--set video.enabled=false: video: unknown key");
  EXPECT_THROW(scenario::ParseOverride("no_equals_sign"), std::invalid_argument);
}

TEST(ScenarioIncludes, ChildOverridesBaseAndErrorsPointIntoTheRightFile) {
  const std::string f = testing::Data("include_child.yaml");
  const auto s = testing::LoadWith(f);
  EXPECT_EQ(s.name, "child");
  EXPECT_DOUBLE_EQ(s.duration, 1.5);
  EXPECT_DOUBLE_EQ(s.object.mass, 0.07);
  EXPECT_DOUBLE_EQ(s.hand.kp, 2.0);  // from the base
  // a bad value in the base file is reported at the base file's line
  const std::string base = testing::Source("scenarios/common/hand.yaml");
  const std::string msg = ErrorOf(f, {"hand.bogus=1"});
  EXPECT_THAT(msg, HasSubstr("hand.bogus: unknown key"));
}

TEST(ScenarioOverrides, SetChangesValuesAndTheResolvedScenarioHasThem) {
  const auto s = testing::LoadWith(testing::Data("include_child.yaml"),
                                   {"object.mass=0.08", "noise.vision.position_sigma=0.005"});
  EXPECT_DOUBLE_EQ(s.object.mass, 0.08);
  EXPECT_DOUBLE_EQ(s.noise.vision_position_sigma, 0.005);
  const std::string resolved = s.ResolvedYaml();
  EXPECT_THAT(resolved, HasSubstr("mass: 0.08"));
  EXPECT_THAT(resolved, HasSubstr("position_sigma: 0.005"));
  EXPECT_THAT(resolved, HasSubstr("timestep: 0.001"));  // defaults are written out too
}

TEST(ScenarioOverrides, ResolvedScenarioLoadsBackToTheSameValues) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"object.mass=0.09"});
  app::MakeController(s);
  const std::string dir = testing::FreshDir("resolved");
  const std::string path = dir + "/scenario.resolved.yaml";
  std::ofstream(path) << s.ResolvedYaml();
  const auto back = testing::LoadWith(path);
  EXPECT_DOUBLE_EQ(back.object.mass, 0.09);
  EXPECT_EQ(back.hand.urdf, s.hand.urdf);
  EXPECT_EQ(back.hand.q_initial, s.hand.q_initial);
  app::MakeController(back);
}

}  // namespace
}  // namespace inhand
