#include "app/view.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <memory>
#include <sstream>

#include "app/run_folder.h"
#include "app/video_sink.h"
#include "app/workbench.h"
#include "core/scenario/scenario.h"
#include "core/sim/episode.h"
#include "core/sim/world.h"
#include "core/task/phases.h"
#include "core/trace/trace_table.h"
#include "render/scene_renderer.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

constexpr double kPlotWindow = 5.0;   // seconds of history in the live plots
constexpr double kPlotPeriod = 0.01;  // one plot point per 10 ms of simulated time
constexpr int kSliderHeight = 30;     // [px]
constexpr double kMinSpeed = 1.0 / 16, kMaxSpeed = 16.0;

constexpr char kKeyHelp[] =
    "Space      pause / resume (replay: play / pause)\n"
    "Right      single step (replay: next frame)\n"
    "Left       replay: previous frame\n"
    "- / =      slower / faster (x0.5 / x2)\n"
    "Backspace  reset (replay: back to the start)\n"
    "0          free camera (mouse: left rotate, right pan, scroll zoom)\n"
    "1..9       the scenario's cameras\n"
    "A          force arrows\n"
    "D          desired forces (ghost arrows)\n"
    "C          contact points\n"
    "O          object and target frames (O')\n"
    "R          finger roles (pad colours)\n"
    "L          finger labels\n"
    "U          HUD\n"
    "G          plots\n"
    "P          screenshot (view_NNN.png)\n"
    "H, F1      this help\n"
    "Esc        quit\n"
    "Slider     replay: click or drag it to scrub";

// one sample of the plots: true and desired normal force per finger, rotation error
struct PlotSample {
  double t = 0;
  std::array<double, kNumFingers> force{}, desired{};
  double rot_error = 0;  // |true rotation since the motion started - desired| [rad]
};

// what the window shows: a live simulation or a replayed trace
class Source {
 public:
  virtual ~Source() = default;
  virtual const sim::World& world() const = 0;
  virtual Overlay MakeOverlay() const = 0;
  virtual double time() const = 0;
  virtual double duration() const = 0;
  // advances by simulated seconds (live: whole control ticks; replay: clamped to the trace)
  virtual void Advance(double seconds) = 0;
  virtual void StepOnce(int direction) = 0;
  virtual void Reset() = 0;
  virtual std::vector<PlotSample> Plot() const = 0;
  virtual bool replay() const { return false; }
  virtual void Seek(double /*t*/) {}
};

// the run loop's tick, stepped by the window: sense, control, servo targets, human release,
// physics; ground truth only for the overlay and the plots
class LiveSource final : public Source {
 public:
  explicit LiveSource(scenario::Scenario s) : s_(std::move(s)) { Reset(); }

  const sim::World& world() const override { return *world_; }
  double time() const override { return world_->time(); }
  double duration() const override { return s_.duration; }

  void Reset() override {
    world_ = std::make_unique<sim::World>(s_);
    controller_ = MakeController(s_);
    tick_ = 0;
    human_ = std::make_unique<sim::HumanRelease>(s_.object.human);
    rotation_ = std::make_unique<sim::TrueRotation>(world_->Truth().object.linear());
    plot_.clear();
    error_.clear();
    Tick(false);  // the controller's first command, without a physics step
  }

  void Advance(double seconds) override {
    const double dt = s_.steps_per_control() * s_.physics.timestep;
    for (long n = std::lround(seconds / dt); n > 0 && error_.empty(); --n) Tick(true);
  }
  void StepOnce(int direction) override {
    if (direction > 0 && error_.empty()) Tick(true);
  }

  Overlay MakeOverlay() const override {
    std::vector<std::string> lines = HudLines(truth_.t, controller_->Describe(), cmd_);
    if (!error_.empty()) lines.push_back("stopped: " + error_);
    return LiveOverlay(world_->model(), world_->data(), s_.outputs, cmd_, truth_, lines);
  }

  std::vector<PlotSample> Plot() const override { return {plot_.begin(), plot_.end()}; }

 private:
  void Tick(bool step) {
    try {
      if (step) world_->Step(s_.steps_per_control());
      truth_ = world_->Truth();
      const SensorFrame frame = world_->Sense(truth_);
      if (tick_++ == 0) controller_->Reset(frame);
      cmd_ = controller_->Step(frame);
      world_->SetJointTargets(cmd_.q_desired);
      human_->Update(truth_, cmd_, world_.get());
      rotation_->Update(truth_.object.linear(), cmd_);
      if (plot_.empty() || truth_.t >= plot_.back().t + kPlotPeriod - 1e-9) {
        PlotSample p;
        p.t = truth_.t;
        for (int i = 0; i < kNumFingers; ++i) {
          p.force[i] = truth_.pads[i].force;
          p.desired[i] = cmd_.finger[i].force_desired;
        }
        p.rot_error =
            cmd_.motion_active ? (rotation_->since_motion() - cmd_.motion_rotation).norm() : 0.0;
        plot_.push_back(p);
        while (plot_.front().t < truth_.t - kPlotWindow) plot_.pop_front();
      }
      if (controller_->Done()) error_ = "the controller is done";
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }

  scenario::Scenario s_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<Controller> controller_;
  sim::GroundTruth truth_;
  ControlCommand cmd_;
  long tick_ = 0;
  std::unique_ptr<sim::HumanRelease> human_;
  std::unique_ptr<sim::TrueRotation> rotation_;
  std::deque<PlotSample> plot_;
  std::string error_;
};

class ReplaySource final : public Source {
 public:
  ReplaySource(const scenario::Scenario& s, const std::string& trace_path, bool partial)
      : s_(s),
        trace_(TraceTable::ReadCsv(trace_path, partial)),
        reader_(trace_),
        replay_(trace_, TaskNames(s)),
        world_(s_) {
    if (trace_.rows() == 0) throw std::runtime_error(trace_path + ": the trace is empty");
    Seek(trace_.time().front());
  }
  bool replay() const override { return true; }
  const sim::World& world() const override { return world_; }
  double time() const override { return t_; }
  double duration() const override { return trace_.time().back(); }
  void Seek(double t) override {
    t_ = std::clamp(t, trace_.time().front(), trace_.time().back());
    row_ = replay_.RowAt(t_);
    replay_.Apply(row_, &world_);
  }
  void Advance(double seconds) override { Seek(t_ + seconds); }
  void StepOnce(int direction) override { Seek(t_ + direction / s_.outputs.fps); }
  void Reset() override { Seek(0.0); }
  Overlay MakeOverlay() const override { return replay_.OverlayAt(row_, world_, s_.outputs); }

  std::vector<PlotSample> Plot() const override {
    std::vector<PlotSample> out;
    const size_t first = replay_.RowAt(t_ - kPlotWindow);
    const auto& time = trace_.time();
    for (size_t i = first; i <= row_; ++i) {
      if (!out.empty() && time[i] < out.back().t + kPlotPeriod - 1e-9) continue;
      const trace::TraceRecord r = reader_.At(i);
      PlotSample p;
      p.t = time[i];
      for (int f = 0; f < kNumFingers; ++f) {
        p.force[f] = r.finger[f].force_true;
        p.desired[f] = r.finger[f].force_des;
      }
      p.rot_error = (r.rel_rot - r.des_rot).norm();
      out.push_back(p);
    }
    return out;
  }

 private:
  scenario::Scenario s_;
  TraceTable trace_;
  trace::RecordReader reader_;
  TraceReplay replay_;
  sim::World world_;
  double t_ = 0;
  size_t row_ = 0;
};

// overlay parts the user switched off
struct Toggles {
  bool arrows = true, points = true, frames = true, roles = true, labels = true, hud = true,
       plots = true, help = false;
  bool desired = false;  // starts as the scenario's outputs.desired_forces
};

class Viewer {
 public:
  Viewer(const scenario::Scenario& s, std::unique_ptr<Source> source, const ViewArgs& a)
      : s_(s), source_(std::move(source)), script_(Split(a.script)) {
    toggles_.desired = s.outputs.desired_forces;
    if (!glfwInit())
      throw std::runtime_error(
          "cannot open a window: GLFW could not start (no X display? set DISPLAY, or run "
          "under xvfb-run)");
    glfwWindowHint(GLFW_SAMPLES, 4);
    window_ =
        glfwCreateWindow(a.width, a.height, ("inhand view: " + s.name).c_str(), nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw std::runtime_error(
          "cannot open a window: glfwCreateWindow failed (no OpenGL on "
          "this display?)");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(script_.empty() ? 1 : 0);
    RenderOptions ro = RenderOptionsOf(s);
    ro.surface = Surface::kWindow;
    ro.font_scale = a.width < 1000 ? 100 : 150;  // plots and help stay legible in small windows
    ro.camera = a.camera.empty() ? s.outputs.camera : a.camera;
    render_options_ = ro;
    renderer_ = std::make_unique<SceneRenderer>(source_->world().model(), ro);
    camera_name_ = ro.camera;
    figure_forces_ = std::make_unique<mjvFigure>();
    figure_error_ = std::make_unique<mjvFigure>();
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int act, int) {
      if (act != GLFW_RELEASE) Self(w)->OnKey(key);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int, int, int) { Self(w)->OnButton(); });
    glfwSetCursorPosCallback(window_,
                             [](GLFWwindow* w, double x, double y) { Self(w)->OnMove(x, y); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
      Self(w)->MoveCamera(mjMOUSE_ZOOM, 0, -0.05 * dy);
    });
    // a script starts paused, so that its steps alone decide what is shown
    paused_ = !script_.empty() || source_->replay();
  }

  ~Viewer() {
    renderer_.reset();  // GL objects before the window's context goes
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  int Loop() {
    auto last = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window_)) {
      const auto now = std::chrono::steady_clock::now();
      const double wall = std::min(0.1, std::chrono::duration<double>(now - last).count());
      last = now;
      if (!script_.empty()) {
        if (next_command_ >= script_.size()) break;  // a script never leaves a window open
        if (!RunCommand(script_[next_command_++])) return exit_code_ ? exit_code_ : 1;
      } else if (!paused_) {
        source_->Advance(speed_ * wall);
        if (source_->replay() && source_->time() >= source_->duration()) paused_ = true;
      }
      DrawWindow();
      if (!pending_shot_.empty()) {
        Screenshot(pending_shot_);
        pending_shot_.clear();
      }
      glfwSwapBuffers(window_);
      glfwPollEvents();
    }
    return exit_code_;
  }

 private:
  static Viewer* Self(GLFWwindow* w) { return static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

  static std::vector<std::string> Split(const std::string& script) {
    std::vector<std::string> out;
    std::string cmd;
    std::istringstream in(script);
    while (std::getline(in, cmd, ';')) {
      const size_t a = cmd.find_first_not_of(" \t\n"), b = cmd.find_last_not_of(" \t\n");
      if (a != std::string::npos) out.push_back(cmd.substr(a, b - a + 1));
    }
    return out;
  }

  // one script command; false ends the loop with an error
  bool RunCommand(const std::string& cmd) {
    std::istringstream in(cmd);
    std::string verb, arg;
    in >> verb >> arg;
    auto number = [&](double* v) {
      try {
        *v = std::stod(arg);
        return true;
      } catch (...) {
        std::fprintf(stderr, "inhand view: script: '%s' needs a number\n", cmd.c_str());
        exit_code_ = 2;
        return false;
      }
    };
    double v = 0;
    if (verb == "step") {
      if (!number(&v)) return false;
      for (int i = 0; i < static_cast<int>(v); ++i) source_->StepOnce(1);
    } else if (verb == "run") {  // simulated seconds
      if (!number(&v)) return false;
      source_->Advance(v);
    } else if (verb == "seek") {
      if (!number(&v)) return false;
      source_->Seek(v);
    } else if (verb == "slider") {  // a click on the slider at this fraction of its width
      if (!number(&v)) return false;
      int w, h;
      glfwGetFramebufferSize(window_, &w, &h);
      SliderClick(v * w);
    } else if (verb == "shot") {
      pending_shot_ = arg.empty() ? NextShotName() : arg;
    } else if (verb == "key") {
      const int key = KeyByName(arg);
      if (key == GLFW_KEY_UNKNOWN) {
        std::fprintf(stderr, "inhand view: script: unknown key '%s'\n", arg.c_str());
        exit_code_ = 2;
        return false;
      }
      OnKey(key);
    } else if (verb == "quit") {
      glfwSetWindowShouldClose(window_, 1);
    } else {
      std::fprintf(stderr,
                   "inhand view: script: unknown command '%s' (step N, run S, seek T, slider F, "
                   "shot PATH, key NAME, quit)\n",
                   cmd.c_str());
      exit_code_ = 2;
      return false;
    }
    return true;
  }

  static int KeyByName(std::string n) {
    std::transform(n.begin(), n.end(), n.begin(), ::tolower);
    if (n.size() == 1 && std::isalnum(static_cast<unsigned char>(n[0])))
      return std::isdigit(static_cast<unsigned char>(n[0])) ? GLFW_KEY_0 + (n[0] - '0')
                                                            : GLFW_KEY_A + (n[0] - 'a');
    static const std::pair<const char*, int> kNames[] = {
        {"space", GLFW_KEY_SPACE},         {"right", GLFW_KEY_RIGHT},  {"left", GLFW_KEY_LEFT},
        {"minus", GLFW_KEY_MINUS},         {"equal", GLFW_KEY_EQUAL},  {"f1", GLFW_KEY_F1},
        {"backspace", GLFW_KEY_BACKSPACE}, {"escape", GLFW_KEY_ESCAPE}};
    for (const auto& [name, key] : kNames)
      if (n == name) return key;
    return GLFW_KEY_UNKNOWN;
  }

  void OnKey(int key) {
    switch (key) {
      case GLFW_KEY_ESCAPE:
        glfwSetWindowShouldClose(window_, 1);
        break;
      case GLFW_KEY_SPACE:
        paused_ = !paused_;
        if (!paused_ && source_->replay() && source_->time() >= source_->duration())
          source_->Reset();
        break;
      case GLFW_KEY_RIGHT:
        paused_ = true;
        source_->StepOnce(1);
        break;
      case GLFW_KEY_LEFT:
        paused_ = true;
        source_->StepOnce(-1);
        break;
      case GLFW_KEY_MINUS:
        speed_ = std::max(kMinSpeed, speed_ / 2);
        break;
      case GLFW_KEY_EQUAL:
        speed_ = std::min(kMaxSpeed, speed_ * 2);
        break;
      case GLFW_KEY_BACKSPACE: {
        // a live reset makes a new world (a new model): the renderer follows, camera kept
        const mjvCamera cam = renderer_->camera();
        source_->Reset();
        if (!source_->replay()) {
          renderer_.reset();
          renderer_ = std::make_unique<SceneRenderer>(source_->world().model(), render_options_);
          renderer_->camera() = cam;
        }
        break;
      }
      case GLFW_KEY_A:
        toggles_.arrows = !toggles_.arrows;
        break;
      case GLFW_KEY_D:
        toggles_.desired = !toggles_.desired;
        break;
      case GLFW_KEY_C:
        toggles_.points = !toggles_.points;
        break;
      case GLFW_KEY_O:
        toggles_.frames = !toggles_.frames;
        break;
      case GLFW_KEY_R:
        toggles_.roles = !toggles_.roles;
        break;
      case GLFW_KEY_L:
        toggles_.labels = !toggles_.labels;
        break;
      case GLFW_KEY_U:
        toggles_.hud = !toggles_.hud;
        break;
      case GLFW_KEY_G:
        toggles_.plots = !toggles_.plots;
        break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1:
        toggles_.help = !toggles_.help;
        break;
      case GLFW_KEY_P:
        pending_shot_ = NextShotName();
        break;
      default:
        if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) SelectCamera(key - GLFW_KEY_0);
    }
  }

  void SelectCamera(int n) {
    if (n == 0) {
      renderer_->SetCamera("");
      camera_name_ = "free";
      return;
    }
    if (n > static_cast<int>(s_.cameras.size())) return;
    camera_name_ = s_.cameras[n - 1].name;
    renderer_->SetCamera(camera_name_);
  }

  std::string NextShotName() {
    for (;; ++shot_index_) {
      char name[32];
      std::snprintf(name, sizeof(name), "view_%03d.png", shot_index_);
      if (!fs::exists(name)) return name;
    }
  }

  void Screenshot(const std::string& path) {
    int w, h;
    glfwGetFramebufferSize(window_, &w, &h);
    Frame f;
    renderer_->ReadPixels({0, 0, w, h}, &f);
    try {
      WritePng(f, path);
      std::printf("screenshot %s (%dx%d, t = %.3f s)\n", path.c_str(), w, h, source_->time());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "inhand view: %s\n", e.what());
      exit_code_ = 1;
    }
  }

  // mouse: left rotates, right pans, middle zooms; the slider takes left clicks in replays
  void OnButton() {
    left_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    right_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    middle_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    glfwGetCursorPos(window_, &mouse_x_, &mouse_y_);
    dragging_slider_ = false;
    if (left_ && source_->replay() && InSlider(mouse_x_, mouse_y_)) {
      dragging_slider_ = true;
      SliderClick(FramebufferX(mouse_x_));
    }
  }

  void OnMove(double x, double y) {
    const double dx = x - mouse_x_, dy = y - mouse_y_;
    mouse_x_ = x;
    mouse_y_ = y;
    if (dragging_slider_) return SliderClick(FramebufferX(x));
    if (!left_ && !right_ && !middle_) return;
    int w, h;
    glfwGetWindowSize(window_, &w, &h);
    const bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
    const mjtMouse action = right_  ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                            : left_ ? (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V)
                                    : mjMOUSE_ZOOM;
    MoveCamera(action, dx / h, dy / h);
  }

  void MoveCamera(mjtMouse action, double dx, double dy) {
    mjvCamera& cam = renderer_->camera();
    if (cam.type != mjCAMERA_FREE) {
      // leave the fixed camera from where it is: its position becomes the free camera's view
      const mjvGLCamera gl =
          mjv_averageCamera(&renderer_->scene().camera[0], &renderer_->scene().camera[1]);
      renderer_->SetCamera("");
      const Vec3 fwd(gl.forward[0], gl.forward[1], gl.forward[2]);
      const Vec3 pos(gl.pos[0], gl.pos[1], gl.pos[2]);
      const Vec3 look = pos + cam.distance * fwd;
      for (int k = 0; k < 3; ++k) cam.lookat[k] = look[k];
      cam.azimuth = std::atan2(fwd.y(), fwd.x()) * 180 / M_PI;
      cam.elevation = std::asin(std::clamp(fwd.z(), -1.0, 1.0)) * 180 / M_PI;
      camera_name_ = "free";
    }
    mjv_moveCamera(source_->world().model(), action, dx, dy, &renderer_->scene(), &cam);
  }

  double FramebufferX(double window_x) const {
    int w, fw, h;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fw, &h);
    return window_x * fw / std::max(1, w);
  }
  bool InSlider(double x, double y) const {
    int w, h;
    glfwGetWindowSize(window_, &w, &h);
    return y >= h - kSliderHeight && x >= 0 && x <= w;
  }
  void SliderClick(double fb_x) {
    int w, h;
    glfwGetFramebufferSize(window_, &w, &h);
    const double f = std::clamp(fb_x / std::max(1, w), 0.0, 1.0);
    paused_ = true;
    source_->Seek(f * source_->duration());
  }

  Overlay FilteredOverlay() const {
    Overlay o = source_->MakeOverlay();
    o.force_arrows = toggles_.arrows;
    o.contact_points = toggles_.points;
    o.desired_arrows = toggles_.desired;
    if (!toggles_.frames) o.object.valid = o.target.valid = false;
    if (!toggles_.roles) o.geom_colors.clear();
    if (!toggles_.labels) o.labels.clear();
    if (!toggles_.hud) o.hud.clear();
    return o;
  }

  void DrawWindow() {
    int w, h;
    glfwGetFramebufferSize(window_, &w, &h);
    const int bottom = source_->replay() ? kSliderHeight : 0;
    const mjrRect scene_rect = {0, bottom, w, h - bottom};
    renderer_->Draw(source_->world().data(), FilteredOverlay(), scene_rect);
    mjrContext* con = &renderer_->context();
    if (toggles_.plots) DrawPlots(w, h);
    if (source_->replay()) DrawSlider(w);

    char status[160];
    std::snprintf(status, sizeof(status), "%s   speed x%g   camera %s   H: help",
                  paused_ ? "paused" : (source_->replay() ? "playing" : "running"), speed_,
                  camera_name_.c_str());
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, scene_rect, status, nullptr, con);
    if (toggles_.help) {
      std::string keys, what;
      std::istringstream in(kKeyHelp);
      for (std::string line; std::getline(in, line);) {
        const size_t gap = line.find("  ");
        keys += (keys.empty() ? "" : "\n") + line.substr(0, gap);
        what += (what.empty() ? "" : "\n") +
                (gap == std::string::npos ? "" : line.substr(line.find_first_not_of(' ', gap)));
      }
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, scene_rect, keys.c_str(), what.c_str(), con);
    }
  }

  // the four contact forces (true solid, desired pale) and the rotation error
  void DrawPlots(int w, int h) {
    const std::vector<PlotSample> samples = source_->Plot();
    // bottom right, stacked above the slider, clear of the HUD at the top left
    const int bottom = kSliderHeight + 4;
    const int pw = std::max(320, 2 * w / 5),
              ph = std::max(120, std::min(3 * h / 8, (h - bottom - 60) / 2));
    static const float kRgb[kNumFingers][3] = {
        {0.12f, 0.47f, 0.71f}, {0.84f, 0.15f, 0.16f}, {0.17f, 0.63f, 0.17f}, {1.0f, 0.5f, 0.05f}};
    auto setup = [&](mjvFigure* f, const char* title) {
      mjv_defaultFigure(f);
      std::snprintf(f->title, sizeof(f->title), "%s", title);
      std::snprintf(f->xlabel, sizeof(f->xlabel), "time [s]");
      f->flg_legend = 1;
      f->flg_extend = 1;
      f->figurergba[3] = 0.6f;
      f->gridsize[0] = 4;
      f->gridsize[1] = 3;
      std::snprintf(f->xformat, sizeof(f->xformat), "%%.1f");
      std::snprintf(f->yformat, sizeof(f->yformat), "%%.2f");
    };
    const int n = std::min<int>(samples.size(), mjMAXLINEPNT);
    const size_t first = samples.size() - n;
    mjvFigure* ff = figure_forces_.get();
    setup(ff, "force [N], pale: desired");
    for (int i = 0; i < kNumFingers; ++i) {
      for (int line : {i, kNumFingers + i}) {
        const bool desired = line >= kNumFingers;
        for (int k = 0; k < 3; ++k)
          ff->linergb[line][k] = desired ? 0.55f + 0.45f * kRgb[i][k] : kRgb[i][k];
        // the legend names the fingers once; the pale desired lines go unnamed
        std::snprintf(ff->linename[line], sizeof(ff->linename[line]), "%s",
                      desired ? "" : std::string(1, kFingerLetter[i]).c_str());
        ff->linepnt[line] = n;
        for (int k = 0; k < n; ++k) {
          const PlotSample& p = samples[first + k];
          ff->linedata[line][2 * k] = static_cast<float>(p.t);
          ff->linedata[line][2 * k + 1] = static_cast<float>(desired ? p.desired[i] : p.force[i]);
        }
      }
    }
    mjr_figure({w - pw, bottom + ph, pw, ph}, ff, &renderer_->context());
    mjvFigure* fe = figure_error_.get();
    setup(fe, "rotation error [rad]");
    std::snprintf(fe->yformat, sizeof(fe->yformat), "%%.3f");
    fe->flg_legend = 0;
    fe->range[1][0] = 0;
    fe->range[1][1] = 0.02f;  // extended by the data (flg_extend)
    fe->linepnt[0] = n;
    for (int k = 0; k < n; ++k) {
      fe->linedata[0][2 * k] = static_cast<float>(samples[first + k].t);
      fe->linedata[0][2 * k + 1] = static_cast<float>(samples[first + k].rot_error);
    }
    mjr_figure({w - pw, bottom, pw, ph}, fe, &renderer_->context());
  }

  void DrawSlider(int w) {
    mjrContext* con = &renderer_->context();
    const double d = std::max(1e-9, source_->duration());
    const int x = static_cast<int>(source_->time() / d * w);
    mjr_rectangle({0, 0, w, kSliderHeight}, 0.15f, 0.15f, 0.17f, 1.f);
    mjr_rectangle({0, kSliderHeight / 2 - 3, w, 6}, 0.45f, 0.45f, 0.5f, 1.f);
    mjr_rectangle({0, kSliderHeight / 2 - 3, x, 6}, 0.3f, 0.6f, 0.95f, 1.f);
    mjr_rectangle({std::max(0, x - 4), 2, 8, kSliderHeight - 4}, 0.95f, 0.95f, 0.95f, 1.f);
    char label[64];
    std::snprintf(label, sizeof(label), "%.2f / %.2f s", source_->time(), d);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, {0, 0, w, kSliderHeight}, label, nullptr, con);
  }

  scenario::Scenario s_;
  std::unique_ptr<Source> source_;
  std::vector<std::string> script_;
  size_t next_command_ = 0;
  GLFWwindow* window_ = nullptr;
  RenderOptions render_options_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<mjvFigure> figure_forces_, figure_error_;
  std::string camera_name_, pending_shot_;
  Toggles toggles_;
  bool paused_ = false;
  double speed_ = 1.0;
  bool left_ = false, right_ = false, middle_ = false, dragging_slider_ = false;
  double mouse_x_ = 0, mouse_y_ = 0;
  int shot_index_ = 0;
  int exit_code_ = 0;
};

}  // namespace

const char* ViewKeyHelp() { return kKeyHelp; }

ViewCommand::ViewCommand(CLI::App& cli) {
  sub_ = cli.add_subcommand("view", "a window on a live scenario or a finished run");
  sub_->footer(std::string("keys:\n") + kKeyHelp);
  sub_->add_option("target", args_.target, "scenario YAML file or run folder")->required();
  sub_->add_option("--set", args_.sets, "override: key.path=value")->take_all();
  sub_->add_option("--camera", args_.camera, "start camera (default: the scenario's)");
  sub_->add_option("--width", args_.width, "window width");
  sub_->add_option("--height", args_.height, "window height");
  sub_->add_option("--script", args_.script,
                   "commands instead of a user, ';'-separated: step N (control ticks / frames), "
                   "run S, seek T, slider F (0..1), key NAME, shot PATH, quit");
}

int CmdView(const ViewArgs& a) {
  scenario::Scenario s;
  std::unique_ptr<Source> source;
  try {
    std::vector<scenario::Override> overrides;
    for (const auto& o : a.sets) overrides.push_back(scenario::ParseOverride(o));
    if (fs::is_directory(a.target)) {
      const fs::path run(a.target);
      const TraceToRead trace = LocateTrace(a.target, "view");  // says if the run did not finish
      if (!fs::is_regular_file(trace.path))
        throw std::runtime_error(a.target + ": no trace.csv or trace.partial.csv to replay");
      s = scenario::LoadScenario((run / "scenario.resolved.yaml").string(), overrides);
      source = std::make_unique<ReplaySource>(s, trace.path, trace.partial);
    } else {
      s = scenario::LoadScenario(a.target, overrides);
      source = std::make_unique<LiveSource>(s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inhand: %s\n", e.what());
    return 2;
  }
  try {
    Viewer viewer(s, std::move(source), a);
    return viewer.Loop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inhand view: %s\n", e.what());
    return 1;
  }
}

}  // namespace inhand::app
