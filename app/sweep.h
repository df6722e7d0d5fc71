// `inhand sweep`: a scenario run over the cartesian product of overrides x seeds, one run folder
// per case. The cases run in a local pool of `inhand run` child processes (resumable: a case
// whose manifest says "complete" is skipped), or are written out for an existing engine (a Slurm
// job array, a GNU parallel job list) and collected afterwards. Either way the sweep folder
// ends with summary.csv, summary.md and a self-contained report.html (app/report.h).
//
// A sweep file (scenarios/sweeps/*.yaml):
//   scenario: ../paper/fig8_sphere_rotate_x.yaml   # relative to the sweep file
//   name: local_object_matrix                      # default: the file's stem
//   set: {outputs.video: false}                    # overrides for every case
//   seeds: 1-3                                     # or [1, 2, 3]; a `seed` axis of every grid
//   grid: {object.mass: [0.02, 0.05]}              # one product, or `grids:` a list of them
//   metrics: [orientation.rms_error_rad]           # headline columns of summary.md
//   rms_metric: orientation.rms_error_rad          # aggregated as mean/worst per grid value
// A grid axis is `key.path: [values]`, or a linked axis `name: {key.path: [values], ...}` whose
// keys take their i-th values together (e.g. the object's and the pads' friction); a linked
// axis may name its values (`label: [+x, -x]`), else the first key's values name them.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace inhand::app {

// one case: its folder name, its value on each axis (axis name -> label) and its --set list
struct SweepCase {
  std::string name;
  std::vector<std::pair<std::string, std::string>> axes;
  std::vector<std::string> sets;  // key.path=value, the sweep's common sets first
};

struct SweepPlan {
  std::string name;
  std::string scenario;           // absolute path
  std::vector<std::string> axes;  // every axis name, in first-seen order
  std::vector<SweepCase> cases;
  std::vector<std::string> metrics;  // headline metric keys
  std::string rms_metric;
};

struct SweepArgs {
  std::string input;  // a sweep file, or a scenario with --grid / --seeds
  std::vector<std::string> grids, sets;
  std::string seeds;
  std::string out;
  int jobs = 0;         // 0: the core count
  std::string emit;     // "", "slurm" or "parallel"
  std::string collect;  // a sweep folder to summarise
  bool quiet = false;
};

// expands a sweep file or a scenario plus command-line grids; throws std::runtime_error with
// "file:line: key: what" for bad input
SweepPlan PlanSweep(const SweepArgs& a);

// the sweep folder's plan file (sweep.json), written before any case runs and read by --collect
void WritePlan(const SweepPlan& plan, const std::string& dir);
SweepPlan ReadPlan(const std::string& dir);

int CmdSweep(const SweepArgs& a);

// registers the `sweep` subcommand; main() calls Run() when it was chosen
class SweepCommand {
 public:
  explicit SweepCommand(CLI::App& cli);
  bool Selected() const;
  int Run() const { return CmdSweep(args_); }

 private:
  CLI::App* sub_ = nullptr;
  SweepArgs args_;
};

}  // namespace inhand::app
