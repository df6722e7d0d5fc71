// inhand: the workbench's command line. Subcommands: run, validate, export-scene, diff, plot,
// render. Exit codes: 0 success, 1 a failed run or a trace mismatch, 2 bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/sweep.h"
#include "app/view.h"

int main(int argc, char** argv) {
  CLI::App cli{"inhand: in-hand manipulation of unknown objects, simulated (MuJoCo " +
               std::string("2.2") + ")"};
  cli.require_subcommand(1);

  auto* run = cli.add_subcommand("run", "run a scenario: trace, metrics, video, figures");
  inhand::app::RunArgs run_args;
  run->add_option("scenario", run_args.scenario, "scenario YAML file")->required();
  run->add_option("--out,-o", run_args.out, "output folder (default runs/<scenario name>)");
  run->add_option("--set", run_args.sets, "override a scenario value: key.path=value")->take_all();
  run->add_flag("--quiet,-q", run_args.quiet, "no progress bar, no summary");
  run->add_flag("--no-video", run_args.no_video, "skip the video even if the scenario asks");

  auto* validate = cli.add_subcommand("validate", "check a scenario file and exit");
  inhand::app::RunArgs val_args;
  validate->add_option("scenario", val_args.scenario, "scenario YAML file")->required();
  validate->add_option("--set", val_args.sets, "override: key.path=value")->take_all();

  auto* exp = cli.add_subcommand("export-scene", "write the composed MJCF of a scenario");
  inhand::app::RunArgs exp_args;
  exp->add_option("scenario", exp_args.scenario, "scenario YAML file")->required();
  exp->add_option("-o,--out", exp_args.out, "output .xml file")->required();
  exp->add_option("--set", exp_args.sets, "override: key.path=value")->take_all();

  auto* diff = cli.add_subcommand("diff", "compare a trace with a golden trace");
  inhand::app::DiffArgs diff_args;
  diff->add_option("trace", diff_args.trace, "a run folder or a trace.csv")->required();
  diff->add_option("golden", diff_args.golden, "the golden trace.csv")->required();
  diff->add_option("--tol", diff_args.tolerances,
                   "per-column absolute tolerances: column=abs,prefix*=abs,...");
  diff->add_option("--default-tol", diff_args.default_abs, "tolerance for other columns");

  auto* plot = cli.add_subcommand("plot", "draw the paper's figures from a run's trace");
  inhand::app::PlotArgs plot_args;
  plot->add_option("run", plot_args.run, "a run folder or a trace.csv")->required();
  plot->add_option("-o,--out", plot_args.out, "figure folder (default RUN/figures)");

  auto* render = cli.add_subcommand("render", "re-render a finished run from its trace");
  inhand::app::RenderArgs render_args;
  render->add_option("run", render_args.run, "a finished run folder")->required();
  render->add_option("--camera", render_args.camera, "camera name (default: the scenario's)");
  render->add_option("--width", render_args.width, "frame width (even)");
  render->add_option("--height", render_args.height, "frame height (even)");
  render->add_option("--fps", render_args.fps, "frames per second");
  render->add_option("-o,--out", render_args.out, "video file (default RUN/video.<camera>.mp4)");
  render->add_flag("--frames", render_args.frames_png, "also write PNG frames");

  const inhand::app::SweepCommand sweep(cli);
  const inhand::app::ViewCommand view(cli);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  if (*run) return inhand::app::CmdRun(run_args);
  if (*validate) return inhand::app::CmdValidate(val_args);
  if (*exp) return inhand::app::CmdExportScene(exp_args);
  if (*diff) return inhand::app::CmdDiff(diff_args);
  if (*plot) return inhand::app::CmdPlot(plot_args);
  if (*render) return inhand::app::CmdRender(render_args);
  if (sweep.Selected()) return sweep.Run();
  if (view.Selected()) return view.Run();
  return 2;
}
