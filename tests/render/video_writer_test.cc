#include "render/video_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>
#include <string>

namespace inhand {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("inhand_video_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// a moving bright square on a dark gradient, so the encoder has something to do
Frame TestFrame(int w, int h, int i) {
  Frame f{w, h, std::vector<uint8_t>(3 * static_cast<size_t>(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = f.rgb.data() + 3 * (y * w + x);
      const bool square = std::abs(x - (i * 3) % w) < 8 && std::abs(y - h / 2) < 8;
      p[0] = square ? 250 : static_cast<uint8_t>(x);
      p[1] = square ? 250 : static_cast<uint8_t>(y);
      p[2] = square ? 50 : 40;
    }
  return f;
}

std::string Shell(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, decltype(&pclose)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return out;
  char buf[256];
  while (fgets(buf, sizeof(buf), p.get())) out += buf;
  return out;
}

TEST(VideoWriter, WritesH264ThatReadsBack) {
  const fs::path dir = TempDir("mp4");
  const std::string path = (dir / "video.mp4").string();
  constexpr int kW = 96, kH = 64, kFrames = 45;
  VideoWriter video(path, kW, kH, 30.0, {.queue_frames = 2, .png_dir = (dir / "png").string()});
  EXPECT_EQ(video.partial_path(), (dir / "video.partial.mp4").string());
  for (int i = 0; i < kFrames; ++i) video.Push(TestFrame(kW, kH, i));
  EXPECT_FALSE(fs::exists(path)) << "the real name appears only on Close";
  video.Close();
  EXPECT_EQ(video.frames_written(), kFrames);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(video.partial_path()));

  // read back: frame count and size
  cv::VideoCapture cap(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), kW);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), kH);
  int n = 0;
  cv::Mat m;
  while (cap.read(m)) ++n;
  EXPECT_EQ(n, kFrames);

  // the PNG dump has every frame
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "png")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, kFrames);

  // ffprobe, where installed, names the codec
  if (Shell("command -v ffprobe").empty()) GTEST_SKIP() << "no ffprobe to check the codec";
  const std::string probe = Shell(
      "ffprobe -v error -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt -of csv=p=0 '" +
      path + "'");
  EXPECT_EQ(probe, "h264,yuv420p\n");
}

TEST(VideoWriter, WithoutCloseLeavesOnlyThePartialFile) {
  const fs::path dir = TempDir("crash");
  const std::string path = (dir / "video.mp4").string();
  {
    VideoWriter video(path, 64, 48, 30.0);
    for (int i = 0; i < 5; ++i) video.Push(TestFrame(64, 48, i));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(dir / "video.partial.mp4"));
}

TEST(VideoWriter, RejectsBadSizesAndFrames) {
  const fs::path dir = TempDir("bad");
  const std::string path = (dir / "video.mp4").string();
  EXPECT_THROW(VideoWriter(path, 65, 48, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter(path, 64, 47, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter((dir / "video").string(), 64, 48, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter("/nonexistent/dir/video.mp4", 64, 48, 30.0), std::runtime_error);
  VideoWriter video(path, 64, 48, 30.0);
  EXPECT_THROW(video.Push(TestFrame(32, 48, 0)), std::invalid_argument);
  video.Push(TestFrame(64, 48, 0));
  video.Close();
  EXPECT_THROW(video.Push(TestFrame(64, 48, 1)), std::logic_error);
}

}  // namespace
}  // namespace inhand
