// Rendering of a MuJoCo model with overlays, into RGB frames (the EGL offscreen buffer) or into
// a window's framebuffer (the viewer): one renderer, two surfaces. Needs a GL context current
// on the calling thread for its whole life (GlContext, or a GLFW window's); one renderer per
// context.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/overlay.h"

namespace inhand {

enum class Surface { kOffscreen, kWindow };

struct RenderOptions {
  int width = 640;
  int height = 480;
  std::string camera;    // model camera name; "" = the free camera below
  double fps = 30.0;     // frame rate of the video the frames are for
  int font_scale = 150;  // HUD font size in percent: 50, 100, ..., 300 (mjtFontScale)
  Surface surface = Surface::kOffscreen;
  // the free camera: looks at this point from this distance [m] and direction [deg]
  Vec3 free_lookat = Vec3(0.07, 0.0, 0.03);
  double free_distance = 0.32, free_azimuth = 200.0, free_elevation = -22.0;
};

// an RGB image, 3 bytes a pixel, rows top-down
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
};

// writes a frame as PNG; throws std::runtime_error naming the path on failure
void WritePng(const Frame& frame, const std::string& path);
// reads an RGB PNG (as WritePng writes it); throws std::runtime_error if it cannot
Frame ReadPng(const std::string& path);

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
  // @pre a GL context is current on this thread; the model outlives the renderer.
  // Throws std::runtime_error if the camera is unknown, the model's offscreen buffer
  // (<visual><global offwidth offheight>) is smaller than an offscreen frame, or GL setup fails.
  SceneRenderer(const mjModel* model, const RenderOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // renders d's state with the overlay into *frame (width x height of the options)
  void Render(const mjData* d, const Overlay& overlay, Frame* frame);

  // draws d's state with the overlay into the viewport of the current surface
  void Draw(const mjData* d, const Overlay& overlay, const mjrRect& viewport);
  // reads the viewport of the current surface back (rows top-down)
  void ReadPixels(const mjrRect& viewport, Frame* frame);

  // the camera: a model camera by name, or "" for the free camera of the options
  void SetCamera(const std::string& name);
  // world point -> pixel (x right, y up from the viewport's bottom-left) with the camera of the
  // last Draw; false if the point is behind the camera
  bool Project(const Vec3& p, const mjrRect& viewport, double* x, double* y) const;

  const RenderOptions& options() const { return options_; }
  mjvCamera& camera() { return camera_; }
  mjvScene& scene() { return scene_; }
  mjvOption& vis_options() { return vis_options_; }
  mjrContext& context() { return context_; }

 private:
  void AddOverlayGeoms(const Overlay& overlay);
  void DrawOnTop(const Overlay& overlay, const mjrRect& viewport);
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
