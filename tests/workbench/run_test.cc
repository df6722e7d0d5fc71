// Whole runs: the hold scenarios' acceptance from ground truth, determinism, the snapshot of
// the hold trace, and what a failed, interrupted or refused run leaves behind.
#include <gmock/gmock.h>
#include <sys/mount.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/commands.h"
#include "app/run_folder.h"
#include "core/sim/scene_builder.h"
#include "core/sim/world.h"
#include "core/trace/metrics.h"
#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

nlohmann::json Manifest(const std::string& dir) {
  return nlohmann::json::parse(testing::ReadFile(dir + "/manifest.json"));
}

// every file under `dir` but the manifest, relative and sorted: what "files" must list
std::vector<std::string> FilesIn(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel != "manifest.json") out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

class HoldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(HoldTest, HandTakesTheObjectAndHoldsItAfterRelease) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/" + GetParam() + ".yaml"));
  const auto r = testing::RunQuiet(s, testing::FreshDir("run"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "ok") << r.outcome.reason;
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
  EXPECT_EQ(m.Values(), r.metrics);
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
  EXPECT_EQ(Manifest(dir)["files"].get<std::vector<std::string>>(), FilesIn(dir));
  EXPECT_FALSE(fs::exists(dir + "/" + app::kLockFile)) << "the lock goes with the run";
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
  EXPECT_THAT(manifest, HasSubstr("\"mujoco_version\": \"2.2.2\""));
  const auto j = Manifest(dir);
  EXPECT_THAT(j["compiler"].get<std::string>(), ::testing::MatchesRegex("(GCC|Clang) .*[0-9]"));
  EXPECT_THAT(j["started_utc"].get<std::string>(),
              ::testing::MatchesRegex("20[0-9][0-9]-[0-9][0-9]-[0-9][0-9]T[0-9:]+Z"));
  EXPECT_EQ(j["overrides"], nlohmann::json::array());
  EXPECT_EQ(j["files"].get<std::vector<std::string>>(), FilesIn(dir));
  EXPECT_FALSE(fs::exists(dir + "/" + app::kLockFile));
  EXPECT_FALSE(fs::exists("MUJOCO_LOG.TXT"));
}

TEST(RunFolder, ARunIntoAFolderAnotherRunHoldsIsRefusedNamingTheHolder) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"duration=0.2"});
  const std::string dir = testing::FreshDir("held");
  {
    const app::RunFolder other(dir, "pid 4242 on somewhere: inhand run x.yaml", false);
    try {
      testing::RunQuiet(s, dir);
      FAIL() << "a held folder must be refused";
    } catch (const app::RunFolderRefused& e) {
      EXPECT_THAT(e.what(), HasSubstr("in use by another run (pid 4242 on somewhere"));
    }
    const app::RunFolderState st = app::ReadRunFolder(dir);
    EXPECT_FALSE(st.has_manifest);
    EXPECT_FALSE(fs::exists(dir + "/trace.partial.csv")) << "the refused run wrote nothing";
  }
  EXPECT_TRUE(testing::RunQuiet(s, dir).ok) << "free again once the holder is gone";
}

TEST(RunFolder, APreviousRunIsRefusedUnlessReplaced) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"duration=0.2"});
  const std::string dir = testing::FreshDir("again");
  ASSERT_TRUE(testing::RunQuiet(s, dir).ok);
  std::ofstream(dir + "/video.mp4") << "a previous run's video";
  std::ofstream(dir + "/notes.txt") << "the user's own file";
  try {
    testing::RunQuiet(s, dir);
    FAIL() << "a folder holding a run must be refused";
  } catch (const app::RunFolderRefused& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds a previous run (complete); pass --force"));
  }
  EXPECT_TRUE(fs::exists(dir + "/video.mp4")) << "a refused run deletes nothing";
  app::RunOptions o;
  o.out_dir = dir;
  o.figures = false;
  o.replace_existing = true;
  ASSERT_TRUE(app::Run(s, o).ok);
  EXPECT_FALSE(fs::exists(dir + "/video.mp4")) << "--force removes the previous run's outputs";
  EXPECT_TRUE(fs::exists(dir + "/notes.txt")) << "and only those";
  EXPECT_THAT(Manifest(dir)["files"].get<std::vector<std::string>>(),
              ::testing::Not(::testing::Contains("notes.txt")));
}

TEST(RunFolder, AStopRequestEndsTheRunAfterATickWithItsCompleteRowsAndAnInterruptedManifest) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"));
  const std::string dir = testing::FreshDir("stop");
  volatile std::sig_atomic_t stop = 0;
  std::atomic<bool> done = false;
  // a signal handler would set it the same way, at any moment of the loop
  std::thread stopper([&] {
    while (!done && !fs::exists(dir + "/trace.partial.csv"))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = SIGTERM;
  });
  app::RunOptions o;
  o.out_dir = dir;
  o.figures = false;
  o.stop = &stop;
  const auto r = app::Run(s, o);
  done = true;
  stopper.join();
  ASSERT_EQ(r.status, "interrupted") << r.error;
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_LT(r.simulated_seconds, s.duration);
  const auto j = Manifest(dir);
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["signal"], "SIGTERM");
  EXPECT_EQ(j["files"].get<std::vector<std::string>>(), FilesIn(dir));
  EXPECT_FALSE(fs::exists(dir + "/metrics.json"));
  EXPECT_FALSE(fs::exists(dir + "/trace.csv"));
  // every row is whole, and the last one is the time reached
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.partial.csv");
  ASSERT_GT(t.rows(), 0u);
  EXPECT_DOUBLE_EQ(t.time().back(), j["simulated_seconds"].get<double>());
  const app::RunFolderState st = app::ReadRunFolder(dir);
  EXPECT_THAT(st.Describe(), HasSubstr("interrupted by SIGTERM at t="));
  EXPECT_EQ(st.trace.filename(), "trace.partial.csv");
}

TEST(RunFolder, AFolderWhoseRunWasKilledSaysSo) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"duration=0.2"});
  const std::string dir = testing::FreshDir("killed");
  ASSERT_TRUE(testing::RunQuiet(s, dir).ok);
  // what SIGKILL after metrics.json leaves: the first manifest, a lock file nobody holds
  auto j = Manifest(dir);
  j["status"] = "running";
  std::ofstream(dir + "/manifest.json") << j.dump(2);
  std::ofstream(dir + "/" + app::kLockFile) << "pid 1 on here since then\n";
  const app::RunFolderState st = app::ReadRunFolder(dir);
  EXPECT_FALSE(st.complete());
  EXPECT_FALSE(st.in_progress);
  EXPECT_THAT(st.Describe(), HasSubstr("no process holds the folder (killed or crashed)"));
  // while a run holds it, it is "still running"
  fs::remove(dir + "/" + app::kLockFile);
  fs::remove(dir + "/manifest.json");
  {
    app::RunFolder live(dir, "pid 77 on here", true);
    live.WriteManifest(j.dump(2), false);
    EXPECT_THAT(app::ReadRunFolder(dir).Describe(), HasSubstr("still running (pid 77 on here)"));
  }
}

// A full disk: a tmpfs of 512 KiB (root only; skipped with a message elsewhere) fills while the
// trace streams. The run fails with exit 1 naming the file and the system's message, and its
// manifest (written from the lock file's space reserve) lists exactly the files there.
TEST(RunFolder, AFullDiskFailsTheRunWithTheFileAndTheSystemsMessage) {
  const std::string mnt = testing::FreshDir("tmpfs");
  if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=512k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno)
                 << "; needs root): the full-disk test did not run";
  struct Unmount {
    std::string path;
    ~Unmount() { umount2(path.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const std::string dir = mnt + "/run";
  app::RunArgs a;
  a.scenario = testing::Source("scenarios/paper/hold_sphere.yaml");
  a.out = dir;
  a.quiet = true;
  ::testing::internal::CaptureStderr();
  const int rc = app::CmdRun(a);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 1) << err;
  EXPECT_THAT(err, HasSubstr(dir + "/trace.partial.csv: cannot write: No space left on device"));
  const auto j = Manifest(dir);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_THAT(j["error"].get<std::string>(), HasSubstr("No space left on device"));
  EXPECT_EQ(j["files"].get<std::vector<std::string>>(), FilesIn(dir));
  EXPECT_THAT(j["files"].get<std::vector<std::string>>(), ::testing::Contains("trace.partial.csv"));
  EXPECT_FALSE(fs::exists(dir + "/metrics.json"));
  // the partial trace holds whole rows only
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.partial.csv", true);
  EXPECT_GT(t.rows(), 0u);
  EXPECT_FALSE(t.cut_last_row());
}

// export-scene and the run's scene.xml carry a keyframe "initial": MuJoCo loads it back as the
// hand's initial posture (joints and servo targets) with the object where the run starts it
TEST(Scene, KeyframeInitialHoldsTheRunsInitialPosture) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"));
  const std::string xml = sim::BuildSceneXml(s);
  const sim::World world(s, xml);
  const sim::ModelPtr m = sim::CompileXml(app::SceneWithInitialKeyframe(xml, world));
  ASSERT_EQ(m->nkey, 1);
  EXPECT_STREQ(m->names + m->name_keyadr[0], "initial");
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(m->key_qpos[i], world.data()->qpos[i]) << i;
  for (Finger f : kAllFingers)
    for (int j = 0; j < kJointsPerFinger; ++j) {
      const int k = Index(f) * kJointsPerFinger + j;
      const int jnt = mj_name2id(m.get(), mjOBJ_JOINT, sim::SceneNames::Joint(f, j).c_str());
      const int act = mj_name2id(m.get(), mjOBJ_ACTUATOR, sim::SceneNames::Joint(f, j).c_str());
      EXPECT_EQ(m->key_qpos[m->jnt_qposadr[jnt]], s.hand.q_initial[k]) << k;
      EXPECT_EQ(m->key_ctrl[act], s.hand.q_initial[k]) << k;
    }
  EXPECT_NE(s.hand.q_initial, JointVector::Zero()) << "a posture that is not the straight hand";
}

// How a run ended, from ground truth and the controller's timeouts: each bad ending is an
// outcome with its time and reason in metrics.json and the manifest (the CLI exits 1 on them,
// tests/workbench/cli_smoke_test.sh).
TEST(Outcome, AGraspThatCannotBecomeStableInItsTimeoutIsNeverReleased) {
  const std::string dir = testing::FreshDir("never");
  const auto r = testing::RunPaper("fig8_sphere_rotate_x", dir, {"controller.grasp.timeout=0.3"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "never_released");
  EXPECT_THAT(r.outcome.reason, HasSubstr("grasp timeout"));
  EXPECT_NEAR(r.outcome.time, 0.3, 0.01);
  EXPECT_LT(r.simulated_seconds, 0.5) << "a fault ends the run";
  EXPECT_THAT(testing::ReadFile(dir + "/metrics.json"),
              HasSubstr("\"status\": \"never_released\""));
}

TEST(Outcome, ATaskPastItsTimeoutIsStuck) {
  const std::string dir = testing::FreshDir("stuck");
  const auto r = testing::RunPaper("fig8_sphere_rotate_x", dir, {"controller.tasks[1].timeout=1"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "stuck");
  EXPECT_EQ(r.outcome.reason, "task timeout in phase 'task'");
  const std::string manifest = testing::ReadFile(dir + "/manifest.json");
  EXPECT_THAT(manifest, HasSubstr("\"status\": \"stuck\""));
  EXPECT_THAT(manifest, HasSubstr("task timeout"));
}

TEST(Outcome, ARunThatEndsBeforeItsTasksIsStuck) {
  const auto r =
      testing::RunPaper("fig8_sphere_rotate_x", testing::FreshDir("short"), {"duration=3"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "stuck");
  EXPECT_THAT(r.outcome.reason, HasSubstr("unfinished"));
}

TEST(Outcome, AnObjectTooHeavyForTheFingersIsDropped) {
  const auto r =
      testing::RunPaper("fig8_sphere_rotate_x", testing::FreshDir("heavy"), {"object.mass=2.0"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome.status, "dropped");
  EXPECT_EQ(testing::Metric(r, "dropped"), 1.0);
  EXPECT_EQ(r.outcome.time, testing::Metric(r, "drop_time_s"));
}

}  // namespace
}  // namespace inhand
