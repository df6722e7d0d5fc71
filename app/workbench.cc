#include "app/workbench.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/log.h"
#include "app/run_folder.h"
#include "core/model/hand_model.h"
#include "core/scenario/controller_yaml.h"
#include "core/sim/episode.h"
#include "core/sim/scene_builder.h"
#include "core/trace/columns.h"
#include "core/trace/metrics.h"
#include "core/trace/trace_writer.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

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

// a file of a run that did not finish gets the partial marker: x.mp4 -> x.partial.mp4
void MarkPartial(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return;
  fs::rename(p, p.parent_path() / (p.stem().string() + ".partial" + p.extension().string()), ec);
  if (ec) throw IoError(p.string() + ": cannot rename: " + ec.message());
}

// closes a video sink and gives its files the partial marker back: they play up to the point
// the run reached, and say by their names that the run did not finish. A sink that fails to
// close (its disk full) may leave its video and storyboard cut short: those are marked too.
void CloseVideoAsPartial(std::unique_ptr<FrameSink> video, const fs::path& dir) {
  std::vector<std::string> files;
  try {
    files = video->Close();
  } catch (...) {
    MarkPartial(dir / kVideoFile);
    MarkPartial(dir / kStoryboardFile);
    throw;
  }
  for (const auto& f : files) MarkPartial(f);
}

std::string HostName() {
  char buf[256] = "";
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown host";
  return buf;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string FolderHolder(const RunOptions& options, const std::string& started) {
  return "pid " + std::to_string(getpid()) + " on " + HostName() + " since " + started +
         (options.command_line.empty() ? "" : ": " + options.command_line);
}

// the run's streams and what is made from them: the trace (its rows feed the metrics), the
// video, and at the end metrics.json and the figures; or, for a run that did not finish, the
// partial trace and video and no metrics
class RunOutputs {
 public:
  RunOutputs(const scenario::Scenario& s, const RunOptions& options, const fs::path& dir)
      : s_(s), options_(options), dir_(dir) {}

  // the scene (with the initial state as a keyframe), the resolved scenario; the streams
  void Open(const sim::World& world, const std::string& xml) {
    WriteFileAtomically(dir_ / "scene.xml", SceneWithInitialKeyframe(xml, world));
    WriteFileAtomically(dir_ / "scenario.resolved.yaml", s_.ResolvedYaml());
    if (s_.outputs.video && options_.make_video)
      video_ = options_.make_video(world, s_, dir_.string());
    trace_ = std::make_unique<TraceWriter>((dir_ / "trace.csv").string());
    trace::DeclareColumns(trace_.get());
    MetricsOptions metrics_options;
    metrics_options.timestep = s_.physics.timestep;
    metrics_ = std::make_unique<MetricsAccumulator>(trace_->names(), metrics_options);
  }

  void Write(const trace::TraceRecord& record) {
    trace::WriteRecord(record, trace_.get());
    metrics_->Add(trace_->row());
  }

  // a video frame where one is due; the HUD says what the controller does
  void Frame(FrameContext f, const Controller& controller) {
    if (!video_ || f.truth.t + 1e-9 < next_frame_) return;
    f.hud = controller.Describe();
    f.dropped = metrics_->dropped();
    video_->OnFrame(f);
    next_frame_ += 1.0 / s_.outputs.fps;
  }

  // complete: trace, video, metrics, figures; interrupted: the complete rows and a playable
  // video up to here, no metrics or figures
  void Finish(RunResult* result, nlohmann::ordered_json* manifest) {
    if (result->signal) {
      trace_->ClosePartial();
      if (video_) CloseVideoAsPartial(std::move(video_), dir_);
      result->status = "interrupted";
      (*manifest)["signal"] = SignalName(result->signal);
      char t[48];
      std::snprintf(t, sizeof(t), " at t=%.3f s", result->simulated_seconds);
      result->error = "interrupted by " + SignalName(result->signal) + t;
      return;
    }
    const std::string trace_path = trace_->Finalize();
    if (video_) {
      // a video that cannot be finished (a full disk) is a failed run's, cut short
      const std::unique_ptr<FrameSink> video = std::move(video_);
      try {
        video->Close();
      } catch (...) {
        MarkPartial(dir_ / kVideoFile);
        MarkPartial(dir_ / kStoryboardFile);
        throw;
      }
    }
    result->metrics = metrics_->Values();
    result->outcome = metrics_->outcome();
    result->state_sequence = metrics_->StateSequence();
    WriteFileAtomically(dir_ / "metrics.json",
                        MetricsJson(result->metrics, result->state_sequence));
    if (s_.outputs.figures && options_.figures && options_.make_figures)
      options_.make_figures(trace_path, (dir_ / "figures").string());
    result->ok = true;
    result->status = "complete";
  }

  // failed: whatever was written stays under its partial name; no metrics.json
  void Fail(const std::string& error, RunResult* result) {
    result->ok = false;
    result->status = "failed";
    result->error = error;
    if (video_) {
      try {
        CloseVideoAsPartial(std::move(video_), dir_);
      } catch (const std::exception& e) {
        log().debug("closing the video of a failed run: {}", e.what());
      }
    }
    if (trace_) trace_->Abandon();
    std::error_code ec;
    fs::remove(dir_ / "metrics.json", ec);
  }

 private:
  const scenario::Scenario& s_;
  const RunOptions& options_;
  const fs::path dir_;
  std::unique_ptr<FrameSink> video_;
  std::unique_ptr<TraceWriter> trace_;
  std::unique_ptr<MetricsAccumulator> metrics_;
  double next_frame_ = 0.0;
};

nlohmann::ordered_json StartManifest(const scenario::Scenario& s, const RunOptions& options,
                                     const std::string& started) {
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
  return manifest;
}

// the manifest's last write: how the run ended, its outcome, times and files
void EndManifest(RunFolder* folder, nlohmann::ordered_json* manifest, RunResult* result) {
  nlohmann::ordered_json& m = *manifest;
  m["status"] = result->status;
  if (result->status == "complete") {
    const Outcome& o = result->outcome;
    m["outcome"] = {
        {"status", o.status},
        {"time_s", o.time < 0 ? nlohmann::json(nullptr) : nlohmann::json(o.time)},
        {"reason", o.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.reason)}};
  }
  if (!result->error.empty())
    m[result->status == "interrupted" ? "reason" : "error"] = result->error;
  m["finished_utc"] = UtcNow();
  m["simulated_seconds"] = result->simulated_seconds;
  m["physics_steps"] = result->steps;
  m["wall_seconds"] = result->wall_seconds;
  m["files"] = folder->Files();
  try {
    folder->WriteManifest(m.dump(2) + "\n", true);
  } catch (const IoError& e) {
    // the "running" manifest stays: the folder still says it did not finish
    result->ok = false;
    result->status = "failed";
    result->error = (result->error.empty() ? "" : result->error + "; then ") + e.what();
  }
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
  // the controller knows its own hand's joint servo (the scenario's `hand:`), not the object
  scenario::ControllerSpec spec = s.controller;
  ServoModel& servo = spec.manipulation.local.servo;
  servo.kp = s.hand.kp;
  servo.damping = s.hand.damping;
  servo.armature = s.hand.armature;
  return scenario::BuildController(spec, model);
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
  RunFolder folder(dir, FolderHolder(options, started), options.replace_existing);
  const auto wall_start = std::chrono::steady_clock::now();
  nlohmann::ordered_json manifest = StartManifest(s, options, started);
  // first: a run killed at any later point leaves a folder that says it did not finish
  folder.WriteManifest(manifest.dump(2) + "\n", false);
  RunOutputs out(s, options, dir);
  // the world outlives the outputs' end: the video thread renders frames from its model until a
  // failed run's video is closed (a world gone with the exception crashed it, exit 139)
  std::optional<sim::World> live_world;
  try {
    // everything that can fail on bad input fails here, before the first step
    auto controller = MakeController(s);
    const std::string xml = sim::BuildSceneXml(s);
    sim::World& world = live_world.emplace(s, xml);
    out.Open(world, xml);
    sim::HumanRelease human(s.object.human);
    sim::TrueRotation rotation(world.Truth().object.linear());
    const int substeps = s.steps_per_control();
    const long ticks = std::lround(s.duration / (substeps * s.physics.timestep));
    Progress progress(options.progress, s.duration);
    for (long tick = 0; tick <= ticks; ++tick) {
      const sim::GroundTruth truth = world.Truth();
      const SensorFrame frame = world.Sense(truth);
      if (tick == 0) controller->Reset(frame);
      const ControlCommand cmd = controller->Step(frame);
      world.SetJointTargets(cmd.q_desired);
      human.Update(truth, cmd, &world);
      rotation.Update(truth.object.linear(), cmd);
      // the last row is always written: it carries how the run ended
      const bool last = tick == ticks || controller->Done();
      if (tick % s.outputs.trace_decimation == 0 || last)
        out.Write(sim::Record(truth, rotation, frame, cmd));
      out.Frame(FrameContext{world, truth, frame, cmd, ""}, *controller);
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
    out.Finish(&result, &manifest);
  } catch (const std::exception& e) {
    out.Fail(e.what(), &result);
  }
  result.wall_seconds = SecondsSince(wall_start);
  EndManifest(&folder, &manifest, &result);
  return result;
}

}  // namespace inhand::app
