// H.264 .mp4 writing on its own thread (OpenCV, fourcc avc1), with a bounded frame queue.
// Frames go to "<stem>.partial<ext>", renamed to the real path only by a successful Close(),
// so a crashed run leaves no complete-looking video.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "render/scene_renderer.h"

namespace inhand {

struct VideoOptions {
  size_t queue_frames = 8;  // frames buffered before Push blocks
  std::string png_dir;      // if set, every frame also goes to png_dir/frame_000000.png, ...
};

class VideoWriter {
 public:
  // throws std::invalid_argument for odd or non-positive sizes or a path without extension,
  // std::runtime_error if the encoder cannot be opened
  VideoWriter(const std::string& path, int width, int height, double fps,
              const VideoOptions& options = {});
  // without Close(): stops the encoder and leaves only the .partial file
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // queues a frame (blocks while the queue is full); throws if its size is wrong or the
  // encoder has failed
  void Push(Frame frame);
  // encodes what is queued, closes the file and renames it; throws on any encoder error
  void Close();

  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_path_; }
  int frames_written() const;

 private:
  struct Encoder;
  void Run();
  void StopThread();

  std::string path_, partial_path_;
  int width_, height_;
  VideoOptions options_;
  std::unique_ptr<Encoder> encoder_;

  mutable std::mutex mu_;
  std::condition_variable not_full_, not_empty_;
  std::deque<Frame> queue_;
  bool closing_ = false;
  bool closed_ = false;
  std::string error_;
  int written_ = 0;
  std::thread thread_;
};

}  // namespace inhand
