// Speed of the workbench against bare MuJoCo, measured in the same process and run.
//
// BM_Workbench/D runs the hold scenario for D simulated seconds through the whole run loop
// (sensing with noise, the controller, trace writing, metrics), then replays the very same
// physics as a bare mj_step loop on the exported scene: the joint targets the controller sent
// and the human's release, read back from the trace, so both loops step the same contacts.
// Three rounds of both; counters: the medians of the wall time per physics step of each, of
// their ratio (issue 9: <= 1.2; the lowest and highest round's too) and of the real-time factor.
// BM_WorkbenchMemory reports peak RSS after a short and a long run (the trace is streamed, so it
// must not grow with the run's length).
//
// BM_ControllerOnSensorStream times the controller's tick on real sensor streams: the Fig. 8
// task (scenarios/paper/fig8_object.yaml, the shipped local_controller.yaml) is run once through
// the physics, untimed, keeping every SensorFrame the controller was given; a fresh controller
// then steps through those frames. The controller is a deterministic function of its frames, so
// a replay makes exactly the run's ticks (IK iterations, grip plans, link laws; checked: it
// commands what the run did, bit for bit) without the physics on the clock. Two streams,
// replayed alternately: the paper's sphere (a grasp that does not lean: the posture path) and
// the local matrix's sharp box (48 x 50 x 46 mm; F and R lean at the grasp: link_lean's rigid
// path). Counters: each one's median tick over the stream and over the manipulation (the ticks
// with a desired motion), the slowest tick (each tick's fastest over the replays, so the
// machine's hiccups are left out), and box / sphere. bench_controller's synthetic ticks
// are the same laws on a grasp that drifts open loop into the joint limits, every IK solve
// running to its iteration limit: the worst case.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

#include "app/workbench.h"
#include "core/sim/episode.h"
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

// the median of a few values
double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void BM_Workbench(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const auto s = HoldScenario(duration);
  const std::string out = (std::filesystem::temp_directory_path() / "inhand_bench_run").string();
  // each iteration times the run loop, then the bare replay of that run: a ratio per iteration,
  // and the median of them (one pair read alone swings with this machine's state)
  std::vector<double> ours, bare, ratio, rtf;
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
    ours.push_back(r.wall_seconds / std::max<size_t>(r.steps, 1));
    rtf.push_back(r.simulated_seconds / r.wall_seconds);
    bare.push_back(BareReplay(s, out + "/trace.csv"));
    ratio.push_back(ours.back() / bare.back());
  }
  state.counters["ours_us_per_step"] = Median(ours) * 1e6;
  state.counters["bare_us_per_step"] = Median(bare) * 1e6;
  state.counters["ratio_to_bare_mj_step"] = Median(ratio);
  state.counters["ratio_min"] = *std::min_element(ratio.begin(), ratio.end());
  state.counters["ratio_max"] = *std::max_element(ratio.begin(), ratio.end());
  state.counters["real_time_factor"] = Median(rtf);
}

// a Fig. 8 run through the physics, untimed: the frames its controller was given, whether each
// tick had a desired motion, and what the controller commanded
struct SensorStream {
  inhand::scenario::Scenario scenario;
  std::vector<inhand::SensorFrame> frames;
  std::vector<bool> moving;
  std::vector<inhand::JointVector> commanded;
};

SensorStream RecordStream(const std::vector<inhand::scenario::Override>& object) {
  std::vector<inhand::scenario::Override> set = {{"outputs.figures", "false"}};
  set.insert(set.end(), object.begin(), object.end());
  SensorStream r{inhand::scenario::LoadScenario(
                     std::string(INHAND_SOURCE_DIR) + "/scenarios/paper/fig8_object.yaml", set),
                 {},
                 {},
                 {}};
  const auto& s = r.scenario;
  inhand::sim::World world(s, inhand::sim::BuildSceneXml(s));
  inhand::sim::HumanRelease human(s.object.human);
  auto controller = inhand::app::MakeController(s);
  const int substeps = s.steps_per_control();
  const long ticks = std::lround(s.duration / (substeps * s.physics.timestep));
  for (long tick = 0; tick <= ticks && !controller->Done(); ++tick) {
    const inhand::sim::GroundTruth truth = world.Truth();
    r.frames.push_back(world.Sense(truth));
    if (tick == 0) controller->Reset(r.frames.back());
    const inhand::ControlCommand cmd = controller->Step(r.frames.back());
    r.moving.push_back(cmd.motion_active);
    r.commanded.push_back(cmd.q_desired);
    world.SetJointTargets(cmd.q_desired);
    human.Update(truth, cmd, &world);
    world.Step(substeps);
  }
  return r;
}

struct ReplayTimes {
  double mean = 0, mean_moving = 0;  // [s]
  std::vector<double> tick;          // [s] each tick's
  bool same = true;                  // the replay commanded what the run did, bit for bit
};

// a fresh controller through the recorded frames, each tick timed
ReplayTimes Replay(const SensorStream& r) {
  auto controller = inhand::app::MakeController(r.scenario);
  controller->Reset(r.frames.front());
  ReplayTimes out;
  double total = 0, total_moving = 0;
  long n_moving = 0;
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const auto t0 = Clock::now();
    const inhand::ControlCommand cmd = controller->Step(r.frames[k]);
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    out.same = out.same && cmd.q_desired == r.commanded[k];
    total += dt;
    out.tick.push_back(dt);
    if (r.moving[k]) {
      total_moving += dt;
      ++n_moving;
    }
  }
  out.mean = total / r.frames.size();
  out.mean_moving = total_moving / std::max(n_moving, 1L);
  return out;
}

void BM_ControllerOnSensorStream(benchmark::State& state) {
  const SensorStream sphere = RecordStream({});
  const SensorStream box =
      RecordStream({{"object.shape", "box"}, {"object.size", "[0.048, 0.05, 0.046]"}});
  std::vector<double> sphere_ticks, box_ticks, sphere_moving, box_moving;
  // each tick's fastest over the replays: what the tick costs, without the machine's hiccups
  std::vector<double> sphere_fastest(sphere.frames.size(), 1e9),
      box_fastest(box.frames.size(), 1e9);
  for (auto _ : state) {
    // alternating, so that both streams see the same state of a shared, noisy machine
    const ReplayTimes a = Replay(sphere), b = Replay(box);
    if (!a.same || !b.same) {
      state.SkipWithError("a replay's commands differ from its run's");
      return;
    }
    sphere_ticks.push_back(a.mean);
    box_ticks.push_back(b.mean);
    sphere_moving.push_back(a.mean_moving);
    box_moving.push_back(b.mean_moving);
    for (size_t k = 0; k < a.tick.size(); ++k)
      sphere_fastest[k] = std::min(sphere_fastest[k], a.tick[k]);
    for (size_t k = 0; k < b.tick.size(); ++k) box_fastest[k] = std::min(box_fastest[k], b.tick[k]);
  }
  const double sphere_slowest = *std::max_element(sphere_fastest.begin(), sphere_fastest.end());
  const double box_slowest = *std::max_element(box_fastest.begin(), box_fastest.end());
  state.counters["sphere_tick_us"] = Median(sphere_ticks) * 1e6;
  state.counters["box_tick_us"] = Median(box_ticks) * 1e6;
  state.counters["box_to_sphere"] = Median(box_ticks) / Median(sphere_ticks);
  state.counters["sphere_manipulation_tick_us"] = Median(sphere_moving) * 1e6;
  state.counters["box_manipulation_tick_us"] = Median(box_moving) * 1e6;
  state.counters["sphere_slowest_tick_us"] = sphere_slowest * 1e6;
  state.counters["box_slowest_tick_us"] = box_slowest * 1e6;
}

// first memory (a 15 s and a 60 s run: peak RSS must not grow with the run's length), then the
// ratio to bare mj_step over a minute of simulated time, three times
BENCHMARK(BM_WorkbenchMemory)->Arg(15)->Arg(60)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Workbench)->Arg(60)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_ControllerOnSensorStream)->Iterations(15)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
