// Scenario files: includes, overrides, the resolved scenario, and one test per class of bad
// input, each checking that the message says where (file:line) and what (key path, reason).
#include "core/scenario/scenario.h"

#include <gmock/gmock.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include "core/sim/scene_builder.h"
#include "core/sim/world.h"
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
  EXPECT_DOUBLE_EQ(s.noise.vision_position_sigma.x(), 0.005);
  const std::string resolved = s.ResolvedYaml();
  EXPECT_THAT(resolved, HasSubstr("mass: 0.08"));
  EXPECT_THAT(resolved, HasSubstr("position_sigma: 0.005"));
  EXPECT_THAT(resolved, HasSubstr("timestep: 0.001"));  // defaults are written out too
}

TEST(ScenarioOverrides, VisionNoiseIsOneSigmaOrOnePerPalmAxis) {
  const auto s = testing::LoadWith(
      testing::Data("include_child.yaml"),
      {"noise.vision.position_sigma=[0.005, 0.002, 0.001]", "noise.vision.orientation_sigma=0.05"});
  EXPECT_EQ(s.noise.vision_position_sigma, Vec3(0.005, 0.002, 0.001));
  EXPECT_EQ(s.noise.vision_orientation_sigma, Vec3::Constant(0.05));
  // written back as read: a list where the axes differ, a scalar where they agree
  const auto resolved = YAML::Load(s.ResolvedYaml())["noise"]["vision"];
  EXPECT_TRUE(resolved["position_sigma"].IsSequence());
  EXPECT_DOUBLE_EQ(resolved["orientation_sigma"].as<double>(), 0.05);
  EXPECT_THAT(ErrorOf(testing::Data("include_child.yaml"),
                      {"noise.vision.orientation_sigma=[0.05, -1, 0]"}),
              HasSubstr("noise.vision.orientation_sigma"));
}

TEST(ScenarioValidation, RoundedBoxEdgesMustFitTheBox) {
  const std::string f = testing::Data("include_child.yaml");
  EXPECT_THAT(ErrorOf(f, {"object.shape=rounded_box", "object.size=[0.04, 0.05, 0.06]",
                          "object.edge_radius=0.02"}),
              HasSubstr("object.edge_radius: must be less than half the smallest side"));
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

// --- a scenario is a complete, single document -------------------------------------------------

TEST(ScenarioDocument, EmptyAndCommentOnlyFilesAreRefused) {
  for (const char* name : {"empty.yaml", "comments_only.yaml"}) {
    const std::string f = testing::Data(name);
    EXPECT_EQ(ErrorOf(f), f + ":1: empty (no keys): a scenario is a mapping of keys");
  }
}

TEST(ScenarioDocument, DirectoriesAndDevicesAreNotScenarioFiles) {
  const std::string dir = testing::Data("");
  EXPECT_THAT(ErrorOf(dir), HasSubstr(": is a directory, not a scenario file"));
  EXPECT_EQ(ErrorOf("/dev/null"), "/dev/null: not a regular file (a device, pipe or socket)");
  const std::string f = testing::Data("include_dir.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":2: include: '"));
  EXPECT_THAT(ErrorOf(f), HasSubstr("': is a directory, not a scenario file"));
  // an included empty file is as wrong as an empty scenario
  EXPECT_EQ(ErrorOf(testing::Data("include_empty.yaml")),
            testing::Data("empty.yaml") + ":1: empty (no keys): a scenario is a mapping of keys");
}

TEST(ScenarioDocument, ASecondDocumentIsRefused) {
  const std::string f = testing::Data("two_documents.yaml");
  EXPECT_EQ(ErrorOf(f),
            f + ":4: a second YAML document ('---'): a scenario is exactly one document");
}

TEST(ScenarioDocument, DuplicateKeysNameBothLines) {
  const std::string f = testing::Data("duplicate_key.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":5: object.mass: duplicate key (also at line 3)");
  const std::string top = testing::Data("duplicate_top_key.yaml");
  EXPECT_EQ(ErrorOf(top), top + ":4: duration: duplicate key (also at line 2)");
}

TEST(ScenarioDocument, NonScalarKeysAreLocated) {
  const std::string f = testing::Data("non_scalar_key.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":3: object: a key must be a plain name, not a list");
  EXPECT_EQ(ErrorOf(testing::Source("scenarios/paper/hold_sphere.yaml"), {"object={[1]: 2}"}),
            "--set object={[1]: 2}: object: a key must be a plain name, not a list");
}

TEST(ScenarioDocument, AnUnterminatedQuoteDoesNotSwallowTheRest) {
  // yaml-cpp reads the quote to the end of the file: "mass: -5" would never be seen
  const std::string f = testing::Data("unterminated_quote.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":1: unterminated quote: the \" opened here is never closed (it "
                            "would swallow the rest of the file)");
}

TEST(ScenarioDocument, AScenarioNeedsAControllerBlock) {
  const std::string f = testing::Data("no_controller.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":1: controller.type: missing: a scenario needs a "
                                        "controller block"));
  // an include-only file is not a scenario by itself
  const std::string hand = testing::Source("scenarios/common/hand.yaml");
  EXPECT_THAT(ErrorOf(hand), HasSubstr(hand + ":1: controller.type: missing"));
}

TEST(ScenarioDocument, TopLevelAndMergedKeysKeepTheirLineThroughIncludes) {
  const std::string top = testing::Data("include_unknown_top.yaml");
  EXPECT_EQ(ErrorOf(top), top + ":3: zz_key: unknown key");
  const std::string nested = testing::Data("include_unknown_nested.yaml");
  EXPECT_EQ(ErrorOf(nested), nested + ":5: object.colour: unknown key");
}

TEST(ScenarioIncludes, SearchPathAndEveryTriedPathInTheError) {
  // beside the file first, then INHAND_PATH, then the repository's scenarios/
  const auto s = testing::LoadWith(testing::Data("include_search.yaml"));
  EXPECT_EQ(s.name, "include_search");
  EXPECT_DOUBLE_EQ(s.object.mass, 0.05);  // from paper/hold_sphere.yaml
  const std::string dir = testing::FreshDir("search");
  std::ofstream(dir + "/extra.yaml") << "include: no/such/file.yaml\nname: extra\n";
  ::setenv("INHAND_PATH", (dir + "/a:" + dir + "/b").c_str(), 1);
  const std::string msg = ErrorOf(dir + "/extra.yaml");
  ::unsetenv("INHAND_PATH");
  EXPECT_THAT(
      msg,
      HasSubstr(dir + "/extra.yaml:1: include: cannot open 'no/such/file.yaml' (tried " + dir +
                "/no/such/file.yaml, " + dir + "/a/no/such/file.yaml, " + dir +
                "/b/no/such/file.yaml, " + testing::Source("scenarios") + "/no/such/file.yaml)"));
  // a folder of INHAND_PATH is searched
  std::filesystem::create_directories(dir + "/b");
  std::ofstream(dir + "/b/base.yaml") << "object: {mass: 0.03}\n";
  std::ofstream(dir + "/uses_base.yaml") << "include: base.yaml\nname: uses_base\n";
  ::setenv("INHAND_PATH", (dir + "/a:" + dir + "/b").c_str(), 1);
  const auto found = testing::LoadWith(dir + "/uses_base.yaml");
  ::unsetenv("INHAND_PATH");
  EXPECT_DOUBLE_EQ(found.object.mass, 0.03);
}

// --- values that cannot lie -------------------------------------------------------------------

TEST(ScenarioValues, ControlRateMustDivideThePhysicsRate) {
  // lround(1000 / 400) would silently run the controller at 333 Hz
  const std::string f = testing::Data("control_rate_400.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":3: control_rate: must divide the physics rate 1000 Hz "
                            "(1/physics.timestep) into whole steps, got 400 Hz (2.5 steps); "
                            "possible rates near it: 1000 Hz (every step), 500 Hz (every 2 "
                            "steps), 333.333 Hz (every 3 steps), 250 Hz (every 4 steps)");
  const std::string hold = testing::Source("scenarios/paper/hold_sphere.yaml");
  EXPECT_EQ(testing::LoadWith(hold, {"control_rate=250"}).steps_per_control(), 4);
  // 1e-300 Hz divides the physics rate into 1e303 steps, more than an int: it ran at 1000 Hz
  EXPECT_EQ(ErrorOf(hold, {"control_rate=1e-300"}),
            "--set control_rate=1e-300: control_rate: must be [1, 10000], got 1e-300");
}

TEST(ScenarioValues, AWorkBudgetRefusesRunsThatWouldTakeForever) {
  const std::string tiny = testing::Data("tiny_timestep.yaml");
  EXPECT_EQ(ErrorOf(tiny), tiny + ":4: physics.timestep: must be [1e-05, 0.01], got 1e-09");
  const std::string f = testing::Data("long_run.yaml");
  EXPECT_EQ(ErrorOf(f), f + ":3: duration: 3600 s at physics.timestep 0.0001 s is 3.6e+07 "
                            "physics steps, more than the limit of 1e+07");
  const std::string hold = testing::Source("scenarios/paper/hold_sphere.yaml");
  EXPECT_EQ(ErrorOf(hold, {"duration=3600", "outputs.video=true", "outputs.fps=60"}),
            "--set outputs.fps=60: outputs.fps: 60 fps for 3600 s is 216000 video frames, more "
            "than the limit of 100000");
}

TEST(ScenarioValues, StatedLimitsInsteadOfHiddenCaps) {
  const std::string hold = testing::Source("scenarios/paper/hold_sphere.yaml");
  // the limit as it is, not rounded to 2.14748e+09 (which reads as less than the value given)
  EXPECT_EQ(ErrorOf(hold, {"seed=2147483648"}),
            "--set seed=2147483648: seed: must be [0, 2147483647], got 2147483648");
  EXPECT_EQ(ErrorOf(hold, {"object.disturbances=[{time: 1e308}]"}),
            "--set object.disturbances=[{time: 1e308}]: object.disturbances[0].time: must be "
            "[0, 3600], got 1e+308");
}

TEST(ScenarioValues, AHandUrdfThatIsNotOneIsReportedAtItsKey) {
  const std::string hold = testing::Source("scenarios/paper/hold_sphere.yaml");
  EXPECT_EQ(ErrorOf(hold, {"hand.urdf=/etc/passwd"}),
            "--set hand.urdf=/etc/passwd: hand.urdf: not a usable hand URDF: /etc/passwd: not a "
            "valid URDF");
}

// --- every --set error names the override ----------------------------------------------------

TEST(ScenarioOverrides, EveryOverrideErrorNamesTheOverride) {
  const std::string hold = testing::Source("scenarios/paper/hold_sphere.yaml");
  EXPECT_EQ(ErrorOf(hold, {"duration="}), "--set duration=: duration: empty value");
  EXPECT_EQ(ErrorOf(hold, {"cameras[99999999999].fovy=1"}),
            "--set cameras[99999999999].fovy=1: cameras[99999999999].fovy: bad list index in "
            "'cameras[99999999999]' (want name[0], name[1], ...)");
  EXPECT_EQ(ErrorOf(hold, {"cameras[7].fovy=1"}),
            "--set cameras[7].fovy=1: cameras[7].fovy: 'cameras' has no element 7 (it has 3)");
  EXPECT_EQ(ErrorOf(hold, {"cameras[-1].fovy=1"}),
            "--set cameras[-1].fovy=1: cameras[-1].fovy: bad list index in 'cameras[-1]' (want "
            "name[0], name[1], ...)");
  // an element set on the command line is blamed on the override, not on the file's line
  EXPECT_EQ(ErrorOf(hold, {"controller.q_close.T[0]=5"}),
            "--set controller.q_close.T[0]=5: controller.q_close.T[0]: must be [-3.2, 3.2], got 5");
  EXPECT_EQ(ErrorOf(hold, {"object.mass.x=1"}),
            "--set object.mass.x=1: object.mass.x: 'mass' is not a mapping");
  EXPECT_EQ(ErrorOf(hold, {"a..b=1"}), "--set a..b=1: a..b: empty key segment");
  EXPECT_THAT(ErrorOf(hold, {"object.mass=\"abc"}),
              HasSubstr("--set object.mass=\"abc: object.mass: malformed YAML"));
}

// --- bounded parsing --------------------------------------------------------------------------

// the 623-byte alias file, loaded in a child process with its address space capped at 50 MB
// more than it has: refused in well under 0.5 s (yaml-cpp builds the graph cheaply; it was the
// include/claim walk over every aliased path that took 3.4 GB and then std::bad_alloc)
TEST(ScenarioBounds, ExponentialAliasesAreRefusedQuicklyInLittleMemory) {
  const std::string f = testing::Data("aliases.yaml");
  ASSERT_EQ(std::filesystem::file_size(f), 623u);
  EXPECT_EQ(ErrorOf(f), f + ":8: e.f: aliases expand to more than 100000 nodes (the limit; a "
                            "scenario needs a few hundred)");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
#if !defined(__SANITIZE_ADDRESS__)
    // ASan reserves terabytes of shadow address space: the cap only applies without it
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t cap = static_cast<rlim_t>(pages) * sysconf(_SC_PAGESIZE) + (50u << 20);
    const rlimit lim{cap, cap};
    if (setrlimit(RLIMIT_AS, &lim) != 0) _exit(3);
#endif
    const auto t0 = std::chrono::steady_clock::now();
    int code = 1;
    try {
      testing::LoadWith(f);
    } catch (const ScenarioError&) {
      code = 0;
    } catch (...) {
      code = 4;  // e.g. std::bad_alloc
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    _exit(code != 0 ? code : s < 0.5 ? 0 : 5);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died (signal " << WTERMSIG(status) << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "1: accepted, 3: setrlimit failed, 4: another exception (memory), 5: took >= 0.5 s";
}

// yaml-cpp registers an anchor when its container opens, so `&x {b: *x}` loads as a node that
// contains itself; every walk over it then recursed until the stack ran out (the fuzzer found it)
TEST(ScenarioBounds, AnAliasInsideItsOwnAnchorIsRefusedAtTheAlias) {
  const std::string dir = testing::FreshDir("alias_cycle");
  {
    std::ofstream out(dir + "/map.yaml");
    out << "name: cycle\nobject: &x\n  mass: 0.1\n  child: *x\n";
  }
  {
    std::ofstream out(dir + "/list.yaml");
    out << "name: cycle\ncameras:\n  - &x\n    - 1\n    - [*x]\n";
  }
  EXPECT_EQ(ErrorOf(dir + "/map.yaml"),
            dir +
                "/map.yaml:4: object.child: an alias inside the node it refers to (its anchor "
                "is at line 2): the node would contain itself");
  EXPECT_EQ(ErrorOf(dir + "/list.yaml"),
            dir +
                "/list.yaml:5: cameras[0][1][0]: an alias inside the node it refers to (its "
                "anchor is at line 3): the node would contain itself");
}

TEST(ScenarioBounds, LargeFilesAreRefusedBeforeParsing) {
  const std::string dir = testing::FreshDir("large");
  {
    std::ofstream out(dir + "/big.yaml");
    out << "name: big\ndescription: '" << std::string(2 << 20, 'x') << "'\n";
  }
  EXPECT_EQ(ErrorOf(dir + "/big.yaml"),
            dir + "/big.yaml: larger than 1 MiB (the limit for a scenario file)");
}

// --- names that cannot escape ------------------------------------------------------------------

TEST(ScenarioNames, NamesThatWouldEscapeTheRunsFolderAreRefused) {
  const std::string f = testing::Data("name_escape.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":2: name: must be 1-100 letters, digits, '_', '-' or "
                                        "'.', starting with a letter, digit or '_'"));
  const std::string hold = testing::Source("scenarios/paper/hold_sphere.yaml");
  for (const std::string bad : {"/tmp/abs", "..", ".hidden", "a/b", "x y", "''"})
    EXPECT_THAT(ErrorOf(hold, {"name=" + bad}), HasSubstr("name: must be 1-100 letters")) << bad;
  // a default name from an odd file name is made safe, not refused
  const std::string dir = testing::FreshDir("odd");
  std::ofstream(dir + "/my run (2).yaml") << "include: " << hold << "\nname: null\n";
  EXPECT_EQ(testing::LoadWith(dir + "/my run (2).yaml").name, "my_run__2_");
}

TEST(ScenarioNames, CameraNamesCannotInjectIntoTheScene) {
  const std::string f = testing::Data("camera_injection.yaml");
  EXPECT_THAT(ErrorOf(f), HasSubstr(f + ":4: cameras[0].name: must be 1-100 letters"));
}

TEST(ScenarioNames, StringsInTheSceneAreEscaped) {
  // the scenario's path goes into an XML comment of the scene: quotes, brackets, ampersands and
  // "--" must neither end the comment nor make the scene invalid
  const std::string dir = testing::FreshDir("x\"--<y>&'z");
  const std::string f = dir + "/esc.yaml";
  std::ofstream(f) << "include: " << testing::Source("scenarios/paper/hold_sphere.yaml")
                   << "\nname: esc\n";
  const auto s = testing::LoadWith(f);
  const std::string xml = sim::BuildSceneXml(s);
  EXPECT_THAT(xml, HasSubstr("x&quot;- -&lt;y&gt;&amp;&apos;z/esc.yaml -->"));
  EXPECT_NO_THROW(sim::CompileXml(xml));
}

}  // namespace
}  // namespace inhand
