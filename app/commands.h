// The subcommands of `inhand`, callable from tests. Each returns the process exit code and
// prints its own messages (errors on stderr, as "inhand: file:line: key: what").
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
};

struct DiffArgs {
  std::string trace, golden, tolerances;
  double default_abs = 1e-9;
};

struct PlotArgs {
  std::string run, out;
};

struct RenderArgs {
  std::string run, camera, out;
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

}  // namespace inhand::app
