#include "render/video_writer.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace inhand {

struct VideoWriter::Encoder {
  cv::VideoWriter video;
  cv::Mat bgr;
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps,
                         const VideoOptions& options)
    : path_(path),
      width_(width),
      height_(height),
      options_(options),
      encoder_(std::make_unique<Encoder>()) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::invalid_argument("VideoWriter: H.264 (yuv420p) needs even frame sizes, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  if (!(fps > 0.0)) throw std::invalid_argument("VideoWriter: frame rate must be positive");
  if (options.queue_frames < 1) throw std::invalid_argument("VideoWriter: queue of 0 frames");
  const std::filesystem::path p(path);
  if (!p.has_extension())
    throw std::invalid_argument("VideoWriter: '" + path + "' has no extension (use .mp4)");

  // the container follows the extension, so the marker goes before it
  partial_path_ =
      (p.parent_path() / (p.stem().string() + ".partial" + p.extension().string())).string();
  if (!options.png_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.png_dir, ec);
    if (ec) throw std::runtime_error(options.png_dir + ": cannot create: " + ec.message());
  }
  encoder_->video.open(partial_path_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                       fps, cv::Size(width, height), true);
  if (!encoder_->video.isOpened())
    throw std::runtime_error("VideoWriter: cannot open '" + partial_path_ +
                             "' for H.264 (fourcc avc1): is the directory writable and OpenCV "
                             "built with FFmpeg (apt-get install libopencv-videoio-dev ffmpeg)?");
  thread_ = std::thread(&VideoWriter::Run, this);
}

VideoWriter::~VideoWriter() {
  StopThread();
  encoder_->video.release();
}

void VideoWriter::StopThread() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  not_empty_.notify_all();
  not_full_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void VideoWriter::Push(Frame frame) {
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != 3 * static_cast<size_t>(width_) * height_)
    throw std::invalid_argument("VideoWriter: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  std::unique_lock<std::mutex> lock(mu_);
  not_full_.wait(
      lock, [&] { return queue_.size() < options_.queue_frames || closing_ || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error("VideoWriter: " + error_);
  if (closing_) throw std::logic_error("VideoWriter: Push after Close");
  queue_.push_back(std::move(frame));
  lock.unlock();
  not_empty_.notify_one();
}

void VideoWriter::Run() {
  for (;;) {
    Frame frame;
    int index = 0;
    {
      std::unique_lock<std::mutex> lock(mu_);
      not_empty_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
      index = written_;
    }
    not_full_.notify_one();
    std::string error;
    try {
      const cv::Mat rgb(frame.height, frame.width, CV_8UC3, frame.rgb.data());
      cv::cvtColor(rgb, encoder_->bgr, cv::COLOR_RGB2BGR);
      encoder_->video.write(encoder_->bgr);
      if (!options_.png_dir.empty()) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%06d.png", index);
        const std::string png = (std::filesystem::path(options_.png_dir) / name).string();
        if (!cv::imwrite(png, encoder_->bgr)) error = "cannot write " + png;
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::lock_guard<std::mutex> lock(mu_);
    if (!error.empty()) {
      error_ = error;
      queue_.clear();
      not_full_.notify_all();
      return;
    }
    ++written_;
  }
}

void VideoWriter::Close() {
  if (closed_) return;
  StopThread();
  encoder_->video.release();
  std::error_code ec;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!error_.empty()) throw std::runtime_error("VideoWriter: " + error_);
  }
  const auto size = std::filesystem::file_size(partial_path_, ec);
  if (ec || size == 0)
    throw std::runtime_error("VideoWriter: the encoder wrote nothing to " + partial_path_);
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec)
    throw std::runtime_error("VideoWriter: cannot rename " + partial_path_ + " to " + path_ + ": " +
                             ec.message());
  closed_ = true;
}

int VideoWriter::frames_written() const {
  std::lock_guard<std::mutex> lock(mu_);
  return written_;
}

}  // namespace inhand
