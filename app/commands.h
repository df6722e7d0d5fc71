// The subcommands of `inhand`, callable from tests. Each returns the process exit code and
// prints its own messages (errors on stderr through app/log.h, as "inhand: file:line: key:
// what"). Exit codes: 0 success, 1 a failed run (a full disk included) or a trace mismatch,
// 2 bad input or a run folder that may not be used, 128+N a run stopped by signal N (130
// SIGINT, 143 SIGTERM).
#pragma once

#include <string>
#include <vector>

namespace inhand::app {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  bool no_video = false;
  bool force = false;        // replace a folder that holds a previous run
  std::string command_line;  // as typed, for the manifest
};

// columns that no --tol pattern names must agree this closely (equal up to round-off)
inline constexpr double kDefaultDiffTolerance = 1e-9;

struct DiffArgs {
  std::string trace, golden, tolerances;
  double default_abs = kDefaultDiffTolerance;
};

struct PlotArgs {
  std::string run, out;
  bool degrees = false;  // Fig. 8a in degrees (default: radians, as the paper)
};

struct RenderArgs {
  std::string run, camera, out;
  std::string trace;           // the trace to replay; empty: RUN/trace.csv
  bool trace_partial = false;  // the run did not finish: its last row may be cut
  int width = 0, height = 0;
  double fps = 0;
  bool frames_png = false;
};

int CmdRun(const RunArgs& a);
int CmdValidate(const RunArgs& a);
int CmdExportScene(const RunArgs& a);
int CmdDiff(const DiffArgs& a);
int CmdPlot(const PlotArgs& a);
int CmdRender(const RenderArgs& a);

// "inhand 0.1.0 (git ...)" and the versions it was built with, for --version
std::string VersionText();
// argv as a shell would need it typed again
std::string QuoteCommandLine(int argc, const char* const* argv);

}  // namespace inhand::app
