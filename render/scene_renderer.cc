#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace inhand {
namespace {

constexpr int kOverlayGeomBudget = 1000;
constexpr double kContactRadius = 0.004;  // [m]
constexpr double kArrowWidth = 0.003;     // [m]
constexpr double kFrameArrowWidth = 0.0025;
constexpr float kContactRgba[4] = {1.0f, 0.85f, 0.1f, 1.0f};
constexpr float kForceRgba[4] = {1.0f, 0.45f, 0.05f, 1.0f};

}  // namespace

FrameClock::FrameClock(double fps) : period_(1.0 / fps) {
  if (!(fps > 0.0)) throw std::invalid_argument("frame rate must be positive");
}

bool FrameClock::Due(double t) {
  if (frames_ > 0 && t < next_ - 1e-9 * period_) return false;
  next_ = frames_ == 0 ? t + period_ : next_ + period_;
  // a time jump skips frames rather than bunching them, so video time follows sim time
  while (next_ <= t) next_ += period_;
  ++frames_;
  return true;
}

SceneRenderer::SceneRenderer(const mjModel* model, const RenderOptions& options)
    : model_(model), options_(options) {
  if (!model) throw std::invalid_argument("SceneRenderer: no model");
  if (options.width <= 0 || options.height <= 0)
    throw std::invalid_argument("SceneRenderer: frame size must be positive");
  if (options.font_scale < 50 || options.font_scale > 300 || options.font_scale % 50)
    throw std::invalid_argument("SceneRenderer: font_scale must be one of 50, 100, ..., 300");
  const int offw = model->vis.global.offwidth, offh = model->vis.global.offheight;
  if (offw < options.width || offh < options.height)
    throw std::runtime_error(
        "SceneRenderer: the model's offscreen buffer is " + std::to_string(offw) + "x" +
        std::to_string(offh) + ", smaller than the " + std::to_string(options.width) + "x" +
        std::to_string(options.height) + " frame; set <visual><global offwidth=\"" +
        std::to_string(options.width) + "\" offheight=\"" + std::to_string(options.height) +
        "\"/></visual> in the model");

  // camera: a named model camera, or a free one facing the palm (+x) from slightly above
  mjv_defaultCamera(&camera_);
  if (options.camera.empty()) {
    mjv_defaultFreeCamera(model, &camera_);
    camera_.azimuth = 180.0;
    camera_.elevation = -20.0;
  } else {
    const int id = mj_name2id(model, mjOBJ_CAMERA, options.camera.c_str());
    if (id < 0) {
      std::string names;
      for (int i = 0; i < model->ncam; ++i)
        names += std::string(i ? ", " : "") + mj_id2name(model, mjOBJ_CAMERA, i);
      throw std::runtime_error("SceneRenderer: no camera '" + options.camera +
                               "' in the model (cameras: " + (names.empty() ? "none" : names) +
                               ")");
    }
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = id;
  }

  mjv_defaultOption(&vis_options_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, 2 * model->ngeom + kOverlayGeomBudget);
  mjr_makeContext(model, &context_, options.font_scale);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("SceneRenderer: the GL context has no offscreen framebuffer");
  }
  bottom_up_.resize(3 * static_cast<size_t>(options.width) * options.height);
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

mjvGeom* SceneRenderer::NewGeom() {
  if (scene_.ngeom >= scene_.maxgeom)
    throw std::runtime_error("SceneRenderer: overlay exceeds the scene's " +
                             std::to_string(scene_.maxgeom) + " geoms");
  mjvGeom* g = scene_.geoms + scene_.ngeom++;
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, nullptr);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  return g;
}

void SceneRenderer::AddOverlayGeoms(const Overlay& overlay) {
  auto arrow = [&](const Vec3& a, const Vec3& b, double width, const float rgba[4]) {
    mjvGeom* g = NewGeom();
    std::memcpy(g->rgba, rgba, sizeof(g->rgba));
    g->transparent = rgba[3] < 1.0f;
    mjv_makeConnector(g, mjGEOM_ARROW, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  };

  // contacts: a sphere at the point, an arrow along the force on the object
  for (const OverlayContact& c : overlay.contacts) {
    mjvGeom* g = NewGeom();
    const mjtNum size[3] = {kContactRadius, kContactRadius, kContactRadius};
    const mjtNum pos[3] = {c.position.x(), c.position.y(), c.position.z()};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, kContactRgba);
    g->category = mjCAT_DECOR;
    // the arrow ends at the point, so a push on the object stays outside it
    const Vec3 tail = c.position - overlay.force_scale * c.force;
    if ((tail - c.position).norm() > 1e-4) arrow(tail, c.position, kArrowWidth, kForceRgba);
  }

  // object frames: x red, y green, z blue; the target paler and see-through
  auto frame = [&](const OverlayFrame& f, float shade, float alpha) {
    if (!f.valid) return;
    const Eigen::Matrix3d r = f.orientation.normalized().toRotationMatrix();
    for (int k = 0; k < 3; ++k) {
      float rgba[4] = {shade, shade, shade, alpha};
      rgba[k] = 1.0f;
      arrow(f.position, f.position + overlay.frame_length * r.col(k), kFrameArrowWidth, rgba);
    }
  };
  frame(overlay.object, 0.1f, 1.0f);
  frame(overlay.target, 0.6f, 0.6f);
}

void SceneRenderer::Render(const mjData* d, const Overlay& overlay, Frame* frame) {
  const mjrRect viewport = {0, 0, options_.width, options_.height};
  // mjv_updateScene writes only into d's scratch stack, which it restores
  mjv_updateScene(model_, const_cast<mjData*>(d), &vis_options_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);

  // colour overrides of model geoms
  if (!overlay.geom_colors.empty()) {
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& g = scene_.geoms[i];
      if (g.objtype != mjOBJ_GEOM) continue;
      for (const GeomColor& c : overlay.geom_colors) {
        if (c.geom != g.objid) continue;
        std::copy(c.rgba.begin(), c.rgba.end(), g.rgba);
        g.transparent = c.rgba[3] < 1.0f;
      }
    }
  }
  AddOverlayGeoms(overlay);
  mjr_render(viewport, &scene_, &context_);

  if (!overlay.hud.empty()) {
    std::string text;
    for (const std::string& line : overlay.hud) text += (text.empty() ? "" : "\n") + line;
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &context_);
  }

  // read back (rows bottom-up) and flip
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  frame->width = options_.width;
  frame->height = options_.height;
  const size_t row = 3 * static_cast<size_t>(options_.width);
  frame->rgb.resize(row * options_.height);
  for (int y = 0; y < options_.height; ++y)
    std::memcpy(frame->rgb.data() + row * y, bottom_up_.data() + row * (options_.height - 1 - y),
                row);
}

}  // namespace inhand
