// `inhand view SCENARIO | RUN_DIR`: a GLFW window on the live simulation (the full controller
// stack, stepped in the window's loop) or on a finished run's trace (scrubbed with a time
// slider), drawn through the same SceneRenderer and overlays as the videos, with live plots of
// the contact forces (true and desired) and the rotation error. Scriptable for tests:
// --script "step 400; shot a.png; key f; slider 0.5; shot b.png; quit".
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace inhand::app {

struct ViewArgs {
  std::string target;  // a scenario file, or a finished run's folder
  std::vector<std::string> sets;
  std::string script;  // commands separated by ';' (see --help of `inhand view`)
  std::string camera;  // start camera (default: the scenario's)
  int width = 1280, height = 800;
};

// the key help text the window shows (F1 / h) and `inhand view --help` prints
const char* ViewKeyHelp();

// returns the exit code: 0, 1 (no window could be opened, a script screenshot failed), 2
int CmdView(const ViewArgs& args);

// the `view` subcommand on a CLI11 app
class ViewCommand {
 public:
  explicit ViewCommand(CLI::App& cli);
  bool Selected() const { return sub_->parsed(); }
  int Run() const { return CmdView(args_); }

 private:
  CLI::App* sub_ = nullptr;
  ViewArgs args_;
};

}  // namespace inhand::app
