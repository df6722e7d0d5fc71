#include "app/sweep.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/report.h"
#include "app/workbench.h"
#include "core/scenario/document.h"
#include "core/scenario/scenario.h"

extern char** environ;

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

// ---- the sweep's grids -----------------------------------------------------------------------

// one axis: `keys` take their i-th value together; labels[i] names the i-th point
struct Axis {
  std::string name;
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> values;  // values[i][k]: YAML text for keys[k]
  std::vector<std::string> labels;
};
using Grid = std::vector<Axis>;

[[noreturn]] void FailAt(const std::string& file, const YAML::Node& node, const std::string& key,
                         const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(node.Mark().line + 1) + ": " + key + ": " +
                           what);
}

// a plain value (text or a number) of a sweep file, located when it is a list or a mapping
std::string Text(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) FailAt(file, node, key, "must be a plain value, not a list or mapping");
  return node.Scalar();
}

// a node as flow-style YAML text, as `--set key=value` reads it back
std::string FlowText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << node;
  return e.c_str();
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// splits at commas outside brackets and braces
std::vector<std::string> SplitTopLevel(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(Trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(Trim(cur));
  return out;
}

// "1-5", "1,3,7", "1-3,10"
std::vector<std::string> ParseSeeds(const std::string& text, const std::string& where) {
  std::vector<std::string> seeds;
  for (const std::string& part : SplitTopLevel(text)) {
    const size_t dash = part.find('-', 1);
    try {
      size_t used = 0;
      if (dash == std::string::npos) {
        const long v = std::stol(part, &used);
        if (used != part.size() || v < 0) throw std::invalid_argument(part);
        seeds.push_back(std::to_string(v));
        continue;
      }
      const std::string lo_s = Trim(part.substr(0, dash)), hi_s = Trim(part.substr(dash + 1));
      const long lo = std::stol(lo_s, &used);
      if (used != lo_s.size()) throw std::invalid_argument(part);
      const long hi = std::stol(hi_s, &used);
      if (used != hi_s.size() || lo < 0 || hi < lo || hi - lo > 100000)
        throw std::invalid_argument(part);
      for (long v = lo; v <= hi; ++v) seeds.push_back(std::to_string(v));
    } catch (const std::exception&) {
      throw std::runtime_error(where + ": expected seeds like 1-5 or 1,3,7, got '" + text + "'");
    }
  }
  return seeds;
}

Axis SeedAxis(const std::vector<std::string>& seeds) {
  Axis a{"seed", {"seed"}, {}, {}};
  for (const auto& s : seeds) {
    a.values.push_back({s});
    a.labels.push_back(s);
  }
  return a;
}

// `--grid key.path=v1,v2,...`
Axis ParseGridOption(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::runtime_error("--grid expects key.path=v1,v2,..., got '" + text + "'");
  Axis a;
  a.name = Trim(text.substr(0, eq));
  a.keys = {a.name};
  for (const std::string& v : SplitTopLevel(text.substr(eq + 1))) {
    if (v.empty()) throw std::runtime_error("--grid " + text + ": empty value");
    a.values.push_back({v});
    a.labels.push_back(v);
  }
  return a;
}

// one grid of a sweep file: `key.path: [values]` or `name: {key.path: [values], ...}`
Grid ParseGrid(const YAML::Node& node, const std::string& file, const std::string& where) {
  if (!node.IsMap()) FailAt(file, node, where, "must be a mapping of key.path: [values]");
  Grid grid;
  for (const auto& kv : node) {
    const std::string name = Text(file, kv.first, where);
    const std::string path = where + "." + name;
    Axis a;
    a.name = name;
    auto add_key = [&](const std::string& key, const YAML::Node& list, const std::string& p) {
      if (!list.IsSequence() || list.size() == 0)
        FailAt(file, list, p, "must be a non-empty list of values");
      if (!a.keys.empty() && list.size() != a.values.size())
        FailAt(file, list, p,
               "has " + std::to_string(list.size()) + " values, the axis' other keys " +
                   std::to_string(a.values.size()));
      if (a.keys.empty()) a.values.resize(list.size());
      a.keys.push_back(key);
      for (size_t i = 0; i < list.size(); ++i) a.values[i].push_back(FlowText(list[i]));
    };
    std::optional<YAML::Node> labels;
    if (kv.second.IsMap()) {
      for (const auto& sub : kv.second) {
        const std::string key = Text(file, sub.first, path);
        if (key == "label")
          labels = sub.second;
        else
          add_key(key, sub.second, path + "." + key);
      }
      if (a.keys.empty()) FailAt(file, kv.second, path, "a linked axis needs at least one key");
    } else {
      add_key(name, kv.second, path);
    }
    if (labels) {  // names for the values, e.g. +x for [1, 0, 0]
      if (!labels->IsSequence() || labels->size() != a.values.size())
        FailAt(file, *labels, path + ".label",
               "must be a list of " + std::to_string(a.values.size()) + " names");
      for (const auto& l : *labels) a.labels.push_back(Text(file, l, path + ".label"));
    } else {
      for (const auto& v : a.values) a.labels.push_back(v.front());
    }
    grid.push_back(std::move(a));
  }
  return grid;
}

// the sets of a sweep file: a mapping key.path: value, or a list of "key.path=value"
std::vector<std::string> ParseSets(const YAML::Node& node, const std::string& file) {
  std::vector<std::string> sets;
  if (node.IsMap()) {
    for (const auto& kv : node)
      sets.push_back(Text(file, kv.first, "set") + "=" + FlowText(kv.second));
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      const std::string s = Text(file, item, "set");
      if (s.find('=') == std::string::npos || s.front() == '=')
        FailAt(file, item, "set", "expected key.path=value, got '" + s + "'");
      sets.push_back(s);
    }
  } else {
    FailAt(file, node, "set", "must be a mapping key.path: value or a list of key.path=value");
  }
  return sets;
}

// a sweep file's text: a regular file of at most a scenario file's size
std::string ReadSweepText(const std::string& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(file + ": not a regular file");
  if (fs::file_size(file, ec) > scenario::DocumentLimits::kMaxBytes)
    throw std::runtime_error(file + ": larger than " +
                             std::to_string(scenario::DocumentLimits::kMaxBytes >> 20) +
                             " MiB (the limit for a sweep file)");
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw std::runtime_error(file + ": cannot read");
  return ss.str();
}

// a sweep file is YAML with a top-level `scenario:` key (no scenario has one); anything else is
// taken for a scenario
bool IsSweepFile(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["scenario"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

// ---- case names --------------------------------------------------------------------------------

// [A-Za-z0-9.+-] kept, runs of anything else become one '_'
std::string SafeName(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
    if (keep)
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && (out.back() == '_' || out.back() == '.')) out.pop_back();
  return out.empty() ? "x" : out;
}

// an axis' short name: its last key segment, unless another axis ends the same way
std::map<std::string, std::string> ShortNames(const std::vector<std::string>& axes) {
  auto last = [](const std::string& a) {
    const size_t dot = a.rfind('.');
    return dot == std::string::npos ? a : a.substr(dot + 1);
  };
  std::map<std::string, int> count;
  for (const auto& a : axes) ++count[last(a)];
  std::map<std::string, std::string> out;
  for (const auto& a : axes) out[a] = SafeName(count[last(a)] > 1 ? a : last(a));
  return out;
}

void Expand(const Grid& grid, const std::vector<std::string>& common, SweepPlan* plan) {
  std::vector<size_t> idx(grid.size(), 0);
  while (true) {
    SweepCase c;
    c.sets = common;
    for (size_t a = 0; a < grid.size(); ++a) {
      const Axis& axis = grid[a];
      c.axes.emplace_back(axis.name, axis.labels[idx[a]]);
      for (size_t k = 0; k < axis.keys.size(); ++k)
        c.sets.push_back(axis.keys[k] + "=" + axis.values[idx[a]][k]);
    }
    plan->cases.push_back(std::move(c));
    size_t a = grid.size();
    while (a > 0 && ++idx[a - 1] == grid[a - 1].labels.size()) idx[--a] = 0;
    if (a == 0) break;
  }
}

void NameCases(SweepPlan* plan) {
  const auto shorts = ShortNames(plan->axes);
  std::map<std::string, int> used;
  for (SweepCase& c : plan->cases) {
    std::string name;
    for (const auto& [axis, label] : c.axes)
      name += (name.empty() ? "" : "_") + shorts.at(axis) + "-" + SafeName(label);
    if (name.empty()) name = "base";
    const int n = ++used[name];
    c.name = n == 1 ? name : name + "-" + std::to_string(n);
  }
}

const std::vector<std::string> kDefaultMetrics = {"orientation.rms_error_rad",
                                                  "orientation.final_error_rad",
                                                  "position.rms_drift_m",
                                                  "max_displacement_after_release_m",
                                                  "fingers.worst.grip_force_rms_error_rel",
                                                  "rotation.cumulative_x_rad",
                                                  "regrasp.state_sequence"};

// every case must load before anything runs: a bad override stops the sweep with exit 2
void ValidateCases(const SweepPlan& plan) {
  for (const SweepCase& c : plan.cases) {
    std::vector<scenario::Override> overrides;
    try {
      for (const auto& s : c.sets) overrides.push_back(scenario::ParseOverride(s));
      MakeController(scenario::LoadScenario(plan.scenario, overrides));
    } catch (const std::exception& e) {
      throw std::runtime_error("case " + c.name + ": " + e.what());
    }
  }
}

// ---- running ---------------------------------------------------------------------------------

// a word for sh: as it is when it holds nothing the shell would read, else single-quoted
std::string ShellQuote(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./=:,+-@%", c);
  });
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string SelfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  return p.string();
}

fs::path CaseDir(const fs::path& dir, const SweepCase& c) { return dir / "cases" / c.name; }
fs::path LogFile(const fs::path& dir, const SweepCase& c) {
  return dir / "logs" / (c.name + ".log");
}

// `inhand run` arguments of one case (after the program)
std::vector<std::string> RunArgv(const SweepPlan& plan, const fs::path& dir, const SweepCase& c) {
  std::vector<std::string> argv = {"run", plan.scenario, "--out", CaseDir(dir, c).string(),
                                   "--quiet"};
  for (const auto& s : c.sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return argv;
}

volatile sig_atomic_t g_signal = 0;
volatile sig_atomic_t g_signal_count = 0;
void OnSignal(int sig) {
  if (g_signal == 0) g_signal = sig;
  g_signal_count = g_signal_count + 1;
}

std::string Clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  return buf;
}

// the pool's progress line: a bar on a terminal, one line per finished case otherwise
class PoolProgress {
 public:
  PoolProgress(bool quiet, size_t total, size_t skipped)
      : quiet_(quiet), tty_(isatty(2)), total_(total), done_(skipped), skipped_(skipped) {}
  void Finished(const std::string& name, const std::string& status, double seconds) {
    ++done_;
    if (status != "complete") ++failed_;
    if (quiet_) return;
    if (tty_) {
      std::fprintf(stderr, "\r\033[K");
    }
    if (!tty_ || status != "complete")
      std::fprintf(stderr, "[%zu/%zu] %s: %s (%.1f s)\n", done_, total_, name.c_str(),
                   status.c_str(), seconds);
    Draw(0, true);
  }
  void Draw(size_t running, bool force = false) {
    if (quiet_ || !tty_) return;
    const double elapsed = Elapsed();
    if (!force && elapsed - last_draw_ < 0.5) return;
    last_draw_ = elapsed;
    const size_t ran = done_ - skipped_, left = total_ - done_;
    const std::string eta = ran == 0 ? "?" : Clock(elapsed / ran * left);
    const int bar = total_ ? static_cast<int>(30 * done_ / total_) : 30;
    std::fprintf(stderr, "\r\033[K[%-30s] %zu/%zu cases, %zu running, %zu failed  %s  ETA %s",
                 std::string(bar, '#').c_str(), done_, total_, running, failed_,
                 Clock(elapsed).c_str(), eta.c_str());
  }
  void End() {
    if (!quiet_ && tty_) std::fprintf(stderr, "\n");
  }
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool quiet_, tty_;
  size_t total_, done_, skipped_, failed_ = 0;
  double last_draw_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

pid_t Spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  // own process group: a terminal's Ctrl-C reaches the pool only, which forwards it once
  posix_spawnattr_setpgroup(&at, 0);
  sigset_t def, none;
  sigemptyset(&def);
  sigaddset(&def, SIGINT);
  sigaddset(&def, SIGTERM);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&at, &def);
  posix_spawnattr_setsigmask(&at, &none);
  posix_spawnattr_setflags(&at,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, exe.c_str(), &fa, &at, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  if (err != 0) throw std::runtime_error("cannot start " + exe + ": " + std::strerror(err));
  return pid;
}

// runs every case that is not complete; returns the signal that stopped the pool (0: none)
int RunPool(const SweepPlan& plan, const fs::path& dir, int jobs, bool quiet) {
  std::vector<size_t> todo;
  for (size_t i = 0; i < plan.cases.size(); ++i)
    if (!CaseComplete(CaseDir(dir, plan.cases[i]).string())) todo.push_back(i);
  const size_t skipped = plan.cases.size() - todo.size();
  if (!quiet)
    std::fprintf(stderr, "sweep %s: %zu cases, %zu already complete, %zu to run with %d workers\n",
                 plan.name.c_str(), plan.cases.size(), skipped, todo.size(), jobs);
  fs::create_directories(dir / "cases");
  fs::create_directories(dir / "logs");
  const std::string exe = SelfExe();

  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a signal cuts the wait short
  struct sigaction old_int {
  }, old_term{};
  g_signal = 0;
  g_signal_count = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  struct Worker {
    size_t index;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Worker> running;
  PoolProgress progress(quiet, plan.cases.size(), skipped);
  size_t next = 0;
  int forwarded = 0;
  while ((next < todo.size() && g_signal == 0) || !running.empty()) {
    while (g_signal == 0 && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const SweepCase& c = plan.cases[todo[next++]];
      const fs::path case_dir = CaseDir(dir, c);
      fs::remove_all(case_dir);  // what an unfinished run left; its log says why
      running[Spawn(exe, RunArgv(plan, dir, c), LogFile(dir, c))] = {
          todo[next - 1], std::chrono::steady_clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Worker w = running[pid];
      running.erase(pid);
      const SweepCase& c = plan.cases[w.index];
      const std::string st = ReadCaseResult(CaseDir(dir, c).string()).status;
      progress.Finished(
          c.name, st,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - w.start).count());
      continue;
    }
    // forward the first signal once; a second one kills what is left
    if (g_signal != 0 && forwarded < g_signal_count) {
      const int sig = forwarded == 0 ? g_signal : SIGKILL;
      for (const auto& [p, w] : running) kill(p, sig);
      if (forwarded == 0 && !quiet)
        std::fprintf(stderr, "\nsweep: stopping %zu running cases (again to kill them)\n",
                     running.size());
      forwarded = g_signal_count;
    }
    progress.Draw(running.size());
    usleep(50000);
  }
  progress.End();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return g_signal;
}

// ---- emitting for other engines ------------------------------------------------------------

// one shell command per case: skip a complete case, else clear its folder and run it;
// `program` is the shell word that names inhand
std::string JobLine(const SweepPlan& plan, const fs::path& dir, const SweepCase& c,
                    const std::string& program) {
  const fs::path case_dir = CaseDir(dir, c);
  std::string run = program;
  for (const auto& a : RunArgv(plan, dir, c)) run += " " + ShellQuote(a);
  return "grep -qs '\"status\": \"complete\"' " +
         ShellQuote((case_dir / "manifest.json").string()) + " || { rm -rf " +
         ShellQuote(case_dir.string()) + "; " + run + " > " + ShellQuote(LogFile(dir, c).string()) +
         " 2>&1; }";
}

std::string EmitParallel(const SweepPlan& plan, const fs::path& dir) {
  const std::string exe = SelfExe();
  std::string text;
  for (const SweepCase& c : plan.cases) text += JobLine(plan, dir, c, ShellQuote(exe)) + "\n";
  const fs::path path = dir / "jobs.txt";
  WriteFileAtomically(path.string(), text);
  return path.string();
}

std::string EmitSlurm(const SweepPlan& plan, const fs::path& dir, int max_running) {
  const std::string exe = SelfExe();
  const size_t n = plan.cases.size();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# " << plan.name << ": " << n << " cases of " << plan.scenario << ", one `inhand run` per\n"
    << "# array task (written by inhand sweep --emit slurm). The sweep folder must be on a file\n"
    << "# system every node sees. Submit, then summarise when the array is done:\n"
    << "#   sbatch " << (dir / "sweep.sbatch").string() << "\n"
    << "#   inhand sweep --collect " << dir.string() << "\n"
    << "# A task whose case is already complete exits at once, so resubmitting resumes.\n"
    << "#SBATCH --job-name=inhand-" << SafeName(plan.name) << "\n"
    << "#SBATCH --array=0-" << n - 1 << "%" << max_running << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (dir / "logs" / "slurm-%A_%a.out").string() << "\n"
    << "set -euo pipefail\n"
    << "# INHAND_BIN: where inhand is on the nodes, if not where the sweep was written\n"
    << "inhand=\"${INHAND_BIN:-" << exe << "}\"\n"
    << "i=\"${SLURM_ARRAY_TASK_ID:?run this script with sbatch (it is a job array)}\"\n"
    << "case \"$i\" in\n";
  for (size_t i = 0; i < n; ++i) {
    s << "  " << i << ") " << JobLine(plan, dir, plan.cases[i], "\"$inhand\"") << " ;;\n";
  }
  s << "  *) echo \"no case $i in this sweep\" >&2; exit 2 ;;\n"
    << "esac\n";
  const fs::path path = dir / "sweep.sbatch";
  WriteFileAtomically(path.string(), s.str());
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  return path.string();
}

}  // namespace

// ---- the plan --------------------------------------------------------------------------------

SweepPlan PlanSweep(const SweepArgs& a) {
  SweepPlan plan;
  std::vector<Grid> grids;
  std::vector<std::string> common, seeds;
  if (IsSweepFile(a.input)) {
    const std::string& file = a.input;
    // checked as a scenario file is: one document, no duplicate keys, bounded
    const YAML::Node root = scenario::ParseDocument(ReadSweepText(file), file, true);
    static const std::set<std::string> kKeys = {"scenario", "name",    "description",
                                                "set",      "seeds",   "grid",
                                                "grids",    "metrics", "rms_metric"};
    for (const auto& kv : root)
      if (!kKeys.count(Text(file, kv.first, "")))
        FailAt(file, kv.first, kv.first.Scalar(), "unknown key");
    const fs::path base = fs::path(file).parent_path();
    plan.scenario =
        fs::weakly_canonical(fs::absolute(base / Text(file, root["scenario"], "scenario")));
    if (!fs::is_regular_file(plan.scenario))
      FailAt(file, root["scenario"], "scenario", "no such file: " + plan.scenario);
    // the sweep's folder is runs/sweeps/<name>: a name must not leave it
    plan.name = root["name"] ? Text(file, root["name"], "name") : fs::path(file).stem().string();
    if (root["name"] && !scenario::IsSafeName(plan.name))
      FailAt(file, root["name"], "name", scenario::SafeNameRule() + ", got '" + plan.name + "'");
    if (root["set"]) common = ParseSets(root["set"], file);
    if (const YAML::Node n = root["seeds"]) {
      if (n.IsSequence()) {
        std::string text;
        for (const auto& v : n) text += (text.empty() ? "" : ",") + Text(file, v, "seeds");
        seeds = ParseSeeds(text, file + ":" + std::to_string(n.Mark().line + 1) + ": seeds");
      } else {
        seeds = ParseSeeds(Text(file, n, "seeds"),
                           file + ":" + std::to_string(n.Mark().line + 1) + ": seeds");
      }
    }
    if (root["grid"] && root["grids"])
      FailAt(file, root["grids"], "grids", "give either grid or grids, not both");
    if (root["grid"]) grids.push_back(ParseGrid(root["grid"], file, "grid"));
    if (const YAML::Node g = root["grids"]) {
      if (!g.IsSequence() || g.size() == 0) FailAt(file, g, "grids", "must be a list of grids");
      for (size_t i = 0; i < g.size(); ++i)
        grids.push_back(ParseGrid(g[i], file, "grids[" + std::to_string(i) + "]"));
    }
    if (const YAML::Node m = root["metrics"]) {
      if (!m.IsSequence()) FailAt(file, m, "metrics", "must be a list of metric keys");
      for (const auto& k : m) plan.metrics.push_back(Text(file, k, "metrics"));
    }
    if (root["rms_metric"]) plan.rms_metric = Text(file, root["rms_metric"], "rms_metric");
  } else {
    if (!fs::is_regular_file(a.input)) throw std::runtime_error(a.input + ": no such file");
    if (a.grids.empty() && a.seeds.empty())
      throw std::runtime_error(a.input +
                               ": not a sweep file (no top-level scenario: key); "
                               "to sweep a scenario give --grid key=v1,v2 or --seeds");
    plan.scenario = fs::weakly_canonical(fs::absolute(a.input));
    plan.name = fs::path(a.input).stem().string() + "_sweep";
  }
  // the command line adds sets and axes to every grid, and replaces the seeds
  common.insert(common.end(), a.sets.begin(), a.sets.end());
  for (const auto& s : a.sets)
    if (s.find('=') == std::string::npos || s.front() == '=')
      throw std::runtime_error("--set expects key.path=value, got '" + s + "'");
  if (!a.seeds.empty()) seeds = ParseSeeds(a.seeds, "--seeds");
  if (grids.empty()) grids.emplace_back();
  for (const auto& g : a.grids) {
    const Axis axis = ParseGridOption(g);
    for (Grid& grid : grids) grid.push_back(axis);
  }
  for (Grid& grid : grids) {
    const bool has_seed = std::any_of(grid.begin(), grid.end(), [](const Axis& x) {
      return std::find(x.keys.begin(), x.keys.end(), "seed") != x.keys.end();
    });
    if (!seeds.empty() && !has_seed) grid.push_back(SeedAxis(seeds));
    for (const Axis& axis : grid)
      if (std::find(plan.axes.begin(), plan.axes.end(), axis.name) == plan.axes.end())
        plan.axes.push_back(axis.name);
    Expand(grid, common, &plan);
  }
  NameCases(&plan);
  if (plan.metrics.empty()) plan.metrics = kDefaultMetrics;
  if (plan.rms_metric.empty()) plan.rms_metric = "orientation.rms_error_rad";
  return plan;
}

void WritePlan(const SweepPlan& plan, const std::string& dir) {
  nlohmann::ordered_json j;
  j["name"] = plan.name;
  j["scenario"] = plan.scenario;
  j["axes"] = plan.axes;
  j["metrics"] = plan.metrics;
  j["rms_metric"] = plan.rms_metric;
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const SweepCase& c : plan.cases) {
    nlohmann::ordered_json cj;
    cj["name"] = c.name;
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (const auto& [axis, label] : c.axes) axes.push_back({axis, label});
    cj["axes"] = axes;
    cj["sets"] = c.sets;
    cases.push_back(cj);
  }
  j["cases"] = cases;
  fs::create_directories(dir);
  WriteFileAtomically((fs::path(dir) / "sweep.json").string(), j.dump(2) + "\n");
}

SweepPlan ReadPlan(const std::string& dir) {
  const fs::path path = fs::path(dir) / "sweep.json";
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path.string() +
                             ": no sweep plan here (written by inhand sweep before any case runs)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    SweepPlan plan;
    plan.name = j.at("name");
    plan.scenario = j.at("scenario");
    plan.axes = j.at("axes").get<std::vector<std::string>>();
    plan.metrics = j.at("metrics").get<std::vector<std::string>>();
    plan.rms_metric = j.at("rms_metric");
    for (const auto& cj : j.at("cases")) {
      SweepCase c;
      c.name = cj.at("name");
      for (const auto& ax : cj.at("axes")) c.axes.emplace_back(ax.at(0), ax.at(1));
      c.sets = cj.at("sets").get<std::vector<std::string>>();
      plan.cases.push_back(std::move(c));
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

int CmdSweep(const SweepArgs& a) {
  SweepPlan plan;
  fs::path dir;
  try {
    if (!a.collect.empty()) {
      if (!a.input.empty()) throw std::runtime_error("--collect DIR takes no sweep file");
      dir = a.collect;
      plan = ReadPlan(a.collect);
    } else {
      if (a.input.empty()) throw std::runtime_error("sweep: give a sweep file, or --collect DIR");
      if (!a.emit.empty() && a.emit != "slurm" && a.emit != "parallel")
        throw std::runtime_error("--emit: slurm or parallel, got '" + a.emit + "'");
      if (a.jobs < 0) throw std::runtime_error("-j: must be >= 1");
      plan = PlanSweep(a);
      ValidateCases(plan);
      dir = fs::absolute(a.out.empty() ? fs::path("runs") / "sweeps" / plan.name : fs::path(a.out));
      dir = dir.lexically_normal();
      WritePlan(plan, dir.string());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inhand: %s\n", e.what());
    return kExitBadInput;
  }

  if (a.emit == "parallel" || a.emit == "slurm") {
    fs::create_directories(dir / "cases");
    fs::create_directories(dir / "logs");
    const int k = a.jobs > 0 ? a.jobs : static_cast<int>(plan.cases.size());
    const std::string path = a.emit == "slurm" ? EmitSlurm(plan, dir, k) : EmitParallel(plan, dir);
    std::printf("wrote %s (%zu cases)\n", path.c_str(), plan.cases.size());
    if (a.emit == "slurm")
      std::printf("  submit: sbatch %s\n", path.c_str());
    else
      std::printf("  run:    parallel -j %d < %s\n",
                  a.jobs > 0 ? a.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                  path.c_str());
    std::printf("  then:   inhand sweep --collect %s\n", dir.c_str());
    return 0;
  }

  int signal = 0;
  if (a.collect.empty()) {
    const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
    try {
      signal = RunPool(plan, dir, jobs, a.quiet);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "inhand: %s\n", e.what());
      return kExitFailed;
    }
  }
  int unfinished = 0;
  try {
    unfinished = WriteSweepSummary(plan, dir.string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inhand: %s\n", e.what());
    return kExitFailed;
  }
  if (!a.quiet) {
    std::printf("%s: %zu cases, %d not complete\n", plan.name.c_str(), plan.cases.size(),
                unfinished);
    std::printf("  %s\n  %s\n  %s\n", (dir / "summary.md").c_str(), (dir / "summary.csv").c_str(),
                (dir / "report.html").c_str());
  }
  if (signal != 0) {
    std::fprintf(stderr, "inhand: sweep interrupted; run the same command again to resume\n");
    return 128 + signal;
  }
  return unfinished == 0 ? 0 : kExitFailed;
}

SweepCommand::SweepCommand(CLI::App& cli) {
  sub_ = cli.add_subcommand(
      "sweep", "run a scenario over a grid of overrides x seeds; summary, report, cluster jobs");
  sub_->add_option("sweep", args_.input,
                   "a sweep file (scenarios/sweeps/*.yaml), or a scenario with --grid/--seeds");
  sub_->add_option("--grid", args_.grids, "an axis: key.path=v1,v2,... (repeatable)")->take_all();
  sub_->add_option("--seeds", args_.seeds, "seeds: 1-5 or 1,3,7 (a `seed` axis)");
  sub_->add_option("--set", args_.sets, "override for every case: key.path=value")->take_all();
  sub_->add_option("--out,-o", args_.out, "sweep folder (default runs/sweeps/<name>)");
  sub_->add_option("-j,--jobs", args_.jobs,
                   "worker processes (default: the core count); with --emit slurm the array's %K");
  sub_->add_option("--emit", args_.emit,
                   "write jobs for an engine instead of running: slurm (job array script) or "
                   "parallel (GNU parallel job list)");
  sub_->add_option("--collect", args_.collect,
                   "summarise a sweep folder whose cases ran elsewhere");
  sub_->add_flag("--quiet,-q", args_.quiet, "no progress bar, no summary");
}

bool SweepCommand::Selected() const { return sub_->parsed(); }

}  // namespace inhand::app
