#include "render/scene_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace inhand {
namespace {

constexpr int kOverlayGeomBudget = 1000;
constexpr double kFrameArrowWidth = 0.0025;  // [m]
// screen-space sizes of the on-top overlay [px at 480 rows; scaled with the viewport height]
constexpr double kShaftHalfWidth = 2.6, kHeadHalfWidth = 7.0, kHeadLength = 11.0;
constexpr double kOutline = 1.5, kDotRadius = 4.0;

void Color(const std::array<float, 4>& c) { glColor4f(c[0], c[1], c[2], c[3]); }

void Disc(double x, double y, double r) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(x, y);
  for (int k = 0; k <= 16; ++k)
    glVertex2d(x + r * std::cos(k * M_PI / 8), y + r * std::sin(k * M_PI / 8));
  glEnd();
}

// an arrow from (x0, y0) to (x1, y1) in pixels, grown by `grow` on every side (for the outline)
// a 2-D arrow from (x0, y0) to (x1, y1) as its outline polygon, `grow` px wider all round:
// tail, shaft to the head base, head wing, tip, and back down the other side
struct ArrowShape {
  std::array<std::array<double, 2>, 7> p{};
  bool valid = false;
};
ArrowShape ArrowPolygon(double x0, double y0, double x1, double y1, double scale, double grow) {
  ArrowShape a;
  const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
  if (len < 1e-6) return a;
  const double ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
  const double head = std::min(kHeadLength * scale, 0.45 * len);
  const double sw = kShaftHalfWidth * scale + grow, hw = kHeadHalfWidth * scale + grow;
  const double bx = x0 - grow * ux, by = y0 - grow * uy;          // tail
  const double hx = x1 - head * ux, hy = y1 - head * uy;          // head base
  const double tx = x1 + 2 * grow * ux, ty = y1 + 2 * grow * uy;  // tip
  a.p = {{{bx + sw * nx, by + sw * ny},
          {hx + sw * nx, hy + sw * ny},
          {hx + hw * nx, hy + hw * ny},
          {tx, ty},
          {hx - hw * nx, hy - hw * ny},
          {hx - sw * nx, hy - sw * ny},
          {bx - sw * nx, by - sw * ny}}};
  a.valid = true;
  return a;
}

// filled
void Arrow2d(double x0, double y0, double x1, double y1, double scale, double grow) {
  const ArrowShape a = ArrowPolygon(x0, y0, x1, y1, scale, grow);
  if (!a.valid) return;
  const auto& p = a.p;
  glBegin(GL_QUADS);
  for (int k : {0, 1, 5, 6}) glVertex2d(p[k][0], p[k][1]);
  glEnd();
  glBegin(GL_TRIANGLES);
  for (int k : {2, 3, 4}) glVertex2d(p[k][0], p[k][1]);
  glEnd();
}

// outline only: a ghost arrow that leaves what is under it visible
void ArrowOutline2d(double x0, double y0, double x1, double y1, double scale, float width) {
  const ArrowShape a = ArrowPolygon(x0, y0, x1, y1, scale, 0.0);
  if (!a.valid) return;
  glLineWidth(width);
  glBegin(GL_LINE_LOOP);
  for (const auto& v : a.p) glVertex2d(v[0], v[1]);
  glEnd();
}

}  // namespace

void WritePng(const Frame& frame, const std::string& path) {
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
  }
  if (!ok) throw std::runtime_error(path + ": cannot write PNG");
}

Frame ReadPng(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path + ": cannot read image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Frame f;
  f.width = rgb.cols;
  f.height = rgb.rows;
  f.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return f;
}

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
  if (options.surface == Surface::kOffscreen && (offw < options.width || offh < options.height))
    throw std::runtime_error(
        "SceneRenderer: the model's offscreen buffer is " + std::to_string(offw) + "x" +
        std::to_string(offh) + ", smaller than the " + std::to_string(options.width) + "x" +
        std::to_string(options.height) + " frame; set <visual><global offwidth=\"" +
        std::to_string(options.width) + "\" offheight=\"" + std::to_string(options.height) +
        "\"/></visual> in the model");
  SetCamera(options.camera);

  mjv_defaultOption(&vis_options_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, 2 * model->ngeom + kOverlayGeomBudget);
  mjr_makeContext(model, &context_, options.font_scale);
  const int buffer = options.surface == Surface::kOffscreen ? mjFB_OFFSCREEN : mjFB_WINDOW;
  mjr_setBuffer(buffer, &context_);
  if (context_.currentBuffer != buffer) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error(std::string("SceneRenderer: the GL context has no ") +
                             (buffer == mjFB_OFFSCREEN ? "offscreen" : "window") + " framebuffer");
  }
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::SetCamera(const std::string& name) {
  mjv_defaultCamera(&camera_);
  if (name.empty()) {
    camera_.type = mjCAMERA_FREE;
    for (int k = 0; k < 3; ++k) camera_.lookat[k] = options_.free_lookat[k];
    camera_.distance = options_.free_distance;
    camera_.azimuth = options_.free_azimuth;
    camera_.elevation = options_.free_elevation;
    return;
  }
  const int id = mj_name2id(model_, mjOBJ_CAMERA, name.c_str());
  if (id < 0) {
    std::string names;
    for (int i = 0; i < model_->ncam; ++i)
      names += std::string(i ? ", " : "") + mj_id2name(model_, mjOBJ_CAMERA, i);
    throw std::runtime_error("SceneRenderer: no camera '" + name +
                             "' in the model (cameras: " + (names.empty() ? "none" : names) + ")");
  }
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = id;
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
  // object frames: x red, y green, z blue; the target paler and see-through
  auto frame = [&](const OverlayFrame& f, float shade, float alpha) {
    if (!f.valid) return;
    const Eigen::Matrix3d r = f.orientation.normalized().toRotationMatrix();
    for (int k = 0; k < 3; ++k) {
      float rgba[4] = {shade, shade, shade, alpha};
      rgba[k] = 1.0f;
      const Vec3 a = f.position, b = f.position + overlay.frame_length * r.col(k);
      mjvGeom* g = NewGeom();
      std::memcpy(g->rgba, rgba, sizeof(g->rgba));
      g->transparent = alpha < 1.0f;
      mjv_makeConnector(g, mjGEOM_ARROW, kFrameArrowWidth, a.x(), a.y(), a.z(), b.x(), b.y(),
                        b.z());
    }
  };
  frame(overlay.object, 0.1f, 1.0f);
  frame(overlay.target, 0.6f, 0.6f);
}

bool SceneRenderer::Project(const Vec3& p, const mjrRect& vp, double* x, double* y) const {
  mjvGLCamera cam = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  const Vec3 pos(cam.pos[0], cam.pos[1], cam.pos[2]);
  const Vec3 fwd = Vec3(cam.forward[0], cam.forward[1], cam.forward[2]).normalized();
  const Vec3 up = Vec3(cam.up[0], cam.up[1], cam.up[2]).normalized();
  const Vec3 right = fwd.cross(up);
  const Vec3 v = p - pos;
  const double depth = v.dot(fwd);
  if (depth <= cam.frustum_near) return false;
  // mjr_render's frustum: left/right from the aspect ratio around frustum_center
  const double xn = cam.frustum_near * v.dot(right) / depth;
  const double yn = cam.frustum_near * v.dot(up) / depth;
  const double half_w =
      0.5 * vp.width / static_cast<double>(vp.height) * (cam.frustum_top - cam.frustum_bottom);
  *x = vp.left + (xn - (cam.frustum_center - half_w)) / (2 * half_w) * vp.width;
  *y = vp.bottom + (yn - cam.frustum_bottom) / (cam.frustum_top - cam.frustum_bottom) * vp.height;
  return true;
}

// contact dots, force arrows and labels in screen space over the finished scene
void SceneRenderer::DrawOnTop(const Overlay& overlay, const mjrRect& vp) {
  const double scale = vp.height / 480.0;
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glViewport(vp.left, vp.bottom, vp.width, vp.height);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(vp.left, vp.left + vp.width, vp.bottom, vp.bottom + vp.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  for (GLenum cap : {GL_DEPTH_TEST, GL_LIGHTING, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_CULL_FACE,
                     GL_FOG, GL_STENCIL_TEST, GL_BLEND, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
                     GL_TEXTURE_GEN_R, GL_COLOR_MATERIAL})
    glDisable(cap);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  struct Screen {
    double x0, y0, x1, y1;
    bool arrow;
  };
  const auto screen = [&](const OverlayContact& c, bool arrows, std::vector<Screen>* out) {
    Screen s{};
    if (!Project(c.position, vp, &s.x0, &s.y0)) return;
    const double f = c.force.norm();
    s.arrow = arrows && f > 1e-6;
    if (s.arrow) {
      const double len = std::max(overlay.force_scale * f, overlay.min_arrow_length);
      if (!Project(c.position + len / f * c.force, vp, &s.x1, &s.y1)) s.arrow = false;
    }
    out->push_back(s);
  };
  std::vector<Screen> marks, ghosts;
  for (const OverlayContact& c : overlay.contacts) screen(c, overlay.force_arrows, &marks);
  if (overlay.desired_arrows)
    for (const OverlayContact& c : overlay.desired) screen(c, true, &ghosts);
  // dark outlines first, then the colours, so overlapping arrows stay readable
  glColor4f(0.05f, 0.05f, 0.05f, 1.f);
  for (const Screen& s : marks) {
    if (s.arrow) Arrow2d(s.x0, s.y0, s.x1, s.y1, scale, kOutline * scale);
    if (overlay.contact_points) Disc(s.x0, s.y0, (kDotRadius + kOutline) * scale);
  }
  Color(overlay_colors::kForce);
  for (const Screen& s : marks)
    if (s.arrow) Arrow2d(s.x0, s.y0, s.x1, s.y1, scale, 0.0);
  Color(overlay_colors::kContact);
  for (const Screen& s : marks)
    if (overlay.contact_points) Disc(s.x0, s.y0, kDotRadius * scale);
  // the desired forces last, as outlines: dark under cyan, so a true arrow stays visible inside
  glColor4f(0.05f, 0.05f, 0.05f, 1.f);
  for (const Screen& s : ghosts)
    if (s.arrow) ArrowOutline2d(s.x0, s.y0, s.x1, s.y1, scale, static_cast<float>(4 * scale));
  Color(overlay_colors::kDesired);
  for (const Screen& s : ghosts)
    if (s.arrow) ArrowOutline2d(s.x0, s.y0, s.x1, s.y1, scale, static_cast<float>(2 * scale));

  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glPopAttrib();

  // the HUD's box at the top left (mjr_overlay: the longest line, a line height per line, and
  // margins, here taken generously): a label that would land under it goes just below it
  double hud_w = 0, hud_h = 0;
  if (!overlay.hud.empty()) {
    for (const std::string& line : overlay.hud) {
      double w = 0;
      for (unsigned char c : line) w += c < 127 ? context_.charWidth[c] : 0;
      hud_w = std::max(hud_w, w);
    }
    hud_w += 2.0 * context_.charHeight;
    hud_h = (overlay.hud.size() + 0.8) * context_.charHeight;
  }
  // labels: white with a shadow, a little up and right of the point
  for (const OverlayLabel& l : overlay.labels) {
    double x, y;
    if (!Project(l.position, vp, &x, &y)) continue;
    const double top = vp.bottom + vp.height;
    if (x - vp.left < hud_w && y > top - hud_h - context_.charHeight)
      y = top - hud_h - context_.charHeight;
    mjr_text(mjFONT_SHADOW, l.text.c_str(), &context_, static_cast<float>((x - vp.left) / vp.width),
             static_cast<float>((y - vp.bottom) / vp.height), 1.f, 1.f, 1.f);
  }
}

void SceneRenderer::Draw(const mjData* d, const Overlay& overlay, const mjrRect& viewport) {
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
  DrawOnTop(overlay, viewport);

  if (!overlay.hud.empty()) {
    std::string text;
    for (const std::string& line : overlay.hud) text += (text.empty() ? "" : "\n") + line;
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &context_);
  }
}

void SceneRenderer::ReadPixels(const mjrRect& viewport, Frame* frame) {
  frame->width = viewport.width;
  frame->height = viewport.height;
  const size_t pixels = static_cast<size_t>(viewport.width) * viewport.height;
  frame->rgb.resize(3 * pixels);
  const size_t row = 3 * static_cast<size_t>(viewport.width);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    bottom_up_.resize(3 * pixels);
    mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
    for (int y = 0; y < viewport.height; ++y)
      std::memcpy(frame->rgb.data() + row * y, bottom_up_.data() + row * (viewport.height - 1 - y),
                  row);
    return;
  }
  // The offscreen buffer, read as mjr_readPixels does (resolve the multisampled buffer into
  // the single-sample one, then glReadPixels), but as 4-byte RGBA: that is the buffer's own
  // layout, which Mesa copies row by row, where packing to 3-byte RGB goes through its generic
  // per-pixel conversion. The alpha byte is dropped while the rows are flipped top-down.
  GLint read_fbo = 0, draw_fbo = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo);
  if (context_.offSamples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, context_.offFBO);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, context_.offFBO_r);
    glBlitFramebuffer(viewport.left, viewport.bottom, viewport.left + viewport.width,
                      viewport.bottom + viewport.height, viewport.left, viewport.bottom,
                      viewport.left + viewport.width, viewport.bottom + viewport.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, context_.offFBO_r);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, context_.offFBO);
  }
  bottom_up_.resize(4 * pixels);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(viewport.left, viewport.bottom, viewport.width, viewport.height, GL_RGBA,
               GL_UNSIGNED_BYTE, bottom_up_.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_fbo);
  for (int y = 0; y < viewport.height; ++y) {
    const uint8_t* src =
        bottom_up_.data() + 4 * static_cast<size_t>(viewport.width) * (viewport.height - 1 - y);
    uint8_t* dst = frame->rgb.data() + row * y;
    for (int x = 0; x < viewport.width; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
}

void SceneRenderer::Render(const mjData* d, const Overlay& overlay, Frame* frame) {
  const mjrRect viewport = {0, 0, options_.width, options_.height};
  Draw(d, overlay, viewport);
  ReadPixels(viewport, frame);
}

}  // namespace inhand
