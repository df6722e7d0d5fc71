// inhand: the workbench's command line. Subcommands: run, validate, export-scene, diff, plot,
// render. Exit codes: 0 success, 1 a failed run or a trace mismatch, 2 bad input, 128+N a run
// stopped by signal N. A new subcommand is one block below: declare it on `cli`, then `add` it
// with the function that runs it.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.h"
#include "app/log.h"
#include "app/sweep.h"
#include "app/view.h"

int main(int argc, char** argv) {
  namespace app = inhand::app;
  CLI::App cli{"inhand: in-hand manipulation of unknown objects, simulated in MuJoCo 2.2"};
  cli.name("inhand");
  cli.require_subcommand(1);
  cli.set_version_flag("--version", app::VersionText());
  std::string log_level = "info";
  cli.add_option("--log-level", log_level, "least severe messages shown on stderr")
      ->check(CLI::IsMember(app::LogLevelNames()))
      ->capture_default_str();
  const std::string command_line = app::QuoteCommandLine(argc, argv);

  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  auto add = [&](CLI::App* sub, std::function<int()> fn) { commands.emplace_back(sub, fn); };

  auto* run = cli.add_subcommand("run", "run a scenario: trace, metrics, video, figures");
  app::RunArgs run_args;
  run->add_option("scenario", run_args.scenario, "scenario YAML file")->required();
  run->add_option("--out,-o", run_args.out, "output folder (default runs/<scenario name>)");
  run->add_option("--set", run_args.sets, "override a scenario value: key.path=value")->take_all();
  run->add_flag("--quiet,-q", run_args.quiet, "no progress bar, no summary");
  run->add_flag("--no-video", run_args.no_video, "skip the video even if the scenario asks");
  run->add_flag("--force,-f", run_args.force,
                "replace the outputs of a previous run in the output folder (default: refuse)");
  add(run, [&] {
    run_args.command_line = command_line;
    return app::CmdRun(run_args);
  });

  auto* validate = cli.add_subcommand("validate", "check a scenario file and exit");
  app::RunArgs val_args;
  validate->add_option("scenario", val_args.scenario, "scenario YAML file")->required();
  validate->add_option("--set", val_args.sets, "override: key.path=value")->take_all();
  add(validate, [&] { return app::CmdValidate(val_args); });

  auto* exp = cli.add_subcommand("export-scene",
                                 "write the composed MJCF of a scenario, with its initial "
                                 "posture as keyframe \"initial\"");
  app::RunArgs exp_args;
  exp->add_option("scenario", exp_args.scenario, "scenario YAML file")->required();
  exp->add_option("-o,--out", exp_args.out, "output .xml file")->required();
  exp->add_option("--set", exp_args.sets, "override: key.path=value")->take_all();
  add(exp, [&] { return app::CmdExportScene(exp_args); });

  auto* diff = cli.add_subcommand(
      "diff", "compare a trace with a golden trace, row by row at the golden's times");
  app::DiffArgs diff_args;
  diff->add_option("trace", diff_args.trace, "a run folder or a trace.csv")->required();
  diff->add_option("golden", diff_args.golden, "the golden trace.csv")->required();
  diff->add_option("--tol", diff_args.tolerances,
                   "per-column absolute tolerances: column=abs,prefix*=abs,... (the last "
                   "matching entry wins)");
  diff->add_option("--default-tol", diff_args.default_abs,
                   "absolute tolerance of every column no --tol entry names (1e-9: equal up "
                   "to round-off)")
      ->capture_default_str();
  add(diff, [&] { return app::CmdDiff(diff_args); });

  auto* plot = cli.add_subcommand("plot", "draw the paper's figures from a run's trace");
  app::PlotArgs plot_args;
  plot->add_option("run", plot_args.run, "a run folder or a trace.csv")->required();
  plot->add_option("-o,--out", plot_args.out, "figure folder (default RUN/figures)");
  plot->add_flag("--degrees", plot_args.degrees,
                 "Fig. 8a in degrees (default: rad, the paper's unit)");
  add(plot, [&] { return app::CmdPlot(plot_args); });

  auto* render = cli.add_subcommand("render", "re-render a run from its trace");
  app::RenderArgs render_args;
  render->add_option("run", render_args.run, "a run folder")->required();
  render->add_option("--camera", render_args.camera, "camera name (default: the scenario's)");
  render->add_option("--width", render_args.width, "frame width (even)");
  render->add_option("--height", render_args.height, "frame height (even)");
  render->add_option("--fps", render_args.fps, "frames per second");
  render->add_option("-o,--out", render_args.out, "video file (default RUN/video.<camera>.mp4)");
  render->add_flag("--frames", render_args.frames_png, "also write PNG frames");
  add(render, [&] { return app::CmdRender(render_args); });

  const inhand::app::SweepCommand sweep(cli);
  const inhand::app::ViewCommand view(cli);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  app::SetLogLevel(log_level);
  for (const auto& [sub, fn] : commands)
    if (*sub) return fn();
  if (sweep.Selected()) return sweep.Run();
  if (view.Selected()) return view.Run();
  return 2;
}
