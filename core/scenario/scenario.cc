#include "core/scenario/scenario.h"

#include <console_bridge/console.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/model/hand_model.h"
#include "core/scenario/document.h"

namespace inhand::scenario {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxIncludeDepth = 8;
constexpr int kMaxIncludedFiles = 64;  // files read for one scenario, includes of includes too
// the work one run may ask for: physics steps in total, video frames
constexpr double kMaxPhysicsSteps = 1e7;
constexpr double kMaxVideoFrames = 1e5;

// records, for every key path of `node`, that it came from `file`
void Claim(const YAML::Node& node, const std::string& path, const std::string& file,
           Sources* sources) {
  sources->by_path[path] = file;
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string& key = kv.first.Scalar();
      Claim(kv.second, path.empty() ? key : path + "." + key, file, sources);
    }
  }
}

// overlay wins; maps merge key by key, everything else is replaced. The key nodes are the
// files' own (the overlay's where both have a key), so every key keeps its line.
YAML::Node Merge(const YAML::Node& base, const YAML::Node& overlay) {
  if (!base.IsMap() || !overlay.IsMap()) return overlay;
  std::map<std::string, std::pair<YAML::Node, YAML::Node>> over;
  for (const auto& kv : overlay) over.emplace(kv.first.Scalar(), std::pair(kv.first, kv.second));
  YAML::Node out(YAML::NodeType::Map);
  std::set<std::string> in_base;
  for (const auto& kv : base) {
    in_base.insert(kv.first.Scalar());
    const auto it = over.find(kv.first.Scalar());
    if (it == over.end()) {
      out.force_insert(kv.first, kv.second);
    } else if (kv.second.IsMap() && it->second.second.IsMap()) {
      out.force_insert(it->second.first, Merge(kv.second, it->second.second));
    } else {
      out.force_insert(it->second.first, it->second.second);
    }
  }
  for (const auto& kv : overlay)
    if (!in_base.count(kv.first.Scalar())) out.force_insert(kv.first, kv.second);
  return out;
}

// a scenario file's text: a regular file of bounded size
std::string ReadScenarioText(const fs::path& path, const std::string& includer, int line) {
  const auto fail = [&](const std::string& what) -> ScenarioError {
    if (includer.empty()) return ScenarioError(path.string(), 0, "", what);
    return ScenarioError(includer, line, "include", "'" + path.string() + "': " + what);
  };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw fail("cannot open scenario file");
  if (fs::is_directory(st)) throw fail("is a directory, not a scenario file");
  if (!fs::is_regular_file(st)) throw fail("not a regular file (a device, pipe or socket)");
  if (fs::file_size(path, ec) > DocumentLimits::kMaxBytes)
    throw fail("larger than " + std::to_string(DocumentLimits::kMaxBytes >> 20) +
               " MiB (the limit for a scenario file)");
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw fail("cannot read: " + std::string(std::strerror(errno)));
  return ss.str();
}

// where `include: name` in `from` may be: beside `from`, then each folder of INHAND_PATH, then
// the repository's scenarios/
std::vector<fs::path> IncludeCandidates(const std::string& from, const std::string& name) {
  if (fs::path(name).is_absolute()) return {fs::path(name)};
  std::vector<fs::path> out{fs::path(from).parent_path() / name};
  if (const char* env = std::getenv("INHAND_PATH")) {
    std::stringstream ss(env);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty()) out.push_back(fs::path(dir) / name);
  }
  out.push_back(fs::path(INHAND_MODELS_DIR).parent_path() / "scenarios" / name);
  for (auto& p : out) p = p.lexically_normal();
  return out;
}

struct IncludeState {
  Sources* sources;
  int files = 0;
};

// the file's own keys over its includes, recursively; `sources` learns where each key is from
YAML::Node LoadWithIncludes(const std::string& path, int depth, int line, const std::string& from,
                            IncludeState* state) {
  if (depth > kMaxIncludeDepth)
    throw ScenarioError(
        from, line, "include",
        "includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " (a cycle?)");
  if (++state->files > kMaxIncludedFiles)
    throw ScenarioError(
        from, line, "include",
        "more than " + std::to_string(kMaxIncludedFiles) + " files included in all (the limit)");
  YAML::Node self = ParseDocument(ReadScenarioText(path, from, line), path, true);
  YAML::Node merged(YAML::NodeType::Map);
  if (self["include"]) {
    YAML::Node inc = self["include"];
    std::vector<YAML::Node> items;
    if (inc.IsScalar()) {
      items.push_back(inc);
    } else if (inc.IsSequence()) {
      for (const auto& i : inc) items.push_back(i);
    } else {
      throw ScenarioError(path, inc.Mark().line + 1, "include",
                          "must be a file or a list of files");
    }
    for (const auto& i : items) {
      if (!i.IsScalar() || i.Scalar().empty())
        throw ScenarioError(path, i.Mark().line + 1, "include", "must be a file name");
      const std::vector<fs::path> candidates = IncludeCandidates(path, i.Scalar());
      const fs::path* found = nullptr;
      for (const auto& c : candidates) {
        std::error_code ec;
        if (fs::exists(c, ec)) {
          found = &c;
          break;
        }
      }
      if (!found) {
        std::string tried;
        for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + c.string();
        throw ScenarioError(path, i.Mark().line + 1, "include",
                            "cannot open '" + i.Scalar() + "' (tried " + tried + ")");
      }
      merged = Merge(merged,
                     LoadWithIncludes(found->string(), depth + 1, i.Mark().line + 1, path, state));
    }
    self.remove("include");
  }
  for (const auto& kv : self) Claim(kv.second, kv.first.Scalar(), path, state->sources);
  return Merge(merged, self);
}

// "tasks[2]" -> ("tasks", 2); "mass" -> ("mass", -1); a bad or huge index -> (seg, -2)
std::pair<std::string, int> SplitIndex(const std::string& seg) {
  const auto open = seg.find('[');
  if (open == std::string::npos) return {seg, -1};
  if (seg.back() != ']' || open == 0) return {seg, -2};
  const std::string digits = seg.substr(open + 1, seg.size() - open - 2);
  int index = -1;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || index < 0)
    return {seg, -2};
  return {seg.substr(0, open), index};
}

void ApplyOverride(YAML::Node root, const Override& o, int index, Sources* sources) {
  const std::string where = "--set " + o.key + "=" + o.value;
  // "--set duration=" is a mistake, not the default (leave the override out, or say null)
  if (o.value.find_first_not_of(" \t") == std::string::npos)
    throw ScenarioError(where, index, o.key, "empty value");
  YAML::Node value;
  try {
    value = ParseDocument(o.value, where, false);
  } catch (const ScenarioError& e) {
    throw ScenarioError(where, index, o.key, e.message());
  }
  std::vector<std::string> parts;
  std::stringstream ss(o.key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw ScenarioError(where, index, o.key, "empty key segment");
    parts.push_back(p);
  }
  // walk (and create) mappings; "name[i]" selects an existing list element
  YAML::Node cur = root;
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto [key, item] = SplitIndex(parts[i]);
    if (item == -2)
      throw ScenarioError(where, index, o.key,
                          "bad list index in '" + parts[i] + "' (want name[0], name[1], ...)");
    const bool last = i + 1 == parts.size();
    if (item < 0) {
      if (last) {
        cur[key] = value;
        break;
      }
      YAML::Node next = cur[key];
      if (next && !next.IsMap())
        throw ScenarioError(where, index, o.key, "'" + key + "' is not a mapping");
      if (!next) cur[key] = YAML::Node(YAML::NodeType::Map);
      cur.reset(cur[key]);
      continue;
    }
    YAML::Node list = cur[key];
    if (!list || !list.IsSequence() || item >= static_cast<int>(list.size()))
      throw ScenarioError(
          where, index, o.key,
          "'" + key + "' has no element " + std::to_string(item) +
              (list && list.IsSequence() ? " (it has " + std::to_string(list.size()) + ")"
                                         : " (not a list)"));
    if (last) {
      list[item] = value;
      break;
    }
    YAML::Node next = list[item];
    if (!next.IsMap())
      throw ScenarioError(where, index, o.key, "'" + parts[i] + "' is not a mapping");
    cur.reset(next);
  }
  sources->by_path[o.key] = where;
}

std::string FormatG(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// names become folder and file names (runs/<name>/, video.<camera>.mp4) and MJCF attributes
bool IsSafeName(const std::string& n) {
  if (n.empty() || n.size() > 100) return false;
  if (!std::isalnum(static_cast<unsigned char>(n[0])) && n[0] != '_') return false;
  for (char c : n)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return false;
  return true;
}

void CheckName(const Reader& r, const std::string& key, const std::string& name) {
  if (!IsSafeName(name))
    r.FailAt(key,
             "must be 1-100 letters, digits, '_', '-' or '.', starting with a letter, digit "
             "or '_' (it names files and folders), got '" +
                 name + "'");
}

// a file stem made safe for the default name: other characters become '_'
std::string SafeName(std::string stem) {
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  if (stem.empty() || stem[0] == '.' || stem[0] == '-') stem = "_" + stem;
  return stem.substr(0, 100);
}

// the controller runs every n-th physics step, n whole: otherwise the rate that runs is not the
// rate the scenario (and its resolved copy) says
void CheckControlRate(const Reader& r, double rate, double timestep) {
  const double physics = 1.0 / timestep;
  const double n = physics / rate;
  const double whole = std::round(n);
  if (whole >= 1 && std::abs(n - whole) <= 1e-6 * n) return;
  std::set<int> steps;  // whole step counts around n
  for (double k = std::floor(n) - 1; k <= std::ceil(n) + 1; ++k)
    if (k >= 1 && k < 1e6) steps.insert(static_cast<int>(k));
  if (steps.empty()) steps.insert(1);
  std::string near;
  for (int k : steps)
    near += (near.empty() ? "" : ", ") + FormatG(physics / k) +
            (k == 1 ? " Hz (every step)" : " Hz (every " + std::to_string(k) + " steps)");
  r.FailAt("control_rate", "must divide the physics rate " + FormatG(physics) +
                               " Hz (1/physics.timestep) into whole steps, got " + FormatG(rate) +
                               " Hz (" + FormatG(n) + " steps); possible rates near it: " + near);
}

std::string ResolveModelFile(const Reader& r, const std::string& key, const std::string& given) {
  std::vector<fs::path> candidates;
  if (fs::path(given).is_absolute()) {
    candidates.push_back(given);
  } else {
    candidates.push_back(fs::path(r.file()).parent_path() / given);
    candidates.push_back(fs::path(INHAND_MODELS_DIR) / given);
    candidates.push_back(fs::path(INHAND_MODELS_DIR).parent_path() / given);
  }
  for (const auto& c : candidates)
    if (fs::is_regular_file(c)) return fs::absolute(c).lexically_normal().string();
  r.FailAt(key, "file not found: '" + given + "' (looked beside the scenario and in " +
                    std::string(INHAND_MODELS_DIR) + ")");
}

// the hand URDF must be one this workbench can use, said at the key (urdfdom's console messages
// silenced: they name neither the file nor the key)
void CheckHandUrdf(const Reader& r, const std::string& key, const std::string& path) {
  std::error_code ec;
  if (fs::file_size(path, ec) > (64u << 20)) r.FailAt(key, "'" + path + "' is larger than 64 MiB");
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  try {
    HandModel::FromUrdfString(ss.str(), path);
  } catch (const std::exception& e) {
    console_bridge::setLogLevel(level);
    r.FailAt(key, std::string("not a usable hand URDF: ") + e.what());
  }
  console_bridge::setLogLevel(level);
}

void ReadPhysics(const Reader& r, PhysicsSpec* p) {
  p->timestep = r.Double("timestep", p->timestep, Range::Closed(1e-5, 0.01));
  p->integrator = r.Choice("integrator", p->integrator, {"euler", "implicit", "rk4"});
  p->cone = r.Choice("cone", p->cone, {"pyramidal", "elliptic"});
  p->impratio = r.Double("impratio", p->impratio, Range::Closed(1, 100));
  p->iterations = r.Int("iterations", p->iterations, Range::Closed(1, 10000));
  p->noslip_iterations = r.Int("noslip_iterations", p->noslip_iterations, Range::Closed(0, 1000));
  p->gravity = r.Vector3("gravity", p->gravity, Range::Closed(-100, 100));
  r.Finish();
}

void ReadHand(const Reader& r, HandSpec* h) {
  h->urdf = ResolveModelFile(r, "urdf", r.String("urdf", "hand/inhand_hand.urdf"));
  CheckHandUrdf(r, "urdf", h->urdf);
  h->q_initial = r.JointMap("initial_q", JointVector::Zero());
  h->kp = r.Double("kp", h->kp, Range::OpenClosed(0, 1000));
  h->damping = r.Double("damping", h->damping, Range::Closed(0, 100));
  h->armature = r.Double("armature", h->armature, Range::Closed(0, 1));
  h->friction = r.Double("friction", h->friction, Range::OpenClosed(0, 10));
  h->pad_condim = r.Int("pad_condim", h->pad_condim, Range::Closed(3, 6));
  if (h->pad_condim == 5) r.FailAt("pad_condim", "must be 3, 4 or 6");
  h->pad_timeconst = r.Double("pad_timeconst", h->pad_timeconst, Range::Closed(0.001, 1.0));
  h->tactile_threshold = r.Double("tactile_threshold", h->tactile_threshold, Range::Closed(0, 10));
  r.Finish();
}

void ReadObject(const Reader& r, ObjectSpec* o) {
  o->shape = r.Choice("shape", o->shape, {"sphere", "cylinder", "ellipsoid", "capsule", "box"});
  const Range len = Range::OpenClosed(0, 0.5);
  if (o->shape == "sphere") {
    o->size = Vec3(r.Double("radius", 0.025, len), 0, 0);
  } else if (o->shape == "cylinder" || o->shape == "capsule") {
    o->size = Vec3(r.Double("radius", 0.025, len), r.Double("height", 0.09, len) / 2, 0);
  } else if (o->shape == "ellipsoid") {
    o->size = r.Vector3("semi_axes", Vec3(0.03, 0.025, 0.022), len);
  } else {
    o->size = r.Vector3("size", Vec3(0.04, 0.04, 0.04), len) / 2;
  }
  o->mass = r.Double("mass", o->mass, Range::OpenClosed(0, 10));
  o->friction = r.Vector3("friction", o->friction, Range::Closed(0, 10));
  if (o->friction.x() <= 0) r.FailAt("friction", "sliding friction must be > 0");
  o->position = r.Vector3("position", o->position, Range::Closed(-1, 1));
  o->rpy = r.Vector3("rpy", o->rpy, Range::Closed(-7, 7));
  const Reader h = r.MapOr("human");
  o->human.holds = h.Bool("holds", o->human.holds);
  o->human.release_time = h.Double("release_time", o->human.release_time, Range::Closed(-1, 1e6));
  o->human.release_on_request = h.Bool("release_on_request", o->human.release_on_request);
  o->human.release_delay = h.Double("release_delay", o->human.release_delay, Range::Closed(0, 60));
  h.Finish();
  for (const Reader& d : r.MapList("disturbances")) {
    DisturbanceSpec s;
    s.time = d.RequiredDouble("time", Range::Closed(0, 3600));
    s.duration = d.Double("duration", s.duration, Range::OpenClosed(0, 10));
    s.force = d.Vector3("force", s.force, Range::Closed(-1000, 1000));
    s.torque = d.Vector3("torque", s.torque, Range::Closed(-100, 100));
    d.Finish();
    o->disturbances.push_back(s);
  }
  r.Finish();
}

void ReadNoise(const Reader& r, NoiseSpec* n) {
  const Reader v = r.MapOr("vision");
  n->vision_position_sigma =
      v.Double("position_sigma", n->vision_position_sigma, Range::Closed(0, 0.1));
  n->vision_orientation_sigma =
      v.Double("orientation_sigma", n->vision_orientation_sigma, Range::Closed(0, 1));
  n->vision_rate = v.Double("rate", n->vision_rate, Range::OpenClosed(0, 10000));
  v.Finish();
  const Reader t = r.MapOr("tactile");
  n->tactile_point_sigma = t.Double("point_sigma", n->tactile_point_sigma, Range::Closed(0, 0.05));
  n->tactile_force_sigma = t.Double("force_sigma", n->tactile_force_sigma, Range::Closed(0, 10));
  t.Finish();
  const Reader j = r.MapOr("joints");
  n->joint_sigma = j.Double("sigma", n->joint_sigma, Range::Closed(0, 0.5));
  j.Finish();
  r.Finish();
}

void ReadOutputs(const Reader& r, const std::vector<CameraSpec>& cams, double duration,
                 OutputSpec* o) {
  o->video = r.Bool("video", o->video);
  o->width = r.Int("width", o->width, Range::Closed(16, 4096));
  o->height = r.Int("height", o->height, Range::Closed(16, 4096));
  if (o->width % 2 || o->height % 2)
    r.FailAt(o->width % 2 ? "width" : "height", "must be even (H.264 yuv420p)");
  o->fps = r.Double("fps", o->fps, Range::OpenClosed(0, 240));
  if (o->video && o->fps * duration > kMaxVideoFrames)
    r.FailAt("fps", FormatG(o->fps) + " fps for " + FormatG(duration) + " s is " +
                        FormatG(o->fps * duration) + " video frames, more than the limit of " +
                        FormatG(kMaxVideoFrames));
  o->camera = r.String("camera", o->camera);
  bool known = false;
  for (const auto& c : cams) known |= c.name == o->camera;
  if (!known) r.FailAt("camera", "no camera named '" + o->camera + "' in cameras");
  o->frames_png = r.Bool("frames_png", o->frames_png);
  o->figures = r.Bool("figures", o->figures);
  o->overlays = r.Bool("overlays", o->overlays);
  o->force_scale = r.Double("force_scale", o->force_scale, Range::OpenClosed(0, 1));
  o->min_arrow_length = r.Double("min_arrow_length", o->min_arrow_length, Range::Closed(0, 0.2));
  o->storyboard = r.Bool("storyboard", o->storyboard);
  o->trace_decimation = r.Int("trace_decimation", o->trace_decimation, Range::Closed(1, 100000));
  r.Finish();
}

}  // namespace

int Scenario::steps_per_control() const {
  return std::max(1, static_cast<int>(std::lround(1.0 / (control_rate * physics.timestep))));
}

std::string Scenario::ResolvedYaml() const {
  YAML::Emitter out;
  out << *resolved;
  return std::string("# resolved scenario (defaults and overrides applied) of ") + file + "\n" +
         out.c_str() + "\n";
}

Override ParseOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--set expects key.path=value, got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides) {
  auto sources = std::make_shared<Sources>();
  sources->main_file = path;
  IncludeState state{sources.get()};
  YAML::Node root = LoadWithIncludes(path, 0, 0, "", &state);
  for (size_t i = 0; i < overrides.size(); ++i)
    ApplyOverride(root, overrides[i], static_cast<int>(i + 1), sources.get());

  Scenario s;
  s.file = path;
  s.resolved = std::make_shared<YAML::Node>(YAML::NodeType::Map);
  const Reader r(root, "", sources, s.resolved);
  s.name = r.String("name", SafeName(fs::path(path).stem().string()));
  CheckName(r, "name", s.name);
  s.description = r.String("description", "");
  s.seed = static_cast<uint64_t>(r.Int("seed", 1, Range::Closed(0, 2147483647)));
  s.duration = r.Double("duration", s.duration, Range::OpenClosed(0, 3600));
  s.control_rate = r.Double("control_rate", s.control_rate, Range::OpenClosed(0, 10000));
  ReadPhysics(r.MapOr("physics"), &s.physics);
  CheckControlRate(r, s.control_rate, s.physics.timestep);
  const double steps = s.duration / s.physics.timestep;
  if (steps > kMaxPhysicsSteps)
    r.FailAt("duration", FormatG(s.duration) + " s at physics.timestep " +
                             FormatG(s.physics.timestep) + " s is " + FormatG(steps) +
                             " physics steps, more than the limit of " + FormatG(kMaxPhysicsSteps));
  ReadHand(r.MapOr("hand"), &s.hand);
  ReadObject(r.MapOr("object"), &s.object);
  ReadNoise(r.MapOr("noise"), &s.noise);
  for (const Reader& c : r.MapList("cameras")) {
    CameraSpec cam;
    cam.name = c.RequiredString("name");
    CheckName(c, "name", cam.name);
    cam.position = c.Vector3("position", cam.position, Range::Closed(-10, 10));
    cam.lookat = c.Vector3("lookat", cam.lookat, Range::Closed(-10, 10));
    cam.fovy = c.Double("fovy", cam.fovy, Range::OpenClosed(0, 170));
    c.Finish();
    for (const auto& other : s.cameras)
      if (other.name == cam.name) c.FailAt("name", "duplicate camera name '" + cam.name + "'");
    s.cameras.push_back(cam);
  }
  if (s.cameras.empty()) {
    s.cameras.push_back(CameraSpec{"front", {0.32, 0.22, 0.16}, {0.07, 0.0, 0.03}, 45.0});
    s.cameras.push_back(CameraSpec{"side", {0.10, -0.35, 0.10}, {0.07, 0.0, 0.03}, 45.0});
  }
  ReadOutputs(r.MapOr("outputs"), s.cameras, s.duration, &s.outputs);
  s.controller = r.MapOr("controller");
  r.Finish();
  return s;
}

}  // namespace inhand::scenario
