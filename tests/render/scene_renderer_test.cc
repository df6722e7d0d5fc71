#include "render/scene_renderer.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "render/gl_context.h"
#include "tests/render/render_test_util.h"

namespace inhand {
namespace {

// a floor, a red box, a green sphere and a blue capsule, lit, with a named camera
constexpr char kSceneXml[] = R"(
<mujoco model="golden">
  <visual>
    <global offwidth="320" offheight="240"/>
    <quality shadowsize="1024"/>
  </visual>
  <worldbody>
    <light pos="0.3 -0.3 1.2" dir="-0.2 0.2 -1" directional="true"/>
    <camera name="front" pos="0.35 -0.45 0.3" xyaxes="1 0.8 0 -0.25 0.3 0.9"/>
    <geom name="floor" type="plane" size="1 1 0.05" rgba="0.8 0.8 0.8 1"/>
    <body name="box" pos="0 0 0.06">
      <freejoint/>
      <geom name="box" type="box" size="0.06 0.06 0.06" rgba="0.9 0.1 0.1 1"/>
    </body>
    <geom name="ball" type="sphere" pos="0.15 0.1 0.05" size="0.05" rgba="0.1 0.8 0.1 1"/>
    <geom name="rod" type="capsule" fromto="-0.15 0.1 0.03 -0.05 0.25 0.03" size="0.03"
          rgba="0.1 0.2 0.9 1"/>
  </worldbody>
</mujoco>
)";

constexpr int kWidth = 160, kHeight = 120;

class SceneRendererTest : public testing::Test {
 protected:
  void SetUp() override {
    model_ = testutil::LoadXml(kSceneXml);
    ASSERT_TRUE(model_);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }

  Frame Render(const Overlay& overlay = {}, const std::string& camera = "front") {
    SceneRenderer r(model_.get(), {kWidth, kHeight, camera, 30.0, 100});
    Frame f;
    r.Render(data_.get(), overlay, &f);
    return f;
  }

  testutil::MujocoGuard guard_;
  GlContext& gl_ = testutil::SharedGl();
  testutil::ModelPtr model_{nullptr, mj_deleteModel};
  testutil::DataPtr data_{nullptr, mj_deleteData};
};

TEST_F(SceneRendererTest, DescribesTheContext) {
  EXPECT_NE(gl_.Describe().find("renderer"), std::string::npos) << gl_.Describe();
}

// compares one frame with tests/render/golden/scene.png; INHAND_UPDATE_GOLDEN=1 rewrites it
TEST_F(SceneRendererTest, MatchesGoldenImage) {
  const Frame f = Render();
  const cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const std::string golden = std::string(INHAND_GOLDEN_DIR) + "/scene.png";
  if (const char* u = std::getenv("INHAND_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    ASSERT_TRUE(cv::imwrite(golden, bgr));
    GTEST_SKIP() << "rewrote " << golden;
  }
  const cv::Mat want = cv::imread(golden, cv::IMREAD_COLOR);
  ASSERT_FALSE(want.empty()) << "no golden image " << golden
                             << " (run with INHAND_UPDATE_GOLDEN=1 to create it)";
  ASSERT_EQ(want.size(), bgr.size());
  cv::Mat diff;
  cv::absdiff(want, bgr, diff);
  double max_diff = 0.0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
  const double mean_diff = cv::mean(diff.reshape(1))[0];
  // llvmpipe is exact run to run; the slack covers other Mesa versions and GPU drivers
  EXPECT_LE(max_diff, 64.0) << "max per-channel difference";
  EXPECT_LE(mean_diff, 1.5) << "mean per-channel difference";
}

TEST_F(SceneRendererTest, IsDeterministicAndTopDown) {
  const Frame a = Render(), b = Render();
  EXPECT_EQ(a.width, kWidth);
  EXPECT_EQ(a.height, kHeight);
  ASSERT_EQ(a.rgb.size(), 3u * kWidth * kHeight);
  EXPECT_EQ(a.rgb, b.rgb);
  // the camera looks down on the floor: the bottom row is floor-grey, brighter than the top
  // (sky-dark) row, which would be the other way round if rows were bottom-up
  auto row_mean = [&](int y) {
    double s = 0;
    for (int x = 0; x < kWidth * 3; ++x) s += a.rgb[3 * kWidth * y + x];
    return s / (3 * kWidth);
  };
  EXPECT_GT(row_mean(kHeight - 1), row_mean(0) + 20.0);
}

TEST_F(SceneRendererTest, OverlayColoursGeomsAndDrawsMarkers) {
  const Frame plain = Render();
  auto count_reddish = [](const Frame& f) {
    int n = 0;
    for (size_t i = 0; i < f.rgb.size(); i += 3)
      if (f.rgb[i] > 150 && f.rgb[i + 1] < 80 && f.rgb[i + 2] < 80) ++n;
    return n;
  };
  ASSERT_GT(count_reddish(plain), 200) << "the red box is in view";

  // the box turned cyan: no red left
  Overlay recolour;
  recolour.geom_colors.push_back({mj_name2id(model_.get(), mjOBJ_GEOM, "box"), {0, 1, 1, 1}});
  EXPECT_LT(count_reddish(Render(recolour)), 10);

  // contact marker + force arrow, object and target frames, HUD text: each changes pixels
  auto changed = [&](const Frame& f) {
    int n = 0;
    for (size_t i = 0; i < f.rgb.size(); ++i) n += f.rgb[i] != plain.rgb[i];
    return n;
  };
  Overlay contact;
  contact.contacts.push_back({Vec3(0.06, 0.0, 0.06), Vec3(-8.0, 0.0, -8.0)});
  EXPECT_GT(changed(Render(contact)), 100);
  Overlay frames;
  frames.object = {true, Vec3(0, 0, 0.12), Quat::Identity()};
  frames.target = {true, Vec3(0, 0, 0.14), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()))};
  EXPECT_GT(changed(Render(frames)), 100);
  Overlay hud;
  hud.hud = {"t = 1.234 s", "state S3"};
  const Frame with_hud = Render(hud);
  EXPECT_GT(changed(with_hud), 50);
  // the text sits at the top left
  int top_left = 0, bottom_right = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const size_t i = 3 * (y * kWidth + x);
      const bool diff = with_hud.rgb[i] != plain.rgb[i];
      if (y < kHeight / 2 && x < kWidth / 2) top_left += diff;
      if (y >= 3 * kHeight / 4 && x >= kWidth / 2) bottom_right += diff;
    }
  EXPECT_GT(top_left, 50);
  EXPECT_EQ(bottom_right, 0);
}

TEST_F(SceneRendererTest, DefaultFreeCameraSeesTheScene) {
  const Frame f = Render({}, "");
  double var = 0, mean = 0;
  for (uint8_t v : f.rgb) mean += v;
  mean /= f.rgb.size();
  for (uint8_t v : f.rgb) var += (v - mean) * (v - mean);
  EXPECT_GT(std::sqrt(var / f.rgb.size()), 10.0) << "not a blank image";
}

TEST_F(SceneRendererTest, RejectsUnknownCameraAndSmallOffscreenBuffer) {
  try {
    SceneRenderer r(model_.get(), {kWidth, kHeight, "nope", 30.0});
    FAIL() << "no error for an unknown camera";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("front"), std::string::npos) << e.what();
  }
  try {
    SceneRenderer r(model_.get(), {640, 480, "", 30.0});
    FAIL() << "no error for a frame larger than the offscreen buffer";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("offwidth"), std::string::npos) << e.what();
  }
}

TEST(FrameClock, FramesAtTheRate) {
  FrameClock clock(10.0);
  int frames = 0;
  for (int i = 0; i <= 1000; ++i) frames += clock.Due(0.002 * i);  // 2 s at 500 Hz
  EXPECT_EQ(frames, 21);
  EXPECT_EQ(clock.frames(), 21);
  EXPECT_THROW(FrameClock(0.0), std::invalid_argument);
}

TEST(GlContextTest, DeviceIndexOutOfRangeNamesTheCount) {
  setenv("INHAND_EGL_DEVICE", "99", 1);
  try {
    GlContext gl;
    unsetenv("INHAND_EGL_DEVICE");
    GTEST_SKIP() << "no EGL device enumeration here: " << gl.Describe();
  } catch (const std::runtime_error& e) {
    unsetenv("INHAND_EGL_DEVICE");
    EXPECT_NE(std::string(e.what()).find("EGL devices"), std::string::npos) << e.what();
  }
  setenv("INHAND_EGL_DEVICE", "x", 1);
  EXPECT_THROW(GlContext(), std::runtime_error);
  unsetenv("INHAND_EGL_DEVICE");
  testutil::SharedGl().MakeCurrent();
}

}  // namespace
}  // namespace inhand
