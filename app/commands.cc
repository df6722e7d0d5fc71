#include "app/commands.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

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
  std::fprintf(stderr, "inhand: %s\n", what.c_str());
  return kExitBadInput;
}

std::vector<std::string> Figures(const std::string& trace, const std::string& out_dir,
                                 const std::string& name) {
  FigureOptions o;
  o.title_suffix = name;
  return WritePaperFigures(TraceTable::ReadCsv(trace), out_dir, o);
}

std::string TraceOf(const std::string& run_or_trace) {
  return fs::is_directory(run_or_trace) ? (fs::path(run_or_trace) / "trace.csv").string()
                                        : run_or_trace;
}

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
  if (!a.no_video) o.make_video = MakeVideoSink;
  o.make_figures = [&s](const std::string& trace, const std::string& dir) {
    return Figures(trace, dir, s.name);
  };
  RunResult r;
  try {
    r = Run(s, o);
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
  if (!r.ok) {
    std::fprintf(stderr, "inhand: run failed: %s\n  partial trace and manifest kept in %s\n",
                 r.error.c_str(), r.out_dir.c_str());
    return kExitFailed;
  }
  if (!a.quiet) {
    std::printf("%s: %.2f s simulated in %.2f s wall (%.1fx real time), %zu steps\n",
                s.name.c_str(), r.simulated_seconds, r.wall_seconds,
                r.simulated_seconds / std::max(r.wall_seconds, 1e-9), r.steps);
    for (const auto& [k, v] : r.metrics) std::printf("  %-48s %.6g\n", k.c_str(), v);
    if (!r.state_sequence.empty()) std::printf("  state sequence: %s\n", r.state_sequence.c_str());
    std::printf("outputs in %s\n", r.out_dir.c_str());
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
    const std::string xml = sim::BuildSceneXml(s);
    sim::CompileXml(xml);  // never export a scene MuJoCo would reject
    const fs::path tmp = a.out + ".tmp";
    {
      std::ofstream out(tmp);
      if (!out) return BadInput("cannot write " + a.out);
      out << xml;
    }
    fs::rename(tmp, a.out);
    std::printf("wrote %s\n", a.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

int CmdDiff(const DiffArgs& a) {
  try {
    const TraceTable actual = TraceTable::ReadCsv(TraceOf(a.trace));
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
    const std::string trace = TraceOf(a.run);
    const std::string out =
        a.out.empty() ? (fs::path(trace).parent_path() / "figures").string() : a.out;
    for (const auto& f : Figures(trace, out, "")) std::printf("wrote %s\n", f.c_str());
    return 0;
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

int CmdRender(const RenderArgs& a) {
  try {
    return RenderRun(a);
  } catch (const std::exception& e) {
    return BadInput(e.what());
  }
}

}  // namespace inhand::app
