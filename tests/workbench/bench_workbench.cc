// Speed of the workbench against bare MuJoCo, measured in the same process and run.
//
// BM_Workbench/D runs the hold scenario for D simulated seconds through the whole run loop
// (sensing with noise, the controller, trace writing, metrics), then replays the very same
// physics as a bare mj_step loop on the exported scene: the joint targets the controller sent
// and the human's release, read back from the trace, so both loops step the same contacts.
// Counters: wall time per physics step of each, their ratio (target <= 1.5) and the real-time
// factor. BM_WorkbenchMemory reports peak RSS after a short and a long run (the trace is
// streamed, so it must not grow with the run's length).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>

#include "app/workbench.h"
#include "core/sim/scene_builder.h"
#include "core/sim/world.h"
#include "core/trace/trace_table.h"

namespace {

using Clock = std::chrono::steady_clock;

inhand::scenario::Scenario HoldScenario(double duration) {
  return inhand::scenario::LoadScenario(
      std::string(INHAND_SOURCE_DIR) + "/scenarios/paper/hold_sphere.yaml",
      {{"duration", std::to_string(duration)}, {"outputs.figures", "false"}});
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// the recorded controls of a run, replayed through mj_step alone; returns seconds per step
double BareReplay(const inhand::scenario::Scenario& s, const std::string& trace_path) {
  const inhand::TraceTable trace = inhand::TraceTable::ReadCsv(trace_path);
  inhand::sim::World world(s);  // same scene, same initial state
  const mjModel* m = world.model();
  mjData* d = mj_makeData(m);
  mj_copyData(d, m, world.data());
  std::array<int, inhand::kNumJoints> act;
  std::array<const std::vector<double>*, inhand::kNumJoints> q_des;
  for (int k = 0; k < inhand::kNumJoints; ++k) {
    const std::string name = inhand::sim::SceneNames::Joint(inhand::kAllFingers[k / 4], k % 4);
    act[k] = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    q_des[k] = &trace.Column(std::string("joint/") + name[0] + std::to_string(k % 4) + "/q_des");
  }
  const auto& holding = trace.Column("human/holding");
  const int weld = mj_name2id(m, mjOBJ_EQUALITY, inhand::sim::SceneNames::kHumanWeld);
  mjModel* mm = const_cast<mjModel*>(m);  // eq_active lives in the model in MuJoCo 2.2
  const int substeps = s.steps_per_control();
  long steps = 0;
  const auto t0 = Clock::now();
  for (size_t row = 0; row + 1 < trace.rows(); ++row) {
    for (int k = 0; k < inhand::kNumJoints; ++k) d->ctrl[act[k]] = (*q_des[k])[row];
    mm->eq_active[weld] = holding[row] > 0.5 ? 1 : 0;
    for (int i = 0; i < substeps; ++i) mj_step(m, d);
    steps += substeps;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  mj_deleteData(d);
  return seconds / std::max(steps, 1L);
}

// peak memory of the run loop alone, before any replay has loaded a trace
void BM_WorkbenchMemory(benchmark::State& state) {
  const auto s = HoldScenario(static_cast<double>(state.range(0)));
  for (auto _ : state) {
    inhand::app::RunOptions o;
    o.out_dir = (std::filesystem::temp_directory_path() / "inhand_bench_mem").string();
    o.replace_existing = true;  // the second length runs into the first one's folder
    o.figures = false;
    if (!inhand::app::Run(s, o).ok) state.SkipWithError("run failed");
  }
  state.counters["peak_rss_MB"] = PeakRssMb();
}

void BM_Workbench(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const auto s = HoldScenario(duration);
  const std::string out = (std::filesystem::temp_directory_path() / "inhand_bench_run").string();
  double ours = 0, bare = 0, rtf = 0;
  for (auto _ : state) {
    inhand::app::RunOptions o;
    o.out_dir = out;
    o.replace_existing = true;  // a previous bench run's folder
    o.figures = false;
    const auto r = inhand::app::Run(s, o);
    if (!r.ok) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    ours = r.wall_seconds / std::max<size_t>(r.steps, 1);
    rtf = r.simulated_seconds / r.wall_seconds;
    bare = BareReplay(s, out + "/trace.csv");
  }
  state.counters["ours_us_per_step"] = ours * 1e6;
  state.counters["bare_us_per_step"] = bare * 1e6;
  state.counters["ratio_to_bare_mj_step"] = ours / bare;
  state.counters["real_time_factor"] = rtf;
}

// first memory (a 15 s and a 60 s run: peak RSS must not grow with the run's length), then the
// ratio to bare mj_step over a minute of simulated time
BENCHMARK(BM_WorkbenchMemory)->Arg(15)->Arg(60)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Workbench)->Arg(60)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
