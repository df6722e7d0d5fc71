// Frames per second of SceneRenderer against MuJoCo's own EGL recording path, on one scene at
// the model's offscreen size, plus the cost of H.264 encoding on top.
//
//   bench_render [model.xml] [--benchmark_...]
//   e.g. bench_render --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true
//
// Baselines: "RecordSample" runs MuJoCo's installed record.cc sample, compiled unchanged with
// -DMJ_EGL (EGL_PLATFORM=surfaceless lets its eglGetDisplay(EGL_DEFAULT_DISPLAY) work without
// a display); it is run for two lengths and the difference taken, so start-up cancels.
// "RecordLoop" is that sample's per-frame loop (mjv_updateScene, mjr_render, time stamp,
// mjr_readPixels of RGB and depth, depth inset) reproduced in-process on our context.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <mujoco/mujoco.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace inhand {
namespace {

using Clock = std::chrono::steady_clock;
using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;

std::string g_model_path = INHAND_BENCH_SCENE;

// frames and wall seconds summed over every run of a benchmark (repetitions included)
struct Tally {
  double frames = 0, seconds = 0, cpu_seconds = 0;
  double Fps() const { return seconds > 0 ? frames / seconds : 0.0; }
  double CpuMsPerFrame() const { return frames > 0 ? 1e3 * cpu_seconds / frames : 0.0; }
  double Add(double f, double s, double cpu = 0.0) {
    frames += f;
    seconds += s;
    cpu_seconds += cpu;
    return f / s;
  }
};
struct {
  Tally ours, ours_video, record_loop, record_sample;
} g_tally;

GlContext& Gl() {
  static GlContext gl;
  return gl;
}

ModelPtr LoadModel() {
  char error[1000] = "";
  ModelPtr m(mj_loadXML(g_model_path.c_str(), nullptr, error, sizeof(error)), mj_deleteModel);
  if (!m) throw std::runtime_error(g_model_path + ": " + error);
  return m;
}

// CPU seconds of the whole process, all threads (llvmpipe's and the encoder's included)
double ProcessCpuSeconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// SceneRenderer per frame: one physics step, render with a time stamp, read back, flip
void RunOurs(benchmark::State& state, bool video) {
  Gl();
  ModelPtr m = LoadModel();
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  const int w = m->vis.global.offwidth, h = m->vis.global.offheight;
  SceneRenderer renderer(m.get(), {w, h, "", 30.0});
  const std::string path =
      (std::filesystem::temp_directory_path() / "inhand_bench_render.mp4").string();
  std::unique_ptr<VideoWriter> writer;
  if (video) writer = std::make_unique<VideoWriter>(path, w & ~1, h & ~1, 30.0);
  Overlay overlay;
  overlay.hud.resize(1);
  Frame frame;
  int64_t frames = 0;
  const double cpu0 = ProcessCpuSeconds();
  const auto t0 = Clock::now();
  for (auto _ : state) {
    mj_step(m.get(), d.get());
    overlay.hud[0] = "Time = " + std::to_string(d->time);
    renderer.Render(d.get(), overlay, &frame);
    if (writer) writer->Push(frame);
    ++frames;
  }
  if (writer) writer->Close();  // the encoder's backlog counts
  Tally& tally = video ? g_tally.ours_video : g_tally.ours;
  const double cpu = ProcessCpuSeconds() - cpu0;
  state.counters["fps"] = tally.Add(frames, Seconds(t0, Clock::now()), cpu);
  state.counters["cpu_ms/frame"] = 1e3 * cpu / frames;
  state.SetLabel(std::to_string(w) + "x" + std::to_string(h) + (video ? " + H.264" : ""));
  std::filesystem::remove(path);
}

void BM_SceneRenderer(benchmark::State& state) { RunOurs(state, false); }
void BM_SceneRendererVideo(benchmark::State& state) { RunOurs(state, true); }

// record.cc's frame loop on our EGL context, for an in-process like-for-like comparison
void BM_RecordLoop(benchmark::State& state) {
  Gl();
  ModelPtr m = LoadModel();
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  mjv_makeScene(m.get(), &scn, 2000);
  mjr_makeContext(m.get(), &con, 200);
  mjv_defaultFreeCamera(m.get(), &cam);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  const mjrRect viewport = mjr_maxViewport(&con);
  const int w = viewport.width, h = viewport.height;
  std::vector<unsigned char> rgb(3 * w * h);
  std::vector<float> depth(w * h);
  int64_t frames = 0;
  const double cpu0 = ProcessCpuSeconds();
  const auto t0 = Clock::now();
  for (auto _ : state) {
    mj_step(m.get(), d.get());
    mjv_updateScene(m.get(), d.get(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(viewport, &scn, &con);
    char stamp[50];
    std::snprintf(stamp, sizeof(stamp), "Time = %.3f", d->time);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, stamp, nullptr, &con);
    mjr_readPixels(rgb.data(), depth.data(), viewport, &con);
    constexpr int kNs = 3;
    for (int r = 0; r < h; r += kNs)
      for (int c = 0; c < w; c += kNs) {
        const int adr = (r / kNs) * w + c / kNs;
        rgb[3 * adr] = rgb[3 * adr + 1] = rgb[3 * adr + 2] =
            static_cast<unsigned char>((1.0f - depth[r * w + c]) * 255.0f);
      }
    benchmark::DoNotOptimize(rgb.data());
    ++frames;
  }
  const double cpu = ProcessCpuSeconds() - cpu0;
  state.counters["fps"] = g_tally.record_loop.Add(frames, Seconds(t0, Clock::now()), cpu);
  state.counters["cpu_ms/frame"] = 1e3 * cpu / frames;
  state.SetLabel(std::to_string(w) + "x" + std::to_string(h));
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
}

#ifdef INHAND_RECORD_SAMPLE
// runs the sample for `duration` seconds of simulation, rendering every step; returns the
// frames it wrote (counted through a FIFO) and the wall time
std::pair<int64_t, double> RunSample(double duration, double timestep, int frame_bytes) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string fifo = (dir / ("inhand_bench_record_" + std::to_string(getpid()))).string();
  std::filesystem::remove(fifo);
  if (mkfifo(fifo.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + fifo);
  int64_t bytes = 0;
  std::thread reader([&] {
    const int fd = open(fifo.c_str(), O_RDONLY);
    if (fd < 0) return;
    std::vector<char> buf(1 << 20);
    for (ssize_t n; (n = read(fd, buf.data(), buf.size())) > 0;) bytes += n;
    close(fd);
  });
  char fps[32], dur[32];
  std::snprintf(fps, sizeof(fps), "%.6g", 2.0 / timestep);  // every step is a frame
  std::snprintf(dur, sizeof(dur), "%.6g", duration);
  const std::string cmd = std::string("EGL_PLATFORM=surfaceless '") + INHAND_RECORD_SAMPLE + "' '" +
                          g_model_path + "' " + dur + " " + fps + " '" + fifo +
                          "' </dev/null >/dev/null 2>&1";
  const auto t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  const double secs = Seconds(t0, Clock::now());
  // a sample that died before opening the FIFO leaves the reader waiting: release it
  const int unblock = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  if (unblock >= 0) close(unblock);
  reader.join();
  std::filesystem::remove(fifo);
  if (bytes == 0)
    throw std::runtime_error("record sample wrote nothing (rc " + std::to_string(rc) + "): " + cmd);
  return {bytes / frame_bytes, secs};
}

void BM_RecordSample(benchmark::State& state) {
  ModelPtr m = LoadModel();
  const int frame_bytes = 3 * m->vis.global.offwidth * m->vis.global.offheight;
  const double dt = m->opt.timestep;
  for (auto _ : state) {
    try {
      const auto [f1, t1] = RunSample(30 * dt, dt, frame_bytes);
      const auto [f2, t2] = RunSample(330 * dt, dt, frame_bytes);
      state.counters["fps"] = g_tally.record_sample.Add(f2 - f1, t2 - t1);
      state.counters["frames"] = static_cast<double>(f2 - f1);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  state.SetLabel("mujoco record.cc -DMJ_EGL, separate process");
}
BENCHMARK(BM_RecordSample)->Iterations(1)->Unit(benchmark::kSecond);
#endif

#ifdef INHAND_BIN
// A whole run with video against the same run without video and against rendering alone
// (`inhand render` of the same trace: no simulation). The video is rendered on its own thread
// from copies of the state, so the run should cost about max(simulate, render), not the sum.
double WallOf(const std::string& cmd) {
  const auto t0 = Clock::now();
  // exit 1 is a run that completed with an outcome other than ok (a short run: stuck)
  const int status = std::system((cmd + " >/dev/null 2>&1").c_str());
  if (status != 0 && status != 256) throw std::runtime_error("failed: " + cmd);
  return Seconds(t0, Clock::now());
}

struct {
  double sim = 0, video = 0, render = 0;
} g_overlap;

void BM_VideoRunOverlap(benchmark::State& state) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("inhand_bench_run_" + std::to_string(getpid()));
  const std::string bin = std::string("'") + INHAND_BIN + "'";
  const std::string run = bin + " run '" + INHAND_SOURCE_DIR +
                          "/scenarios/paper/fig8_sphere_rotate_x.yaml' --quiet --set duration=" +
                          std::to_string(state.range(0)) + " --set outputs.figures=false";
  for (auto _ : state) {
    try {
      g_overlap.sim = WallOf(run + " --out '" + (dir / "sim").string() + "'");
      g_overlap.video =
          WallOf(run + " --set outputs.video=true --out '" + (dir / "video").string() + "'");
      g_overlap.render = WallOf(bin + " render '" + (dir / "video").string() + "' -o '" +
                                (dir / "render.mp4").string() + "'");
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  std::filesystem::remove_all(dir);
  const double ratio = g_overlap.video / std::max(g_overlap.sim, g_overlap.render);
  state.counters["sim_s"] = g_overlap.sim;
  state.counters["video_run_s"] = g_overlap.video;
  state.counters["render_alone_s"] = g_overlap.render;
  state.counters["ratio"] = ratio;
  state.SetLabel("fig8 sphere, 640x480 at 30 fps");
}
BENCHMARK(BM_VideoRunOverlap)->Arg(3)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
#endif

// the GL work runs on llvmpipe's or the driver's threads: time by the wall clock
BENCHMARK(BM_RecordLoop)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_SceneRenderer)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_SceneRendererVideo)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace
}  // namespace inhand

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 1) inhand::g_model_path = argv[1];
  std::printf("model: %s\ncontext: %s\n", inhand::g_model_path.c_str(),
              inhand::Gl().Describe().c_str());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const auto& t = inhand::g_tally;
  const double ours = t.ours.Fps(), video = t.ours_video.Fps(), loop = t.record_loop.Fps(),
               sample = t.record_sample.Fps();
  std::printf(
      "\nfps over all runs: SceneRenderer %.1f, + H.264 video %.1f, record.cc loop "
      "in-process %.1f, record.cc sample binary %.1f\n",
      ours, video, loop, sample);
  if (ours > 0 && sample > 0)
    std::printf("ratio SceneRenderer / record sample: %.2f\n", ours / sample);
  if (ours > 0 && loop > 0) std::printf("ratio SceneRenderer / record loop: %.2f\n", ours / loop);
#ifdef INHAND_BIN
  const auto& o = inhand::g_overlap;
  if (o.video > 0)
    std::printf(
        "video run %.2f s, same run without video %.2f s, rendering alone %.2f s: ratio video / "
        "max(sim, render) = %.2f (target <= 1.15)\n",
        o.video, o.sim, o.render, o.video / std::max(o.sim, o.render));
#endif
  std::printf(
      "CPU per frame (all threads): SceneRenderer %.1f ms, + H.264 video %.1f ms, "
      "record.cc loop %.1f ms\n",
      t.ours.CpuMsPerFrame(), t.ours_video.CpuMsPerFrame(), t.record_loop.CpuMsPerFrame());
  if (ours > 0 && video > 0)
    std::printf("video overhead: wall %+.1f%% per frame (%+.2f ms), CPU %+.2f ms per frame\n",
                100.0 * (ours / video - 1.0), 1e3 * (1.0 / video - 1.0 / ours),
                t.ours_video.CpuMsPerFrame() - t.ours.CpuMsPerFrame());
  return 0;
}
