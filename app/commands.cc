#include "app/commands.h"

#include <mujoco/mujoco.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/log.h"
#include "app/run_folder.h"
#include "app/video_sink.h"
#include "app/workbench.h"
#include "core/scenario/scenario.h"
#include "core/sim/scene_builder.h"
#include "core/sim/world.h"
#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"
#include "render/figures.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

scenario::Scenario Load(const RunArgs& a) {
  std::vector<scenario::Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(scenario::ParseOverride(s));
  return scenario::LoadScenario(a.scenario, overrides);
}

int BadInput(const std::string& what) {
  log().error("{}", what);
  return kExitBadInput;
}

int Failed(const std::string& what) {
  log().error("{}", what);
  return kExitFailed;
}

// a trace read for a command; a cut last row of an unfinished run's trace is dropped, and said
TraceTable ReadTrace(const TraceToRead& t) {
  TraceTable table = TraceTable::ReadCsv(t.path, t.partial);
  if (table.cut_last_row())
    log().warn("{}: the last row was cut when the run ended; read {} complete rows", t.path,
               table.rows());
  return table;
}

std::vector<std::string> Figures(const TraceToRead& trace, const std::string& out_dir,
                                 const std::string& title, bool degrees = false) {
  FigureOptions o;
  o.title_suffix = title;
  o.degrees = degrees;
  return WritePaperFigures(ReadTrace(trace), out_dir, o);
}

// SIGINT and SIGTERM ask a run to stop after its current control tick; a second one of the
// same kind ends the process at once (SA_RESETHAND)
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void OnStopSignal(int sig) { g_stop_signal = sig; }

class StopOnSignals {
 public:
  StopOnSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace

int CmdRun(const RunArgs& a) {
  scenario::Scenario s;
  try {
    s = Load(a);
    MakeController(s);  // the controller block is validated before anything runs
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
  RunOptions o;
  o.out_dir = a.out.empty() ? (fs::path("runs") / s.name).string() : a.out;
  o.progress = !a.quiet;
  o.replace_existing = a.force;
  o.command_line = a.command_line;
  o.overrides = a.sets;
  if (!a.no_video) o.make_video = MakeVideoSink;
  o.make_figures = [&s](const std::string& trace, const std::string& dir) {
    return Figures(TraceToRead{trace, false, ""}, dir, s.name);
  };
  log().debug("{}: running into {}", a.scenario, o.out_dir);
  RunResult r;
  {
    StopOnSignals stop;
    o.stop = &g_stop_signal;
    try {
      r = Run(s, o);
    } catch (const RunFolderRefused& e) {
      return BadInput(e.what());
    } catch (const IoError& e) {
      return Failed(e.what());
    } catch (const std::exception& e) {
      return BadInput(e.what());
    }
  }
  if (r.status == "interrupted") {
    log().error("run {}; its complete trace rows, video and manifest are in {}", r.error,
                r.out_dir);
    return 128 + r.signal;
  }
  if (!r.ok) {
    log().error("run failed: {}\n  what it wrote is kept in {} (its manifest.json lists the files)",
                r.error, r.out_dir);
    return kExitFailed;
  }
  if (!a.quiet) {
    std::printf("%s: %.2f s simulated in %.2f s wall (%.1fx real time), %zu steps\n",
                s.name.c_str(), r.simulated_seconds, r.wall_seconds,
                r.simulated_seconds / std::max(r.wall_seconds, 1e-9), r.steps);
    for (const auto& [k, v] : r.metrics)
      std::printf("  %-48s %s\n", k.c_str(), MetricText(v).c_str());
    if (!r.state_sequence.empty()) std::printf("  state sequence: %s\n", r.state_sequence.c_str());
    std::printf("outputs in %s\n", r.out_dir.c_str());
  }
  // a run that completed but did not end well (dropped, stuck, never released) failed
  if (r.outcome.status != "ok") {
    std::fprintf(stderr, "inhand: outcome %s at %.3f s: %s\n", r.outcome.status.c_str(),
                 r.outcome.time, r.outcome.reason.c_str());
    return kExitFailed;
  }
  return 0;
}

int CmdValidate(const RunArgs& a) {
  try {
    const scenario::Scenario s = Load(a);
    MakeController(s);
    sim::World world(s);  // the scene must compile too
    std::printf("%s: ok (%s, %.2f s, seed %llu)\n", a.scenario.c_str(), s.name.c_str(), s.duration,
                static_cast<unsigned long long>(s.seed));
    return 0;
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

int CmdExportScene(const RunArgs& a) {
  try {
    const scenario::Scenario s = Load(a);
    // compiled as the run would (never export a scene MuJoCo would reject), with the run's
    // initial posture as keyframe "initial"
    const std::string xml = sim::BuildSceneXml(s);
    const sim::World world(s, xml);
    WriteFileAtomically(a.out, SceneWithInitialKeyframe(xml, world));
    std::printf("wrote %s (keyframe \"initial\": the run's initial posture)\n", a.out.c_str());
    return 0;
  } catch (const IoError& e) {
    return Failed(e.what());
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

int CmdDiff(const DiffArgs& a) {
  try {
    const TraceTable actual = ReadTrace(LocateTrace(a.trace, "diff"));
    const TraceTable golden = TraceTable::ReadCsv(a.golden);
    const DiffReport r = DiffTraces(actual, golden, ParseTolerances(a.tolerances), a.default_abs);
    std::printf("%s\n", r.summary.c_str());
    for (const auto& n : r.notes) std::printf("  %s\n", n.c_str());
    return r.equal ? 0 : kExitFailed;
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

int CmdPlot(const PlotArgs& a) {
  try {
    const TraceToRead trace = LocateTrace(a.run, "plot");
    const std::string out =
        a.out.empty() ? (fs::path(trace.path).parent_path() / "figures").string() : a.out;
    for (const auto& f : Figures(trace, out, trace.what, a.degrees))
      std::printf("wrote %s\n", f.c_str());
    return 0;
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

int CmdRender(const RenderArgs& a) {
  try {
    const TraceToRead t = LocateTrace(a.run, "render");
    RenderArgs r = a;
    r.trace = t.path;
    r.trace_partial = t.partial;
    return RenderRun(r);
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

std::string VersionText() {
  return std::string("inhand ") + INHAND_VERSION + " (git " + GitRevision() + ")\nMuJoCo " +
         mj_versionString() + ", Eigen " + EigenVersion() + ", built with " + CompilerName();
}

std::string QuoteCommandLine(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i) out += ' ';
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_-+=./,:@%^") == std::string::npos;
    if (plain) {
      out += arg;
      continue;
    }
    out += '\'';
    for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

}  // namespace inhand::app
