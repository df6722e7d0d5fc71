#include "app/video_sink.h"

#include <sys/statvfs.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/sim/scene_builder.h"
#include "core/task/phases.h"
#include "core/trace/metrics.h"
#include "render/gl_context.h"
#include "render/storyboard.h"
#include "render/video_writer.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

constexpr int kStoryWidth = 320, kStoryHeight = 240;  // storyboard tile size [px]
constexpr size_t kStoryMaxTiles = 30;
constexpr size_t kSnapshots = 4;     // mjData copies in flight between the run and the renderer
constexpr double kLabelLift = 0.02;  // finger labels sit this far out from the tip centre [m]

// the encoder (OpenCV's FFmpeg writer) does not report a failed write: a full disk leaves an
// MP4 cut short, without its index. A whole one is a chain of boxes (32-bit big-endian size,
// then the type; size 1: a 64-bit size follows) that ends exactly at the end of the file and
// holds a `moov` box.
void CheckWholeMp4(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const uint64_t total = fs::file_size(path, ec);
  uint64_t pos = 0;
  bool moov = false;
  while (in && !ec && pos + 8 <= total) {
    unsigned char h[16];
    in.seekg(static_cast<std::streamoff>(pos));
    if (!in.read(reinterpret_cast<char*>(h), 8)) break;
    uint64_t size = (uint64_t{h[0]} << 24) | (uint64_t{h[1]} << 16) | (h[2] << 8) | h[3];
    if (size == 1 && in.read(reinterpret_cast<char*>(h + 8), 8)) {
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | h[i];
    }
    if (size < 8 || size > total - pos) break;
    moov |= std::memcmp(h + 4, "moov", 4) == 0;
    pos += size;
  }
  if (ec || pos != total || !moov) {
    struct statvfs st {};
    const bool full = statvfs(fs::path(path).parent_path().c_str(), &st) == 0 &&
                      static_cast<uint64_t>(st.f_bavail) * st.f_frsize < (1u << 20);
    throw std::runtime_error(path + ": cannot write: the video is cut short (" +
                             std::to_string(total) + " bytes, no whole MP4)" +
                             (full ? ": " + std::string(std::strerror(ENOSPC)) : ""));
  }
}

std::array<float, 4> RoleColor(FingerRole r) {
  switch (r) {
    case FingerRole::kGrip:
      return overlay_colors::kGrip;
    case FingerRole::kExplore:
      return overlay_colors::kExplore;
    default:
      return overlay_colors::kFree;
  }
}

Vec3 TipCentre(const mjModel* m, const mjData* d, Finger f) {
  const int tip = mj_name2id(m, mjOBJ_BODY, sim::SceneNames::TipBody(f).c_str());
  return tip < 0 ? Vec3::Zero()
                 : Vec3(d->xpos[3 * tip], d->xpos[3 * tip + 1], d->xpos[3 * tip + 2]);
}

// the normal of finger f's pad at `point` (palm = world frame): from the tip centre out through
// the point, the direction of the finger's normal force on the object
Vec3 PadNormal(const mjModel* m, const mjData* d, Finger f, const Vec3& point) {
  return (point - TipCentre(m, d, f)).normalized();
}

// ghost arrows of the desired normal forces, at the pads that touch (`touching`, `points`)
void AddDesiredForces(const mjModel* m, const mjData* d,
                      const std::array<bool, kNumFingers>& touching,
                      const std::array<Vec3, kNumFingers>& points,
                      const std::array<double, kNumFingers>& desired, Overlay* o) {
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    if (touching[i] && desired[i] > 0)
      o->desired.push_back({points[i], desired[i] * PadNormal(m, d, f, points[i])});
  }
}

// pads coloured by role, T/F/M/R labels, object (and target) frames, HUD, arrow scale
Overlay BaseOverlay(const mjModel* m, const mjData* d, const scenario::OutputSpec& out,
                    const std::array<FingerRole, kNumFingers>& roles, const Pose& object,
                    const Pose* target, std::vector<std::string> hud) {
  Overlay o;
  o.force_scale = out.force_scale;
  o.min_arrow_length = out.min_arrow_length;
  o.desired_arrows = out.desired_forces;
  for (Finger f : kAllFingers) {
    const int g = mj_name2id(m, mjOBJ_GEOM, sim::SceneNames::TipPad(f).c_str());
    if (g >= 0) o.geom_colors.push_back({g, RoleColor(roles[Index(f)])});
    // beside the tip, on the side away from the object
    const Vec3 tip = TipCentre(m, d, f), away = tip - object.translation();
    o.labels.push_back({tip + kLabelLift * (away.norm() > 1e-6 ? away.normalized() : Vec3::UnitZ()),
                        std::string(1, Letter(f))});
  }
  o.object = {true, object.translation(), Quat(object.linear())};
  if (target) o.target = {true, target->translation(), Quat(target->linear())};
  o.hud = std::move(hud);
  return o;
}

// a code column's value (the trace keeps codes as numbers)
int TraceCode(double v) { return static_cast<int>(std::lround(v)); }

StoryboardTile Tile(const Frame& f, const std::string& caption) {
  // nearest-neighbour downscale to the tile size
  StoryboardTile t{kStoryWidth, kStoryHeight, {}, caption};
  t.rgb.resize(3 * kStoryWidth * kStoryHeight);
  for (int y = 0; y < kStoryHeight; ++y)
    for (int x = 0; x < kStoryWidth; ++x) {
      const int sx = x * f.width / kStoryWidth, sy = y * f.height / kStoryHeight;
      std::memcpy(&t.rgb[3 * (y * kStoryWidth + x)], &f.rgb[3 * (sy * f.width + sx)], 3);
    }
  return t;
}

// Renders and encodes on its own thread. The run hands over a copy of mjData per frame
// (mj_copyData into one of a few preallocated copies) with the overlay already computed; the
// GL context, renderer and writer live on the render thread, where they are made and freed.
class LiveVideo final : public FrameSink {
 public:
  LiveVideo(const sim::World& world, const scenario::Scenario& s, const std::string& out_dir)
      : model_(world.model()), out_(s.outputs), out_dir_(out_dir), name_(s.name) {
    for (size_t i = 0; i < kSnapshots; ++i) free_.push_back(mj_makeData(model_));
    std::promise<void> ready;
    auto started = ready.get_future();
    thread_ = std::thread([this, &s, &ready] { Loop(s, &ready); });
    try {
      started.get();  // a GL or encoder failure is thrown here, before the run starts
    } catch (...) {
      thread_.join();
      FreeData();
      throw;
    }
  }

  ~LiveVideo() override {
    if (thread_.joinable()) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        closing_ = true;
      }
      cv_.notify_all();
      thread_.join();
    }
    FreeData();
  }

  void OnFrame(const FrameContext& f) override {
    Job job;
    if (out_.overlays)
      job.overlay = LiveOverlay(model_, f.world.data(), out_, f.command, f.truth,
                                HudLines(f.truth.t, f.hud, f.command));
    // a storyboard tile where the phase, the regrasp state, the human's hold or the drop changes
    const StoryMoment m{f.command.task_phase, f.command.task_state, f.truth.human_holding,
                        f.dropped};
    if (out_.storyboard && (!story_started_ || !(m == story_moment_))) {
      story_started_ = true;
      story_moment_ = m;
      job.story = StoryCaption(f.truth.t, m);
    }
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return !free_.empty() || !error_.empty(); });
    if (!error_.empty()) throw std::runtime_error("video: " + error_);
    job.data = free_.back();
    free_.pop_back();
    lock.unlock();
    mj_copyData(job.data, model_, f.world.data());
    lock.lock();
    jobs_.push_back(std::move(job));
    lock.unlock();
    cv_.notify_all();
  }

  std::vector<std::string> Close() override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
    }
    cv_.notify_all();
    thread_.join();
    if (!error_.empty()) throw std::runtime_error("video: " + error_);
    std::vector<std::string> files = {video_path_};
    if (!story_.empty()) {
      const fs::path path_in_dir = fs::path(out_dir_) / kStoryboardFile;
      fs::create_directories(path_in_dir.parent_path());
      const std::string path = path_in_dir.string();
      WriteStoryboard(ThinTiles(std::move(story_), kStoryMaxTiles), "Storyboard — " + name_, path);
      files.push_back(path);
    }
    return files;
  }

 private:
  struct Job {
    mjData* data = nullptr;
    Overlay overlay;
    std::string story;  // non-empty: keep this frame as a storyboard tile with this caption
  };

  void Loop(const scenario::Scenario& s, std::promise<void>* ready) {
    std::unique_ptr<GlContext> gl;
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<VideoWriter> writer;
    try {
      gl = std::make_unique<GlContext>();
      renderer = std::make_unique<SceneRenderer>(model_, RenderOptionsOf(s));
      VideoOptions v;
      if (out_.frames_png) v.png_dir = (fs::path(out_dir_) / "frames").string();
      writer = std::make_unique<VideoWriter>((fs::path(out_dir_) / kVideoFile).string(), out_.width,
                                             out_.height, out_.fps, v);
      video_path_ = writer->path();
    } catch (...) {
      ready->set_exception(std::current_exception());
      return;
    }
    ready->set_value();
    Frame frame;
    try {
      for (;;) {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] { return !jobs_.empty() || closing_; });
        if (jobs_.empty()) break;
        Job job = std::move(jobs_.front());
        jobs_.pop_front();
        lock.unlock();
        renderer->Render(job.data, job.overlay, &frame);
        lock.lock();
        free_.push_back(job.data);
        lock.unlock();
        cv_.notify_all();
        if (!job.story.empty()) story_.push_back(Tile(frame, job.story));
        writer->Push(frame);
      }
      writer->Close();
      CheckWholeMp4(writer->path());
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mu_);
      error_ = e.what();
      cv_.notify_all();
    }
    // the GL objects go on the thread their context is current on
    renderer.reset();
    gl.reset();
  }

  void FreeData() {
    for (mjData* d : free_) mj_deleteData(d);
    for (Job& j : jobs_) mj_deleteData(j.data);
    free_.clear();
    jobs_.clear();
  }

  const mjModel* model_;
  scenario::OutputSpec out_;
  std::string out_dir_, name_, video_path_;
  StoryMoment story_moment_;
  bool story_started_ = false;
  std::vector<StoryboardTile> story_;  // render thread only until it is joined

  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<mjData*> free_;
  std::deque<Job> jobs_;
  bool closing_ = false;
  std::string error_;
  std::thread thread_;
};

// appends a replay to the run's manifest.json (left alone if the run has none)
void RecordReplay(const fs::path& run, const nlohmann::ordered_json& entry) {
  const fs::path path = run / "manifest.json";
  std::ifstream in(path);
  if (!in) return;
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(in, nullptr, false);
  if (m.is_discarded()) return;
  m["replays"].push_back(entry);
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << m.dump(2) << "\n";
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

}  // namespace

RenderOptions RenderOptionsOf(const scenario::Scenario& s) {
  RenderOptions o;
  o.width = s.outputs.width;
  o.height = s.outputs.height;
  o.camera = s.outputs.camera;
  o.fps = s.outputs.fps;
  o.free_lookat = s.object.position;
  return o;
}

Overlay LiveOverlay(const mjModel* m, const mjData* d, const scenario::OutputSpec& out,
                    const ControlCommand& command, const sim::GroundTruth& truth,
                    std::vector<std::string> hud) {
  std::array<FingerRole, kNumFingers> roles;
  std::array<bool, kNumFingers> touching;
  std::array<Vec3, kNumFingers> points;
  std::array<double, kNumFingers> desired;
  for (int i = 0; i < kNumFingers; ++i) {
    roles[i] = command.finger[i].role;
    touching[i] = truth.pads[i].contacts > 0;
    points[i] = truth.pads[i].point;
    desired[i] = command.finger[i].force_desired;
  }
  Overlay o = BaseOverlay(m, d, out, roles, truth.object,
                          command.target_valid ? &command.target : nullptr, std::move(hud));
  for (const sim::ContactTruth& c : truth.contacts) o.contacts.push_back({c.point, c.force});
  AddDesiredForces(m, d, touching, points, desired, &o);
  return o;
}

std::unique_ptr<FrameSink> MakeVideoSink(const sim::World& world, const scenario::Scenario& s,
                                         const std::string& out_dir) {
  return std::make_unique<LiveVideo>(world, s, out_dir);
}

std::string StoryCaption(double t, const StoryMoment& m) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "t = %.2f s%s%s\n%s%s", t, m.holding ? "  (human holds)" : "",
                m.dropped ? "  DROPPED" : "", std::string(PhaseName(m.phase)).c_str(),
                m.state > 0 ? ("  S" + std::to_string(m.state)).c_str() : "");
  return buf;
}

TraceReplay::TraceReplay(const TraceTable& trace, std::vector<std::string> task_names)
    : trace_(trace), reader_(trace), task_names_(std::move(task_names)), drop_row_(trace.rows()) {
  // where the metrics call the object dropped, row by row as the run loop feeds them
  MetricsAccumulator metrics(trace.names());
  std::vector<double> row(trace.names().size());
  for (size_t i = 0; i < trace.rows() && drop_row_ == trace.rows(); ++i) {
    for (size_t k = 0; k < row.size(); ++k) row[k] = trace.Column(k)[i];
    metrics.Add(row);
    if (metrics.dropped()) drop_row_ = i;
  }
  reader_.Require(trace::Col::kQ);
  reader_.Require(trace::Col::kObjPos);
  reader_.Require(trace::Col::kObjQuat);
}

Pose TraceReplay::ObjectPose(size_t i) const {
  const trace::TraceRecord r = reader_.At(i);
  Pose obj = Pose::Identity();
  obj.translation() = r.obj_pos;
  obj.linear() = r.obj_quat.normalized().toRotationMatrix();
  return obj;
}

size_t TraceReplay::RowAt(double t) const {
  const auto& time = trace_.time();
  const auto it = std::upper_bound(time.begin(), time.end(), t + 1e-12);
  return it == time.begin() ? 0 : static_cast<size_t>(it - time.begin()) - 1;
}

void TraceReplay::Apply(size_t i, sim::World* world) const {
  const trace::TraceRecord r = reader_.At(i);
  JointVector qv;
  for (int k = 0; k < kNumJoints; ++k) qv[k] = r.joint[k].q;
  world->SetState(qv, ObjectPose(i));
}

Overlay TraceReplay::OverlayAt(size_t i, const sim::World& world,
                               const scenario::OutputSpec& out) const {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const trace::TraceRecord r = reader_.At(i);
  std::array<FingerRole, kNumFingers> roles;
  for (int f = 0; f < kNumFingers; ++f)
    roles[f] = static_cast<FingerRole>(TraceCode(r.finger[f].role));
  Pose target = Pose::Identity();
  const bool has_target = reader_.Has(trace::Col::kTargetPos) &&
                          reader_.Has(trace::Col::kMotionActive) && r.motion_active > 0.5;
  if (has_target) {
    target.translation() = r.target_pos;
    target.linear() = r.target_quat.normalized().toRotationMatrix();
  }
  Overlay o = BaseOverlay(m, d, out, roles, ObjectPose(i), has_target ? &target : nullptr, Hud(i));
  std::array<bool, kNumFingers> touching;
  std::array<Vec3, kNumFingers> points;
  std::array<double, kNumFingers> desired;
  for (Finger f : kAllFingers) {
    const auto& c = r.finger[Index(f)];
    touching[Index(f)] = c.force_true > 0;
    points[Index(f)] = c.point_true;
    desired[Index(f)] = c.force_des;
    // the trace keeps force magnitudes: along the pad's normal (tip centre to point)
    if (touching[Index(f)])
      o.contacts.push_back({c.point_true, c.force_true * PadNormal(m, d, f, c.point_true)});
  }
  AddDesiredForces(m, d, touching, points, desired, &o);
  return o;
}

StoryMoment TraceReplay::Moment(size_t i) const {
  const trace::TraceRecord r = reader_.At(i);
  return {TraceCode(r.phase), TraceCode(r.state), TraceCode(r.holding) != 0, i >= drop_row_};
}

std::vector<std::string> TraceReplay::Hud(size_t i) const {
  const trace::TraceRecord r = reader_.At(i);
  const int phase = TraceCode(r.phase), task = TraceCode(r.motion_id) - 1;
  const bool in_task = phase == Code(TaskPhase::kHold) || phase == Code(TaskPhase::kTask) ||
                       phase == Code(TaskPhase::kReplan);
  const std::string name =
      in_task && task >= 0 && task < static_cast<int>(task_names_.size()) ? task_names_[task] : "";
  std::array<FingerRole, kNumFingers> roles;
  std::array<int, kNumFingers> primitives;
  for (int f = 0; f < kNumFingers; ++f) {
    roles[f] = static_cast<FingerRole>(TraceCode(r.finger[f].role));
    primitives[f] = TraceCode(r.finger[f].primitive);
  }
  return HudLines(
      r.time,
      DescribeStatus(phase, TraceCode(r.fault), name, TraceCode(r.state), TraceCode(r.action)),
      roles, primitives);
}

std::vector<std::string> HudLines(double t, const std::string& status,
                                  const std::array<FingerRole, kNumFingers>& roles,
                                  const std::array<int, kNumFingers>& primitives) {
  char line[200];
  std::snprintf(line, sizeof(line), "t = %.2f s   %s", t, status.c_str());
  std::string fingers;
  for (Finger f : kAllFingers)
    fingers += std::string(fingers.empty() ? "" : "   ") + Letter(f) + " " +
               std::string(RoleName(roles[Index(f)])) + "/" +
               std::string(PrimitiveName(primitives[Index(f)])).substr(0, 4);  // fits 640 px
  return {line, fingers};
}

std::vector<std::string> HudLines(double t, const std::string& status,
                                  const ControlCommand& command) {
  std::array<FingerRole, kNumFingers> roles;
  std::array<int, kNumFingers> primitives;
  for (int f = 0; f < kNumFingers; ++f) {
    roles[f] = command.finger[f].role;
    primitives[f] = command.finger[f].primitive;
  }
  return HudLines(t, status, roles, primitives);
}

std::vector<std::string> TaskNames(const scenario::Scenario& s) {
  std::vector<std::string> names;
  if (s.controller.type == "manipulation")
    for (const TaskSpec& t : s.controller.manipulation.tasks) names.push_back(t.name);
  return names;
}

int RenderRun(const RenderArgs& a) {
  const fs::path run(a.run);
  const fs::path resolved = run / "scenario.resolved.yaml";
  const fs::path trace_path = a.trace.empty() ? run / "trace.csv" : fs::path(a.trace);
  if (!fs::is_regular_file(trace_path))
    throw std::runtime_error(a.run + ": no " + trace_path.filename().string() + " to replay");
  scenario::Scenario s = scenario::LoadScenario(resolved.string());
  if (a.width) s.outputs.width = a.width;
  if (a.height) s.outputs.height = a.height;
  if (a.fps > 0) s.outputs.fps = a.fps;
  if (!a.camera.empty()) s.outputs.camera = a.camera;
  if (s.outputs.width % 2 || s.outputs.height % 2)
    throw std::runtime_error("--width and --height must be even (H.264 yuv420p)");
  const TraceTable trace = TraceTable::ReadCsv(trace_path.string(), a.trace_partial);
  const TraceReplay replay(trace, TaskNames(s));
  sim::World world(s);
  const auto t0 = std::chrono::steady_clock::now();

  GlContext gl;
  SceneRenderer renderer(world.model(), RenderOptionsOf(s));
  const std::string out =
      a.out.empty() ? (run / ("video." + s.outputs.camera + ".mp4")).string() : a.out;
  VideoOptions vo;
  if (a.frames_png) vo.png_dir = (run / ("frames." + s.outputs.camera)).string();
  VideoWriter writer(out, s.outputs.width, s.outputs.height, s.outputs.fps, vo);

  FrameClock clock(s.outputs.fps);
  Frame frame;
  std::vector<StoryboardTile> story;
  StoryMoment moment;
  for (size_t i = 0; i < replay.rows(); ++i) {
    if (!clock.Due(replay.time()[i])) continue;
    replay.Apply(i, &world);
    const Overlay o = s.outputs.overlays ? replay.OverlayAt(i, world, s.outputs) : Overlay{};
    renderer.Render(world.data(), o, &frame);
    if (const StoryMoment m = replay.Moment(i); story.empty() || !(m == moment)) {
      moment = m;
      story.push_back(Tile(frame, StoryCaption(replay.time()[i], m)));
    }
    writer.Push(frame);
  }
  writer.Close();
  CheckWholeMp4(writer.path());
  // a run without video has no storyboard yet: the replay makes it
  const fs::path board = run / "figures" / "storyboard.png";
  const bool new_board = s.outputs.storyboard && !story.empty() && !fs::exists(board);
  if (new_board) {
    fs::create_directories(board.parent_path());
    WriteStoryboard(ThinTiles(std::move(story), kStoryMaxTiles), "Storyboard — " + s.name,
                    board.string());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json entry;
  entry["file"] = fs::relative(out, run).string();
  entry["camera"] = s.outputs.camera;
  entry["width"] = s.outputs.width;
  entry["height"] = s.outputs.height;
  entry["fps"] = s.outputs.fps;
  entry["frames"] = writer.frames_written();
  entry["wall_seconds"] = wall;
  if (new_board) entry["storyboard"] = "figures/storyboard.png";
  RecordReplay(run, entry);
  std::printf("wrote %s (%d frames, %dx%d, camera %s)\n", out.c_str(), writer.frames_written(),
              s.outputs.width, s.outputs.height, s.outputs.camera.c_str());
  return 0;
}

}  // namespace inhand::app
