#include "core/scenario/scenario.h"

#include <console_bridge/console.h>

#include <algorithm>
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
#include "core/scenario/archive.h"
#include "core/scenario/document.h"

namespace inhand::scenario {
namespace fs = std::filesystem;

// names become folder and file names (runs/<name>/, video.<camera>.mp4) and MJCF attributes
bool IsSafeName(const std::string& n) {
  if (n.empty() || n.size() > 100) return false;
  if (!std::isalnum(static_cast<unsigned char>(n[0])) && n[0] != '_') return false;
  for (char c : n)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return false;
  return true;
}

std::string SafeNameRule() {
  return "must be 1-100 letters, digits, '_', '-' or '.', starting with a letter, digit or '_' "
         "(it names files and folders)";
}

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

void CheckName(const Reader& r, const std::string& key, const std::string& name) {
  if (!IsSafeName(name)) r.FailAt(key, SafeNameRule() + ", got '" + name + "'");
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

void VisitPhysics(Archive& a, PhysicsSpec* p) {
  a.Visit("timestep", &p->timestep, Range::Closed(1e-5, 0.01));
  a.Choice("integrator", &p->integrator, {"euler", "implicit", "rk4"});
  a.Choice("cone", &p->cone, {"pyramidal", "elliptic"});
  a.Visit("impratio", &p->impratio, Range::Closed(1, 100));
  a.Visit("iterations", &p->iterations, Range::Closed(1, 10000));
  a.Visit("noslip_iterations", &p->noslip_iterations, Range::Closed(0, 1000));
  a.Visit("gravity", &p->gravity, Range::Closed(-100, 100));
  a.Visit("njmax", &p->njmax, Range::Closed(10, 100000));
  a.Visit("nconmax", &p->nconmax, Range::Closed(10, 100000));
}

void VisitHand(Archive& a, HandSpec* h) {
  // written relative to the models folder when it is in there (a run folder moves with it)
  const std::string models = fs::path(INHAND_MODELS_DIR).lexically_normal().string() + "/";
  std::string urdf = h->urdf.rfind(models, 0) == 0 ? h->urdf.substr(models.size()) : h->urdf;
  a.Visit("urdf", &urdf);
  if (a.reading()) {
    h->urdf = ResolveModelFile(a.in(), "urdf", urdf);
    CheckHandUrdf(a.in(), "urdf", h->urdf);
  }
  a.Visit("initial_q", &h->q_initial);
  a.Visit("kp", &h->kp, Range::OpenClosed(0, 1000));
  a.Visit("damping", &h->damping, Range::Closed(0, 100));
  a.Visit("armature", &h->armature, Range::Closed(0, 1));
  a.Visit("friction", &h->friction, Range::OpenClosed(0, 10));
  a.Visit("link_friction", &h->link_friction, Range::OpenClosed(0, 10));
  a.Visit("link_timeconst", &h->link_timeconst, Range::Closed(0.001, 1.0));
  a.Visit("pad_condim", &h->pad_condim, Range::Closed(3, 6));
  if (h->pad_condim == 5) a.FailAt("pad_condim", "must be 3, 4 or 6");
  a.Visit("pad_torsional", &h->pad_torsional, Range::Closed(0, 0.05));
  a.Visit("pad_timeconst", &h->pad_timeconst, Range::Closed(0.001, 1.0));
  a.Visit("pad_solimp", &h->pad_solimp, Range::Closed(0, 1));
  if (!(h->pad_solimp.x() < 1 && h->pad_solimp.y() < 1 && h->pad_solimp.z() > 0))
    a.FailAt("pad_solimp", "dmin and dmax must be < 1 and the width > 0");
  a.Visit("tactile_threshold", &h->tactile_threshold, Range::Closed(0, 10));
}

void VisitObject(Archive& a, ObjectSpec* o) {
  a.Choice("shape", &o->shape,
           {"sphere", "cylinder", "ellipsoid", "capsule", "box", "rounded_box"});
  const Range len = Range::OpenClosed(0, 0.5);
  if (o->shape == "sphere") {
    a.Visit("radius", &o->radius, len);
  } else if (o->shape == "cylinder" || o->shape == "capsule") {
    a.Visit("radius", &o->radius, len);
    a.Visit("height", &o->height, len);
  } else if (o->shape == "ellipsoid") {
    a.Visit("semi_axes", &o->semi_axes, len);
  } else {
    a.Visit("size", &o->box_size, len);
  }
  if (o->shape == "rounded_box") {
    a.Visit("edge_radius", &o->edge_radius, len);
    if (o->edge_radius >= o->box_size.minCoeff() / 2)
      a.FailAt("edge_radius", "must be less than half the smallest side");
  }
  a.Visit("mass", &o->mass, Range::OpenClosed(0, 10));
  a.Visit("friction", &o->friction, Range::Closed(0, 10));
  if (o->friction.x() <= 0) a.FailAt("friction", "sliding friction must be > 0");
  a.Visit("timeconst", &o->timeconst, Range::Closed(0.001, 1.0));
  a.Visit("position", &o->position, Range::Closed(-1, 1));
  a.Visit("rpy", &o->rpy, Range::Closed(-7, 7));
  a.Map("human", [&](Archive& h) {
    h.Visit("holds", &o->human.holds);
    h.Visit("release_time", &o->human.release_time, Range::Closed(-1, 1e6));
    h.Visit("release_on_request", &o->human.release_on_request);
    h.Visit("release_delay", &o->human.release_delay, Range::Closed(0, 60));
    h.Visit("weld_timeconst", &o->human.weld_timeconst, Range::Closed(0.001, 1.0));
  });
  a.List("disturbances", &o->disturbances, [](Archive& d, DisturbanceSpec* s) {
    d.Require("time", "a number");
    d.Visit("time", &s->time, Range::Closed(0, 3600));
    d.Visit("duration", &s->duration, Range::OpenClosed(0, 10));
    d.Visit("force", &s->force, Range::Closed(-1000, 1000));
    d.Visit("torque", &s->torque, Range::Closed(-100, 100));
  });
}

void VisitNoise(Archive& a, NoiseSpec* n) {
  a.Map("vision", [&](Archive& v) {
    v.VisitPerAxis("position_sigma", &n->vision_position_sigma, Range::Closed(0, 0.1));
    v.VisitPerAxis("orientation_sigma", &n->vision_orientation_sigma, Range::Closed(0, 1));
    v.Visit("rate", &n->vision_rate, Range::OpenClosed(0, 10000));
  });
  a.Map("tactile", [&](Archive& t) {
    t.Visit("point_sigma", &n->tactile_point_sigma, Range::Closed(0, 0.05));
    t.Visit("force_sigma", &n->tactile_force_sigma, Range::Closed(0, 10));
  });
  a.Map("joints", [&](Archive& j) { j.Visit("sigma", &n->joint_sigma, Range::Closed(0, 0.5)); });
}

void VisitCamera(Archive& a, CameraSpec* c) {
  a.Require("name", "a string");
  a.Visit("name", &c->name);
  if (a.reading()) CheckName(a.in(), "name", c->name);
  a.Visit("position", &c->position, Range::Closed(-10, 10));
  a.Visit("lookat", &c->lookat, Range::Closed(-10, 10));
  a.Visit("fovy", &c->fovy, Range::OpenClosed(0, 170));
}

void VisitOutputs(Archive& a, const std::vector<CameraSpec>& cams, double duration, OutputSpec* o) {
  a.Visit("video", &o->video);
  a.Visit("width", &o->width, Range::Closed(16, 4096));
  a.Visit("height", &o->height, Range::Closed(16, 4096));
  if (o->width % 2 || o->height % 2)
    a.FailAt(o->width % 2 ? "width" : "height", "must be even (H.264 yuv420p)");
  a.Visit("fps", &o->fps, Range::OpenClosed(0, 240));
  if (o->video && o->fps * duration > kMaxVideoFrames)
    a.FailAt("fps", FormatG(o->fps) + " fps for " + FormatG(duration) + " s is " +
                        FormatG(o->fps * duration) + " video frames, more than the limit of " +
                        FormatG(kMaxVideoFrames));
  a.Visit("camera", &o->camera);
  bool known = false;
  for (const auto& c : cams) known |= c.name == o->camera;
  if (!known) a.FailAt("camera", "no camera named '" + o->camera + "' in cameras");
  a.Visit("frames_png", &o->frames_png);
  a.Visit("figures", &o->figures);
  a.Visit("overlays", &o->overlays);
  a.Visit("force_scale", &o->force_scale, Range::OpenClosed(0, 1));
  a.Visit("min_arrow_length", &o->min_arrow_length, Range::Closed(0, 0.2));
  a.Visit("desired_forces", &o->desired_forces);
  a.Visit("storyboard", &o->storyboard);
  a.Visit("trace_decimation", &o->trace_decimation, Range::Closed(1, 100000));
}

// the whole scenario; reading starts from the defaults (and the name from the file's)
void VisitScenario(Archive& a, Scenario* s) {
  a.Visit("name", &s->name);
  if (a.reading()) CheckName(a.in(), "name", s->name);
  a.Visit("description", &s->description);
  int seed = static_cast<int>(s->seed);
  a.Visit("seed", &seed, Range::Closed(0, 2147483647));
  s->seed = static_cast<uint64_t>(seed);
  a.Visit("duration", &s->duration, Range::OpenClosed(0, 3600));
  // at least 1 Hz: a slower controller would count its period in more physics steps than an int
  // holds, and run at another rate than the scenario says
  a.Visit("control_rate", &s->control_rate, Range::Closed(1, 10000));
  a.Map("physics", [&](Archive& p) { VisitPhysics(p, &s->physics); });
  if (a.reading()) {
    CheckControlRate(a.in(), s->control_rate, s->physics.timestep);
    const double steps = s->duration / s->physics.timestep;
    if (steps > kMaxPhysicsSteps)
      a.FailAt("duration", FormatG(s->duration) + " s at physics.timestep " +
                               FormatG(s->physics.timestep) + " s is " + FormatG(steps) +
                               " physics steps, more than the limit of " +
                               FormatG(kMaxPhysicsSteps));
  }
  a.Map("hand", [&](Archive& h) { VisitHand(h, &s->hand); });
  a.Map("object", [&](Archive& o) { VisitObject(o, &s->object); });
  a.Map("noise", [&](Archive& n) { VisitNoise(n, &s->noise); });
  a.List("cameras", &s->cameras, VisitCamera);
  if (s->cameras.empty()) s->cameras = Scenario().cameras;  // `cameras: []`: the defaults
  if (a.reading()) {
    const auto list = a.in().MapList("cameras");
    for (size_t i = 0; i < s->cameras.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (s->cameras[j].name == s->cameras[i].name)
          list[i].FailAt("name", "duplicate camera name '" + s->cameras[i].name + "'");
  }
  a.Map("outputs", [&](Archive& o) { VisitOutputs(o, s->cameras, s->duration, &s->outputs); });
  // a block without a type is not checked further: the scenario cannot run (BuildController
  // says why), but it loads
  if (a.reading()) {
    Archive c(a.in().MapOr("controller"));
    VisitController(c, &s->controller);
    if (!s->controller.type.empty()) c.Finish();
  } else if (!s->controller.type.empty()) {
    a.Map("controller", [&](Archive& c) { VisitController(c, &s->controller); });
  }
}

}  // namespace

Vec3 ObjectSpec::size() const {
  if (shape == "sphere") return Vec3(radius, 0, 0);
  if (shape == "cylinder" || shape == "capsule") return Vec3(radius, height / 2, 0);
  if (shape == "ellipsoid") return semi_axes;
  return box_size / 2;
}

int Scenario::steps_per_control() const {
  return std::max(1, static_cast<int>(std::lround(1.0 / (control_rate * physics.timestep))));
}

double Scenario::PadTorsionalFriction() const {
  return hand.pad_torsional * std::max(hand.friction, object.friction.x());
}

std::string Scenario::ResolvedYaml() const {
  YAML::Node root(YAML::NodeType::Map);
  Archive a(root);
  Scenario copy = *this;
  VisitScenario(a, &copy);
  YAML::Emitter out;
  out << root;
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
  s.name = SafeName(fs::path(path).stem().string());
  Archive a(Reader(root, "", sources, nullptr));
  VisitScenario(a, &s);
  a.Finish();
  return s;
}

}  // namespace inhand::scenario
