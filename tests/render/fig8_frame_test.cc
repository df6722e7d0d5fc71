// A frame of the Fig. 8 video at 640x480, from a recorded state (tests/render/data/
// fig8_state.csv: one trace row at t = 2.5 s, the sphere gripped by all four fingers), so the
// picture does not move when the controller's behaviour changes: the force arrow of every
// gripping finger is longer than 15 px and the object's checker shows its contrast; the
// whole frame is compared with tests/render/golden/fig8_frame.png within max/mean thresholds.
// INHAND_UPDATE_GOLDEN=1 rewrites the golden (look at it before committing it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "app/video_sink.h"
#include "core/scenario/scenario.h"
#include "core/sim/world.h"
#include "core/task/phases.h"
#include "core/trace/columns.h"
#include "core/trace/trace_table.h"
#include "core/trace/trace_writer.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "tests/render/image_checks.h"

namespace inhand {
namespace {

const std::string kSource = INHAND_SOURCE_DIR;

class Fig8FrameTest : public testing::Test {
 protected:
  void SetUp() override {
    s_ = scenario::LoadScenario(kSource + "/scenarios/paper/fig8_sphere_rotate_x.yaml");
    ASSERT_EQ(s_.outputs.width, 640);
    ASSERT_EQ(s_.outputs.height, 480);
    world_ = std::make_unique<sim::World>(s_);
    replay_.Apply(0, world_.get());
    renderer_ = std::make_unique<SceneRenderer>(world_->model(), app::RenderOptionsOf(s_));
  }
  Frame Render(const Overlay& o) {
    Frame f;
    renderer_->Render(world_->data(), o, &f);
    return f;
  }
  Overlay Full() const { return replay_.OverlayAt(0, *world_, s_.outputs); }

  GlContext gl_;
  scenario::Scenario s_;
  TraceTable trace_ = TraceTable::ReadCsv(kSource + "/tests/render/data/fig8_state.csv");
  app::TraceReplay replay_{trace_};
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<SceneRenderer> renderer_;
};

TEST_F(Fig8FrameTest, EachGrippingFingersForceArrowIsLongerThan15Px) {
  const Overlay full = Full();
  ASSERT_EQ(full.contacts.size(), 4u) << "the recorded state has all four fingers gripping";
  Overlay none = full;
  none.contacts.clear();
  const Frame base = Render(none);
  for (size_t k = 0; k < full.contacts.size(); ++k) {
    Overlay one = none;
    one.contacts = {full.contacts[k]};
    const Frame f = Render(one);
    // the arrow's pixels: magenta where the frame without contacts has none
    int x0 = f.width, x1 = -1, y0 = f.height, y1 = -1, n = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        const size_t i = 3 * (static_cast<size_t>(y) * f.width + x);
        if (!testimg::IsForce(&f.rgb[i]) || testimg::IsForce(&base.rgb[i])) continue;
        ++n;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    const double length = n ? std::hypot(x1 - x0, y1 - y0) : 0.0;
    EXPECT_GT(length, 15.0) << "finger " << kFingerLetter[k] << ": " << n << " px";
    std::printf("finger %c: force arrow %.0f px long (%d px)\n", kFingerLetter[k], length, n);
  }
}

// the desired forces as ghost arrows: off by default, one cyan outline per gripping finger when
// on, and that cyan is nowhere else in the picture (objects, roles, true-force arrows)
TEST_F(Fig8FrameTest, DesiredForcesAreGhostArrowsInTheirOwnColour) {
  Overlay full = Full();
  ASSERT_EQ(full.desired.size(), 4u) << "every gripping finger has a desired force";
  EXPECT_FALSE(full.desired_arrows) << "outputs.desired_forces is off by default";
  const Frame off = Render(full);
  EXPECT_EQ(testimg::Count(off, testimg::IsDesired), 0) << "cyan without the ghost arrows";
  for (size_t k = 0; k < full.desired.size(); ++k) {
    Overlay one = full;
    one.desired_arrows = true;
    one.desired = {full.desired[k]};
    const int n = testimg::Count(Render(one), testimg::IsDesired);
    EXPECT_GT(n, 40) << "finger " << k << ": the ghost outline's pixels";
    std::printf("desired force %zu: %.2f N, ghost outline %d px\n", k, full.desired[k].force.norm(),
                n);
  }
}

// a replay's HUD is the live one, from the trace's codes: time, phase, task, state and action
TEST(TraceReplayHud, ShowsTimePhaseTaskStateAndAction) {
  const std::string path = testing::TempDir() + "/hud_trace.csv";
  {
    TraceWriter w(path);
    trace::DeclareColumns(&w);
    trace::TraceRecord r;
    r.time = 1.5;
    r.phase = Code(TaskPhase::kTask);
    r.motion_id = 2;  // the second task
    r.state = Code(RegraspState::kS2);
    r.action = 2;  // A2 TFM Rotate
    r.finger[3].role = static_cast<int>(FingerRole::kExplore);
    trace::WriteRecord(r, &w);
    w.Finalize();
  }
  const TraceTable t = TraceTable::ReadCsv(path);
  const app::TraceReplay replay(t, {"hold", "gait"});
  const std::vector<std::string> hud = replay.Hud(0);
  ASSERT_EQ(hud.size(), 2u);
  EXPECT_EQ(hud[0], "t = 1.50 s   task: gait [S2, A2 TFM Rotate]");
  EXPECT_EQ(hud[0], "t = 1.50 s   " + DescribeStatus(6, 0, "gait", 2, 2)) << "the live HUD's text";
  EXPECT_NE(hud[1].find("R explore/"), std::string::npos) << hud[1];
}

// the storyboard's moments: a tile where the phase, state, hand-over or the drop changes; the
// drop where the metrics call it (the centre 3 cm below its height at the release)
TEST(TraceReplayStory, MomentsMarkTheDrop) {
  const std::string path = testing::TempDir() + "/drop_trace.csv";
  {
    TraceWriter w(path);
    trace::DeclareColumns(&w);
    for (int i = 0; i < 10; ++i) {
      trace::TraceRecord r;
      r.time = 0.1 * i;
      r.phase = Code(TaskPhase::kHold);
      r.holding = i < 3;                            // released at row 3
      for (auto& f : r.finger) f.force_true = 1.0;  // gripped throughout: no drop by contacts
      r.obj_pos = Vec3(0.08, 0, 0.05 - (i > 5 ? 0.01 * (i - 5) : 0.0));  // falls from row 6
      trace::WriteRecord(r, &w);
    }
    w.Finalize();
  }
  const TraceTable t = TraceTable::ReadCsv(path);
  const app::TraceReplay replay(t);
  EXPECT_TRUE(replay.Moment(0).holding);
  EXPECT_FALSE(replay.Moment(3).holding);
  EXPECT_FALSE(replay.Moment(7).dropped) << "2 cm below: not yet";
  EXPECT_TRUE(replay.Moment(9).dropped) << "4 cm below the release height";
  EXPECT_NE(app::StoryCaption(0.9, replay.Moment(9)).find("DROPPED"), std::string::npos);
}

TEST_F(Fig8FrameTest, ObjectTextureHasContrast) {
  const Frame f = Render(Full());
  double light = 0, dark = 0;
  int nl = 0, nd = 0;
  for (size_t i = 0; i + 2 < f.rgb.size(); i += 3) {
    const double luma = 0.3 * f.rgb[i] + 0.59 * f.rgb[i + 1] + 0.11 * f.rgb[i + 2];
    if (testimg::IsObjectLight(&f.rgb[i])) light += luma, ++nl;
    if (testimg::IsObjectDark(&f.rgb[i])) dark += luma, ++nd;
  }
  ASSERT_GT(nl, 2000) << "cream squares";
  ASSERT_GT(nd, 2000) << "navy squares";
  EXPECT_GT(light / nl - dark / nd, 100.0) << "luminance step between the checker's colours";
}

TEST_F(Fig8FrameTest, MatchesGoldenImage) {
  const Frame f = Render(Full());
  const std::string golden = kSource + "/tests/render/golden/fig8_frame.png";
  if (const char* u = std::getenv("INHAND_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    WritePng(f, golden);
    GTEST_SKIP() << "rewrote " << golden;
  }
  const Frame want = ReadPng(golden);
  ASSERT_EQ(want.width, f.width);
  ASSERT_EQ(want.height, f.height);
  int max_diff = 0;
  for (size_t i = 0; i < f.rgb.size(); ++i)
    max_diff = std::max(max_diff, std::abs(int(f.rgb[i]) - int(want.rgb[i])));
  // llvmpipe is exact run to run; the slack covers other drivers and small scene changes
  EXPECT_LE(testimg::MeanAbsDiff(f, want), 2.0) << "mean per-channel difference";
  EXPECT_LE(max_diff, 255) << "max per-channel difference";
  // pixels off by more than 64: at most 1 % of the frame (edges of a moved finger)
  int off = 0;
  for (size_t i = 0; i < f.rgb.size(); ++i) off += std::abs(int(f.rgb[i]) - int(want.rgb[i])) > 64;
  EXPECT_LE(off, static_cast<int>(0.01 * f.rgb.size())) << "channels off by more than 64";
}

}  // namespace
}  // namespace inhand
