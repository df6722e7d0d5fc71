// `inhand view` in a real window: an Xvfb server started by the test, the viewer driven by
// --script, its screenshots checked. Skipped (with the reason) where no X server can start.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "render/scene_renderer.h"
#include "tests/render/image_checks.h"

namespace inhand {
namespace {

namespace fs = std::filesystem;
const std::string kBin = INHAND_BIN;
const std::string kSource = INHAND_SOURCE_DIR;
const std::string kScenario = kSource + "/scenarios/paper/fig8_sphere_rotate_x.yaml";

// an Xvfb for the whole test binary, on the first free display from :91
class Xvfb {
 public:
  Xvfb() {
    if (std::system("command -v Xvfb >/dev/null 2>&1") != 0) {
      why_ = "Xvfb is not installed (Debian package xvfb; ./inhand setup installs it)";
      return;
    }
    for (int n = 91; n < 120 && display_.empty(); ++n) {
      if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n)) ||
          fs::exists("/tmp/.X" + std::to_string(n) + "-lock"))
        continue;
      pid_ = fork();
      if (pid_ == 0) {
        const std::string d = ":" + std::to_string(n);
        freopen("/dev/null", "w", stderr);
        execlp("Xvfb", "Xvfb", d.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
               static_cast<char*>(nullptr));
        _exit(127);
      }
      for (int i = 0; i < 100; ++i) {  // up to 10 s for the socket
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
          pid_ = -1;
          break;
        }
        if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n))) {
          display_ = ":" + std::to_string(n);
          break;
        }
      }
    }
    if (display_.empty()) why_ = "Xvfb did not start on any display :91..:119";
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }
  const std::string& why() const { return why_; }

 private:
  pid_t pid_ = -1;
  std::string display_, why_;
};

Xvfb& Server() {
  static Xvfb x;
  return x;
}

class ViewTest : public testing::Test {
 protected:
  void SetUp() override {
    if (Server().display().empty()) GTEST_SKIP() << "no X server: " << Server().why();
    dir_ = fs::path(testing::TempDir()) / ("inhand_view_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  int View(const std::string& target, const std::string& script) {
    const std::string cmd = "DISPLAY=" + Server().display() + " '" + kBin + "' view '" + target +
                            "' --width 640 --height 480 --script '" + script + "'";
    return WEXITSTATUS(std::system(cmd.c_str()));
  }
  std::string Shot(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(ViewTest, LiveScenarioStepsAndShowsTheObject) {
  // 600 control ticks = 1.2 s: the fingers hold the sphere
  ASSERT_EQ(View(kScenario, "step 600; shot " + Shot("live.png") + "; key a; shot " +
                                Shot("live_no_arrows.png")),
            0);
  const Frame a = ReadPng(Shot("live.png"));
  ASSERT_EQ(a.width, 640);
  ASSERT_EQ(a.height, 480);
  EXPECT_GT(testimg::StdDev(a), 20.0) << "a blank screenshot";
  EXPECT_GT(testimg::Count(a, testimg::IsObjectDark), 400) << "no navy checker: object not seen";
  EXPECT_GT(testimg::Count(a, testimg::IsObjectLight), 400) << "no cream checker";
  EXPECT_GT(testimg::Count(a, testimg::IsForce), 150) << "no force arrows";
  // the 'a' key switched the arrows off
  const Frame b = ReadPng(Shot("live_no_arrows.png"));
  EXPECT_LT(testimg::Count(b, testimg::IsForce), 20);
}

TEST_F(ViewTest, ReplayScrubsWithTheSlider) {
  const std::string run = (dir_ / "run").string();
  // 2 s of the Fig. 8 task: the run completes with its task unfinished (outcome stuck, exit 1)
  ASSERT_EQ(std::system(("'" + kBin + "' run '" + kScenario + "' --out '" + run +
                         "' --set duration=2.0 --quiet --no-video >/dev/null 2>&1")
                            .c_str()),
            256);
  ASSERT_EQ(View(run, "slider 0.05; shot " + Shot("early.png") + "; slider 0.95; shot " +
                          Shot("late.png")),
            0);
  const Frame early = ReadPng(Shot("early.png")), late = ReadPng(Shot("late.png"));
  for (const Frame* f : {&early, &late}) {
    EXPECT_GT(testimg::StdDev(*f), 20.0) << "a blank screenshot";
    EXPECT_GT(testimg::Count(*f, testimg::IsObjectDark), 400) << "object not seen";
  }
  // at 0.1 s the hand is open, at 1.9 s it grips: different pictures, arrows only late
  EXPECT_GT(testimg::MeanAbsDiff(early, late), 3.0);
  EXPECT_LT(testimg::Count(early, testimg::IsForce), 20);
  EXPECT_GT(testimg::Count(late, testimg::IsForce), 150);
}

// `inhand render` is recorded in the run's manifest (no X needed: the video goes through EGL)
TEST(Render, ReplayIsRecordedInTheManifest) {
  const fs::path run = fs::path(testing::TempDir()) / ("inhand_replay_" + std::to_string(getpid()));
  fs::remove_all(run);
  ASSERT_EQ(std::system(("'" + kBin + "' run '" + kScenario + "' --out '" + run.string() +
                         "' --set duration=0.2 --quiet --no-video >/dev/null 2>&1")
                            .c_str()),
            256);  // 0.2 s: the human still holds the object, outcome never_released, exit 1
  ASSERT_EQ(
      std::system(("'" + kBin + "' render '" + run.string() + "' --fps 10 >/dev/null").c_str()), 0);
  EXPECT_TRUE(fs::exists(run / "video.front.mp4"));
  std::ifstream in(run / "manifest.json");
  const std::string manifest((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(manifest.find("\"replays\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("video.front.mp4"), std::string::npos) << manifest;
  // the run had no video, so the replay made its storyboard
  EXPECT_TRUE(fs::exists(run / "figures" / "storyboard.png"));
  fs::remove_all(run);
}

TEST_F(ViewTest, BadScriptIsBadInput) { EXPECT_EQ(View(kScenario, "jump 3"), 2); }

}  // namespace
}  // namespace inhand
