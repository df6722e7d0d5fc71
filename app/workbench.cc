#include "app/workbench.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/model/hand_model.h"
#include "core/scenario/controller_yaml.h"
#include "core/sim/scene_builder.h"
#include "core/trace/metrics.h"
#include "core/trace/trace_writer.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

// writes a whole file through a temporary and a rename
void WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

Vec3 RotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// the columns of trace.csv (core/trace/COLUMNS.md), in one place
struct TraceColumns {
  int pos, quat, vel, angvel, rel_rot, cum_rot, est_pos, est_quat, tgt_pos, tgt_quat, des_rot,
      des_trans, active, motion_id, state, phase, holding, other;
  struct Finger {
    int contact, force, force_true, force_des, point, point_true, role, primitive;
  };
  std::array<Finger, kNumFingers> f;
  std::array<int, kNumJoints> q, q_des;

  explicit TraceColumns(TraceWriter& w) {
    pos = w.AddVec3("obj/true/pos");
    quat = w.AddQuat("obj/true/quat");
    vel = w.AddVec3("obj/true/vel");
    angvel = w.AddVec3("obj/true/angvel");
    rel_rot = w.AddVec3("obj/true/rel_rot");
    cum_rot = w.AddVec3("obj/true/cum_rot");
    est_pos = w.AddVec3("obj/est/pos");
    est_quat = w.AddQuat("obj/est/quat");
    tgt_pos = w.AddVec3("obj/target/pos");
    tgt_quat = w.AddQuat("obj/target/quat");
    des_rot = w.AddVec3("task/des_rot");
    des_trans = w.AddVec3("task/des_trans");
    active = w.Add("task/motion_active");
    motion_id = w.Add("task/motion_id");
    state = w.Add("task/state");
    phase = w.Add("task/phase");
    for (inhand::Finger fi : kAllFingers) {
      const std::string p = std::string("finger/") + Letter(fi) + "/";
      auto& c = f[Index(fi)];
      c.contact = w.Add(p + "contact");
      c.force = w.Add(p + "force");
      c.force_true = w.Add(p + "force_true");
      c.force_des = w.Add(p + "force_des");
      c.point = w.AddVec3(p + "point");
      c.point_true = w.AddVec3(p + "point_true");
      c.role = w.Add(p + "role");
      c.primitive = w.Add(p + "primitive");
    }
    for (int k = 0; k < kNumJoints; ++k) {
      const std::string p = std::string("joint/") + kFingerLetter[k / kJointsPerFinger] +
                            std::to_string(k % kJointsPerFinger) + "/";
      q[k] = w.Add(p + "q");
      q_des[k] = w.Add(p + "q_des");
    }
    holding = w.Add("human/holding");
    other = w.Add("contact/other");
  }
};

class Progress {
 public:
  explicit Progress(bool on, double total) : on_(on && isatty(2)), total_(total) {}
  void Update(double t) {
    if (!on_) return;
    const int pct = static_cast<int>(100.0 * t / total_);
    if (pct == last_) return;
    last_ = pct;
    const int bar = pct * 40 / 100;
    std::fprintf(stderr, "\r[%-40s] %3d%%  t=%.2f s", std::string(bar, '#').c_str(), pct, t);
  }
  void Done() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  double total_;
  int last_ = -1;
};

void RemoveStaleOutputs(const fs::path& dir) {
  for (const char* name : {"trace.csv", "trace.partial.csv", "metrics.json", "manifest.json",
                           "video.mp4", "video.partial.mp4", "scenario.resolved.yaml", "scene.xml"})
    fs::remove(dir / name);
  fs::remove_all(dir / "figures");
  fs::remove_all(dir / "frames");
}

}  // namespace

std::string GitRevision() {
  const std::string cmd = std::string("git -C '") + INHAND_SOURCE_DIR +
                          "' describe --always --dirty --abbrev=12 2>/dev/null";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  char buf[128] = "";
  std::string out = std::fgets(buf, sizeof(buf), p) ? buf : "";
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

std::unique_ptr<Controller> MakeController(const scenario::Scenario& s) {
  const HandModel model = HandModel::FromUrdfFile(s.hand.urdf);
  return scenario::BuildController(*s.controller, model);
}

std::string MetricsJson(const std::vector<std::pair<std::string, double>>& metrics,
                        const std::string& state_sequence) {
  nlohmann::ordered_json j;
  for (const auto& [key, value] : metrics) {
    nlohmann::ordered_json* node = &j;
    size_t start = 0;
    for (size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
      node = &(*node)[key.substr(start, dot - start)];
    (*node)[key.substr(start)] = value;
  }
  if (!state_sequence.empty()) j["regrasp"]["state_sequence"] = state_sequence;
  return j.dump(2) + "\n";
}

RunResult Run(const scenario::Scenario& s, const RunOptions& options) {
  RunResult result;
  result.out_dir = options.out_dir;
  const fs::path dir(options.out_dir);
  fs::create_directories(dir);
  RemoveStaleOutputs(dir);
  const auto wall_start = std::chrono::steady_clock::now();

  nlohmann::ordered_json manifest;
  manifest["scenario"] = s.file;
  manifest["name"] = s.name;
  manifest["seed"] = s.seed;
  manifest["git_revision"] = GitRevision();
  manifest["inhand_version"] = INHAND_VERSION;
  manifest["mujoco_version"] = mj_version();
  manifest["eigen_version"] = std::to_string(EIGEN_WORLD_VERSION) + "." +
                              std::to_string(EIGEN_MAJOR_VERSION) + "." +
                              std::to_string(EIGEN_MINOR_VERSION);
  manifest["compiler"] = __VERSION__;
  manifest["status"] = "running";
  std::unique_ptr<TraceWriter> trace;
  std::unique_ptr<FrameSink> video;
  try {
    // everything that can fail on bad input fails here, before the first step
    auto controller = MakeController(s);
    const std::string xml = sim::BuildSceneXml(s);
    sim::World world(s, xml);
    WriteAtomically(dir / "scene.xml", xml);
    WriteAtomically(dir / "scenario.resolved.yaml", s.ResolvedYaml());
    if (s.outputs.video && options.make_video) video = options.make_video(world, s, dir.string());

    trace = std::make_unique<TraceWriter>((dir / "trace.csv").string());
    const TraceColumns c(*trace);
    MetricsAccumulator metrics(trace->names());

    const int substeps = s.steps_per_control();
    const double control_dt = substeps * s.physics.timestep;
    const long ticks = std::lround(s.duration / control_dt);
    Progress progress(options.progress, s.duration);
    double release_at = s.object.human.release_time >= 0 ? s.object.human.release_time : -1.0;
    Eigen::Matrix3d r_prev = world.Truth().object.linear(), r_motion0 = r_prev;
    Vec3 cum = Vec3::Zero();
    bool was_active = false;
    int last_motion_id = 0;
    double next_frame = 0.0;
    for (long tick = 0; tick <= ticks; ++tick) {
      const sim::GroundTruth truth = world.Truth();
      const SensorFrame frame = world.Sense(truth);
      if (tick == 0) controller->Reset(frame);
      const ControlCommand cmd = controller->Step(frame);
      world.SetJointTargets(cmd.q_desired);

      // the human lets go at a set time, or once the controller reports a stable grasp
      if (world.human_holding()) {
        if (s.object.human.release_on_request && cmd.release_object && release_at < 0)
          release_at = truth.t + s.object.human.release_delay;
        if (release_at >= 0 && truth.t >= release_at - 1e-9) world.ReleaseObject();
      }

      // ground-truth rotations: since the motion started, and accumulated since t = 0
      const Eigen::Matrix3d r = truth.object.linear();
      if (cmd.motion_active && (!was_active || cmd.motion_id != last_motion_id)) r_motion0 = r;
      was_active = cmd.motion_active;
      last_motion_id = cmd.motion_id;
      cum += RotationVector(r * r_prev.transpose());
      r_prev = r;

      if (tick % s.outputs.trace_decimation == 0) {
        TraceWriter& w = *trace;
        w.Set(0, truth.t);
        w.SetVec3(c.pos, truth.object.translation());
        w.SetQuat(c.quat, Quat(truth.object.linear()));
        w.SetVec3(c.vel, truth.linear_velocity);
        w.SetVec3(c.angvel, truth.angular_velocity);
        w.SetVec3(c.rel_rot,
                  cmd.motion_active ? RotationVector(r * r_motion0.transpose()) : Vec3::Zero());
        w.SetVec3(c.cum_rot, cum);
        w.SetVec3(c.est_pos, frame.object.pose.translation());
        w.SetQuat(c.est_quat, Quat(frame.object.pose.linear()));
        w.SetVec3(c.tgt_pos, cmd.target.translation());
        w.SetQuat(c.tgt_quat, Quat(cmd.target.linear()));
        w.SetVec3(c.des_rot, cmd.motion_rotation);
        w.SetVec3(c.des_trans, cmd.motion_translation);
        w.Set(c.active, cmd.motion_active);
        w.Set(c.motion_id, cmd.motion_id);
        w.Set(c.state, cmd.task_state);
        w.Set(c.phase, cmd.task_phase);
        for (int i = 0; i < kNumFingers; ++i) {
          const auto& fc = c.f[i];
          w.Set(fc.contact, frame.tactile[i].in_contact);
          w.Set(fc.force, frame.tactile[i].force);
          w.Set(fc.force_true, truth.pads[i].force);
          w.Set(fc.force_des, cmd.finger[i].force_desired);
          w.SetVec3(fc.point, frame.tactile[i].point);
          w.SetVec3(fc.point_true, truth.pads[i].point);
          w.Set(fc.role, static_cast<int>(cmd.finger[i].role));
          w.Set(fc.primitive, cmd.finger[i].primitive);
        }
        for (int k = 0; k < kNumJoints; ++k) {
          w.Set(c.q[k], truth.q[k]);
          w.Set(c.q_des[k], cmd.q_desired[k]);
        }
        w.Set(c.holding, truth.human_holding);
        w.Set(c.other, truth.other_contacts);
        w.EndRow();
        metrics.Add(w.row());
      }
      if (video && truth.t + 1e-9 >= next_frame) {
        char hud[160];
        std::snprintf(hud, sizeof(hud), "t = %.2f s   %s", truth.t, controller->Describe().c_str());
        video->OnFrame(FrameContext{world, truth, frame, cmd, hud});
        next_frame += 1.0 / s.outputs.fps;
      }
      progress.Update(truth.t);
      if (tick == ticks || controller->Done()) break;
      world.Step(substeps);
      result.steps += substeps;
    }
    progress.Done();
    result.simulated_seconds = world.time();

    // finalise: trace, video, metrics, figures, and the manifest last
    const std::string trace_path = trace->Finalize();
    std::vector<std::string> files = {"scenario.resolved.yaml", "scene.xml", "trace.csv"};
    if (video) {
      for (const auto& f : video->Close()) files.push_back(fs::relative(f, dir).string());
      video.reset();
    }
    result.metrics = metrics.Numbers();
    result.state_sequence = metrics.StateSequence();
    WriteAtomically(dir / "metrics.json", MetricsJson(result.metrics, result.state_sequence));
    files.push_back("metrics.json");
    if (s.outputs.figures && options.figures && options.make_figures) {
      for (const auto& f : options.make_figures(trace_path, (dir / "figures").string()))
        files.push_back(fs::relative(f, dir).string());
    }
    result.ok = true;
    manifest["status"] = "complete";
    manifest["files"] = files;
  } catch (const std::exception& e) {
    result.ok = false;
    result.error = e.what();
    manifest["status"] = "failed";
    manifest["error"] = e.what();
    if (video) {
      try {
        video->Close();
      } catch (...) {
      }
      video.reset();
    }
    if (trace) manifest["partial_trace"] = fs::path(trace->Abandon()).filename().string();
    fs::remove(dir / "metrics.json");
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  manifest["simulated_seconds"] = result.simulated_seconds;
  manifest["physics_steps"] = result.steps;
  manifest["wall_seconds"] = result.wall_seconds;
  WriteAtomically(dir / "manifest.json", manifest.dump(2) + "\n");
  return result;
}

}  // namespace inhand::app
