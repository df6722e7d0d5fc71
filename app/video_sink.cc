#include "app/video_sink.h"

#include <cstdio>
#include <filesystem>

#include "core/sim/scene_builder.h"
#include "core/trace/trace_table.h"
#include "render/gl_context.h"
#include "render/overlay.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

std::array<float, 4> RoleColor(FingerRole r) {
  switch (r) {
    case FingerRole::kGrip:
      return {0.15f, 0.45f, 0.85f, 1.f};
    case FingerRole::kExplore:
      return {0.95f, 0.65f, 0.1f, 1.f};
    default:
      return {0.35f, 0.37f, 0.4f, 1.f};
  }
}

void ColorPads(const mjModel* m, const std::array<FingerRole, kNumFingers>& roles, Overlay* o) {
  for (Finger f : kAllFingers) {
    const int g = mj_name2id(m, mjOBJ_GEOM, sim::SceneNames::TipPad(f).c_str());
    if (g >= 0) o->geom_colors.push_back({g, RoleColor(roles[Index(f)])});
  }
}

class LiveVideo final : public FrameSink {
 public:
  LiveVideo(const sim::World& world, const scenario::Scenario& s, const std::string& out_dir)
      : renderer_(world.model(),
                  {s.outputs.width, s.outputs.height, s.outputs.camera, s.outputs.fps}),
        writer_((fs::path(out_dir) / "video.mp4").string(), s.outputs.width, s.outputs.height,
                s.outputs.fps, Options(s, out_dir)),
        overlays_(s.outputs.overlays) {}

  void OnFrame(const FrameContext& f) override {
    Overlay o;
    if (overlays_) {
      const mjModel* m = f.world.model();
      const mjData* d = f.world.data();
      const int obj = mj_name2id(m, mjOBJ_GEOM, sim::SceneNames::kObjectGeom);
      // true contact forces on the object, world frame
      for (int i = 0; i < d->ncon; ++i) {
        const mjContact& c = d->contact[i];
        if (c.geom1 != obj && c.geom2 != obj) continue;
        mjtNum local[6], world[3];
        mj_contactForce(m, d, i, local);
        mju_rotVecMatT(world, local, c.frame);            // contact frame -> world
        const double sign = c.geom2 == obj ? 1.0 : -1.0;  // force of geom1 on geom2
        o.contacts.push_back(
            {Vec3(c.pos[0], c.pos[1], c.pos[2]), sign * Vec3(world[0], world[1], world[2])});
      }
      std::array<FingerRole, kNumFingers> roles;
      for (int i = 0; i < kNumFingers; ++i) roles[i] = f.command.finger[i].role;
      ColorPads(m, roles, &o);
      o.object = {true, f.truth.object.translation(), Quat(f.truth.object.linear())};
      if (f.command.target_valid)
        o.target = {true, f.command.target.translation(), Quat(f.command.target.linear())};
      o.hud.push_back(f.hud);
    }
    renderer_.Render(f.world.data(), o, &frame_);
    writer_.Push(frame_);
  }

  std::vector<std::string> Close() override {
    writer_.Close();
    return {writer_.path()};
  }

 private:
  static VideoOptions Options(const scenario::Scenario& s, const std::string& out_dir) {
    VideoOptions v;
    if (s.outputs.frames_png) v.png_dir = (fs::path(out_dir) / "frames").string();
    return v;
  }
  GlContext gl_;  // first: the renderer needs it current
  SceneRenderer renderer_;
  VideoWriter writer_;
  Frame frame_;
  bool overlays_;
};

}  // namespace

std::unique_ptr<FrameSink> MakeVideoSink(const sim::World& world, const scenario::Scenario& s,
                                         const std::string& out_dir) {
  return std::make_unique<LiveVideo>(world, s, out_dir);
}

int RenderRun(const RenderArgs& a) {
  const fs::path run(a.run);
  const fs::path resolved = run / "scenario.resolved.yaml";
  if (!fs::is_regular_file(run / "trace.csv"))
    throw std::runtime_error(a.run + ": no trace.csv (not a finished run)");
  scenario::Scenario s = scenario::LoadScenario(resolved.string());
  if (a.width) s.outputs.width = a.width;
  if (a.height) s.outputs.height = a.height;
  if (a.fps > 0) s.outputs.fps = a.fps;
  if (!a.camera.empty()) s.outputs.camera = a.camera;
  if (s.outputs.width % 2 || s.outputs.height % 2)
    throw std::runtime_error("--width and --height must be even (H.264 yuv420p)");
  const TraceTable trace = TraceTable::ReadCsv((run / "trace.csv").string());
  sim::World world(s);

  GlContext gl;
  SceneRenderer renderer(world.model(),
                         {s.outputs.width, s.outputs.height, s.outputs.camera, s.outputs.fps});
  const std::string out =
      a.out.empty() ? (run / ("video." + s.outputs.camera + ".mp4")).string() : a.out;
  VideoOptions vo;
  if (a.frames_png) vo.png_dir = (run / ("frames." + s.outputs.camera)).string();
  VideoWriter writer(out, s.outputs.width, s.outputs.height, s.outputs.fps, vo);

  auto col = [&](const std::string& n) { return &trace.Column(n); };
  std::array<const std::vector<double>*, kNumJoints> q;
  for (int k = 0; k < kNumJoints; ++k)
    q[k] = col(std::string("joint/") + kFingerLetter[k / 4] + std::to_string(k % 4) + "/q");
  const auto* px = col("obj/true/pos/x");
  const auto* py = col("obj/true/pos/y");
  const auto* pz = col("obj/true/pos/z");
  const auto* qw = col("obj/true/quat/w");
  const auto* qx = col("obj/true/quat/x");
  const auto* qy = col("obj/true/quat/y");
  const auto* qz = col("obj/true/quat/z");
  FrameClock clock(s.outputs.fps);
  Frame frame;
  for (size_t i = 0; i < trace.rows(); ++i) {
    if (!clock.Due(trace.time()[i])) continue;
    JointVector qv;
    for (int k = 0; k < kNumJoints; ++k) qv[k] = (*q[k])[i];
    Pose obj = Pose::Identity();
    obj.translation() = Vec3((*px)[i], (*py)[i], (*pz)[i]);
    obj.linear() = Quat((*qw)[i], (*qx)[i], (*qy)[i], (*qz)[i]).normalized().toRotationMatrix();
    world.SetState(qv, obj);
    Overlay o;
    if (s.outputs.overlays) {
      std::array<FingerRole, kNumFingers> roles;
      for (Finger f : kAllFingers) {
        const std::string p = std::string("finger/") + Letter(f) + "/";
        roles[Index(f)] = static_cast<FingerRole>(std::lround(trace.Column(p + "role")[i]));
        const double fn = trace.Column(p + "force_true")[i];
        if (fn <= 0) continue;
        // the trace keeps force magnitudes; draw them along the pad's normal (tip centre to point)
        const Vec3 pt(trace.Column(p + "point_true/x")[i], trace.Column(p + "point_true/y")[i],
                      trace.Column(p + "point_true/z")[i]);
        const mjData* d = world.data();
        const int tip = mj_name2id(world.model(), mjOBJ_BODY, sim::SceneNames::TipBody(f).c_str());
        const Vec3 centre(d->xpos[3 * tip], d->xpos[3 * tip + 1], d->xpos[3 * tip + 2]);
        o.contacts.push_back({pt, fn * (pt - centre).normalized()});
      }
      ColorPads(world.model(), roles, &o);
      o.object = {true, obj.translation(), Quat(obj.linear())};
      char hud[96];
      std::snprintf(hud, sizeof(hud), "t = %.2f s   (replay)", trace.time()[i]);
      o.hud.push_back(hud);
    }
    renderer.Render(world.data(), o, &frame);
    writer.Push(frame);
  }
  writer.Close();
  std::printf("wrote %s (%d frames, %dx%d, camera %s)\n", out.c_str(), writer.frames_written(),
              s.outputs.width, s.outputs.height, s.outputs.camera.c_str());
  return 0;
}

}  // namespace inhand::app
