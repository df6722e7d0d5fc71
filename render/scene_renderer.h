// Offscreen rendering of a MuJoCo model with overlays, into RGB frames. Needs a GlContext
// current on the calling thread for its whole life; one renderer per context.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/overlay.h"

namespace inhand {

struct RenderOptions {
  int width = 640;
  int height = 480;
  std::string camera;    // model camera name; "" = free camera looking at the hand's palm side
  double fps = 30.0;     // frame rate of the video the frames are for
  int font_scale = 150;  // HUD font size in percent: 50, 100, ..., 300 (mjtFontScale)
};

// an RGB image, 3 bytes a pixel, rows top-down
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
};

// decides which simulation times get a frame at a given rate; the first call always does
class FrameClock {
 public:
  explicit FrameClock(double fps);
  // true when t has reached the next frame time (then the one after is scheduled)
  bool Due(double t);
  int frames() const { return frames_; }

 private:
  double period_;
  double next_ = 0.0;
  int frames_ = 0;
};

class SceneRenderer {
 public:
  // @pre a GlContext is current on this thread; the model outlives the renderer.
  // Throws std::runtime_error if the camera is unknown, the model's offscreen buffer
  // (<visual><global offwidth offheight>) is smaller than the frame, or GL setup fails.
  SceneRenderer(const mjModel* model, const RenderOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // renders d's state with the overlay into *frame (resized to width x height)
  void Render(const mjData* d, const Overlay& overlay, Frame* frame);

  const RenderOptions& options() const { return options_; }

 private:
  void AddOverlayGeoms(const Overlay& overlay);
  mjvGeom* NewGeom();

  const mjModel* model_;
  RenderOptions options_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption vis_options_;
  mjrContext context_;
  std::vector<uint8_t> bottom_up_;
};

}  // namespace inhand
