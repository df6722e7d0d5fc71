#include "app/workbench.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/log.h"
#include "app/run_folder.h"
#include "core/model/hand_model.h"
#include "core/scenario/controller_yaml.h"
#include "core/sim/scene_builder.h"
#include "core/trace/metrics.h"
#include "core/trace/trace_writer.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

Vec3 RotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// the columns of trace.csv (core/trace/COLUMNS.md), in one place
struct TraceColumns {
  int pos, quat, vel, angvel, rel_rot, cum_rot, est_pos, est_quat, tgt_pos, tgt_quat, des_rot,
      des_trans, active, motion_id, state, phase, fault, pending, holding, other;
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
    fault = w.Add("task/fault");
    pending = w.Add("task/pending");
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

std::string SignalName(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(sig);
  }
}

// closes a video sink and gives its files the partial marker back: they play up to the point
// the run reached, and say by their names that the run did not finish
void CloseVideoAsPartial(std::unique_ptr<FrameSink> video) {
  for (const auto& f : video->Close()) {
    const fs::path p(f);
    const fs::path partial =
        p.parent_path() / (p.stem().string() + ".partial" + p.extension().string());
    std::error_code ec;
    fs::rename(p, partial, ec);
    if (ec) throw IoError(p.string() + ": cannot rename: " + ec.message());
  }
}

std::string HostName() {
  char buf[256] = "";
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown host";
  return buf;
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

std::string CompilerName() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

std::string EigenVersion() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

std::string SceneWithInitialKeyframe(const std::string& xml, const sim::World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  auto list = [](const mjtNum* v, int n) {
    std::string out;
    char buf[32];
    for (int i = 0; i < n; ++i) {
      std::snprintf(buf, sizeof(buf), "%s%.17g", i ? " " : "", v[i]);
      out += buf;
    }
    return out;
  };
  const std::string key = "  <keyframe>\n    <key name=\"initial\" time=\"0\" qpos=\"" +
                          list(d->qpos, m->nq) + "\" ctrl=\"" + list(d->ctrl, m->nu) +
                          "\"/>\n  </keyframe>\n";
  const size_t end = xml.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("scene has no </mujoco>");
  return xml.substr(0, end) + key + xml.substr(end);
}

std::unique_ptr<Controller> MakeController(const scenario::Scenario& s) {
  const HandModel model = HandModel::FromUrdfFile(s.hand.urdf);
  return scenario::BuildController(*s.controller, model);
}

std::string MetricsJson(const MetricList& metrics, const std::string& state_sequence) {
  nlohmann::ordered_json j;
  for (const auto& [key, value] : metrics) {
    nlohmann::ordered_json* node = &j;
    size_t start = 0;
    for (size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
      node = &(*node)[key.substr(start, dot - start)];
    std::visit([&](const auto& v) { (*node)[key.substr(start)] = v; }, value);
  }
  if (!state_sequence.empty()) j["regrasp"]["state_sequence"] = state_sequence;
  return j.dump(2) + "\n";
}

RunResult Run(const scenario::Scenario& s, const RunOptions& options) {
  RunResult result;
  result.out_dir = options.out_dir;
  const fs::path dir(options.out_dir);
  const std::string started = UtcNow();
  RunFolder folder(dir,
                   "pid " + std::to_string(getpid()) + " on " + HostName() + " since " + started +
                       (options.command_line.empty() ? "" : ": " + options.command_line),
                   options.replace_existing);
  const auto wall_start = std::chrono::steady_clock::now();

  nlohmann::ordered_json manifest;
  manifest["status"] = "running";
  manifest["scenario"] = s.file;
  manifest["name"] = s.name;
  manifest["seed"] = s.seed;
  manifest["duration"] = s.duration;
  manifest["started_utc"] = started;
  manifest["command_line"] = options.command_line;
  manifest["overrides"] = options.overrides;
  manifest["pid"] = getpid();
  manifest["host"] = HostName();
  manifest["git_revision"] = GitRevision();
  manifest["inhand_version"] = INHAND_VERSION;
  manifest["mujoco_version"] = mj_versionString();
  manifest["eigen_version"] = EigenVersion();
  manifest["compiler"] = CompilerName();
  // first: a run killed at any later point leaves a folder that says it did not finish
  folder.WriteManifest(manifest.dump(2) + "\n", false);

  std::unique_ptr<TraceWriter> trace;
  std::unique_ptr<FrameSink> video;
  try {
    // everything that can fail on bad input fails here, before the first step
    auto controller = MakeController(s);
    const std::string xml = sim::BuildSceneXml(s);
    sim::World world(s, xml);
    WriteFileAtomically(dir / "scene.xml", SceneWithInitialKeyframe(xml, world));
    WriteFileAtomically(dir / "scenario.resolved.yaml", s.ResolvedYaml());
    if (s.outputs.video && options.make_video) video = options.make_video(world, s, dir.string());

    trace = std::make_unique<TraceWriter>((dir / "trace.csv").string());
    const TraceColumns c(*trace);
    MetricsOptions metrics_options;
    metrics_options.timestep = s.physics.timestep;
    MetricsAccumulator metrics(trace->names(), metrics_options);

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

      // the last row is always written: it carries how the run ended
      const bool last = tick == ticks || controller->Done();
      if (tick % s.outputs.trace_decimation == 0 || last) {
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
        w.Set(c.fault, cmd.fault);
        w.Set(c.pending, cmd.pending);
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
      result.simulated_seconds = truth.t;
      if (last) break;
      if (options.stop && *options.stop) {
        result.signal = *options.stop;
        break;
      }
      world.Step(substeps);
      result.steps += substeps;
    }
    progress.Done();
    result.simulated_seconds = world.time();

    if (result.signal) {
      // interrupted: the complete rows and a playable video up to here, no metrics or figures
      trace->ClosePartial();
      if (video) CloseVideoAsPartial(std::move(video));
      result.status = "interrupted";
      manifest["signal"] = SignalName(result.signal);
      char t[48];
      std::snprintf(t, sizeof(t), " at t=%.3f s", world.time());
      result.error = "interrupted by " + SignalName(result.signal) + t;
    } else {
      // finalise: trace, video, metrics, figures, and the manifest last
      const std::string trace_path = trace->Finalize();
      if (video) {
        video->Close();
        video.reset();
      }
      result.metrics = metrics.Values();
      result.outcome = metrics.outcome();
      result.state_sequence = metrics.StateSequence();
      WriteFileAtomically(dir / "metrics.json", MetricsJson(result.metrics, result.state_sequence));
      if (s.outputs.figures && options.figures && options.make_figures)
        options.make_figures(trace_path, (dir / "figures").string());
      result.ok = true;
      result.status = "complete";
    }
  } catch (const std::exception& e) {
    result.ok = false;
    result.status = "failed";
    result.error = e.what();
    if (video) {
      try {
        CloseVideoAsPartial(std::move(video));
      } catch (const std::exception& e) {
        log().debug("closing the video of a failed run: {}", e.what());
      }
    }
    if (trace) trace->Abandon();
    std::error_code ec;
    fs::remove(dir / "metrics.json", ec);
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  manifest["status"] = result.status;
  if (result.status == "complete") {
    const Outcome& o = result.outcome;
    manifest["outcome"] = {
        {"status", o.status},
        {"time_s", o.time < 0 ? nlohmann::json(nullptr) : nlohmann::json(o.time)},
        {"reason", o.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.reason)}};
  }
  if (!result.error.empty())
    manifest[result.status == "interrupted" ? "reason" : "error"] = result.error;
  manifest["finished_utc"] = UtcNow();
  manifest["simulated_seconds"] = result.simulated_seconds;
  manifest["physics_steps"] = result.steps;
  manifest["wall_seconds"] = result.wall_seconds;
  manifest["files"] = folder.Files();
  try {
    folder.WriteManifest(manifest.dump(2) + "\n", true);
  } catch (const IoError& e) {
    // the "running" manifest stays: the folder still says it did not finish
    result.ok = false;
    result.status = "failed";
    result.error = (result.error.empty() ? "" : result.error + "; then ") + e.what();
  }
  return result;
}

}  // namespace inhand::app
