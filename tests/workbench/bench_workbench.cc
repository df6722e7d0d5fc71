// Speed of the workbench against bare MuJoCo, measured in the same process and run:
//   BM_BareMjStep     mj_step on the exported scene of the hold scenario (the baseline)
//   BM_WorkbenchRun   the whole run loop: sensing, controller, trace writing, metrics
// Both simulate the same scenario for a minute of simulated time, so start-up does not
// dominate. The ratio (per simulated step) and the real-time factor are printed as counters;
// peak RSS is reported to show memory does not grow with run length.
#include <sys/resource.h>

#include <filesystem>

#include <benchmark/benchmark.h>

#include "app/workbench.h"
#include "core/sim/scene_builder.h"
#include "core/sim/world.h"

namespace {

constexpr double kSimSeconds = 60.0;
double g_bare_step_seconds = 0.0;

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

void BM_BareMjStep(benchmark::State& state) {
  const auto s = HoldScenario(kSimSeconds);
  const auto model = inhand::sim::CompileXml(inhand::sim::BuildSceneXml(s));
  const long steps = std::lround(kSimSeconds / s.physics.timestep);
  for (auto _ : state) {
    mjData* d = mj_makeData(model.get());
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < steps; ++i) mj_step(model.get(), d);
    g_bare_step_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps;
    mj_deleteData(d);
  }
  state.counters["us_per_step"] = g_bare_step_seconds * 1e6;
}

void BM_WorkbenchRun(benchmark::State& state) {
  const double duration = state.range(0);
  const auto s = HoldScenario(duration);
  const std::string out = (std::filesystem::temp_directory_path() / "inhand_bench_run").string();
  double per_step = 0, rtf = 0;
  for (auto _ : state) {
    inhand::app::RunOptions o;
    o.out_dir = out;
    o.figures = false;
    const auto r = inhand::app::Run(s, o);
    if (!r.ok) state.SkipWithError(r.error.c_str());
    per_step = r.wall_seconds / std::max<size_t>(r.steps, 1);
    rtf = r.simulated_seconds / r.wall_seconds;
  }
  state.counters["us_per_step"] = per_step * 1e6;
  state.counters["ratio_to_bare_mj_step"] =
      g_bare_step_seconds > 0 ? per_step / g_bare_step_seconds : 0.0;
  state.counters["real_time_factor"] = rtf;
  state.counters["peak_rss_MB"] = PeakRssMb();
}

BENCHMARK(BM_BareMjStep)->Unit(benchmark::kMillisecond)->Iterations(1);
// two lengths: peak memory must not grow with the run's length
BENCHMARK(BM_WorkbenchRun)->Arg(15)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
