#include "core/scenario/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace inhand::scenario {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxIncludeDepth = 8;

// records, for every key path of `node`, that it came from `file`
void Claim(const YAML::Node& node, const std::string& path, const std::string& file,
           Sources* sources) {
  sources->by_path[path] = file;
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      Claim(kv.second, path.empty() ? key : path + "." + key, file, sources);
    }
  }
}

// overlay wins; maps merge key by key, everything else is replaced
YAML::Node Merge(const YAML::Node& base, const YAML::Node& overlay) {
  if (!base.IsMap() || !overlay.IsMap()) return overlay;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) out[kv.first.as<std::string>()] = kv.second;
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    if (out[key] && out[key].IsMap() && kv.second.IsMap()) {
      out[key] = Merge(out[key], kv.second);
    } else {
      out[key] = kv.second;
    }
  }
  return out;
}

YAML::Node LoadFile(const std::string& path, int line_of_include, const std::string& includer) {
  std::ifstream in(path);
  if (!in) {
    if (includer.empty()) throw ScenarioError(path, 0, "", "cannot open scenario file");
    throw ScenarioError(includer, line_of_include, "include", "cannot open '" + path + "'");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    YAML::Node n = YAML::Load(ss.str());
    if (n.IsNull()) return YAML::Node(YAML::NodeType::Map);
    if (!n.IsMap()) throw ScenarioError(path, n.Mark().line + 1, "", "must be a mapping of keys");
    return n;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
}

// the file's own keys over its includes, recursively; `sources` learns where each key is from
YAML::Node LoadWithIncludes(const std::string& path, int depth, int line, const std::string& from,
                            Sources* sources) {
  if (depth > kMaxIncludeDepth)
    throw ScenarioError(from, line, "include", "includes nested too deep (a cycle?)");
  YAML::Node self = LoadFile(path, line, from);
  YAML::Node merged(YAML::NodeType::Map);
  Sources own;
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
      if (!i.IsScalar())
        throw ScenarioError(path, i.Mark().line + 1, "include", "must be a file name");
      const fs::path p = fs::path(path).parent_path() / i.as<std::string>();
      merged = Merge(merged, LoadWithIncludes(p.lexically_normal().string(), depth + 1,
                                              i.Mark().line + 1, path, sources));
    }
    self.remove("include");
  }
  for (const auto& kv : self) Claim(kv.second, kv.first.as<std::string>(), path, sources);
  return Merge(merged, self);
}

// "tasks[2]" -> ("tasks", 2); "mass" -> ("mass", -1)
std::pair<std::string, int> SplitIndex(const std::string& seg) {
  const auto open = seg.find('[');
  if (open == std::string::npos || seg.back() != ']') return {seg, -1};
  const std::string digits = seg.substr(open + 1, seg.size() - open - 2);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
    return {seg, -2};
  return {seg.substr(0, open), std::stoi(digits)};
}

void ApplyOverride(YAML::Node root, const Override& o, int index, Sources* sources) {
  const std::string where = "--set " + o.key + "=" + o.value;
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(where, index, o.key, "malformed value: " + e.msg);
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
      throw ScenarioError(where, index, o.key, "bad list index in '" + parts[i] + "'");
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
      throw ScenarioError(where, index, o.key,
                          "'" + key + "' has no element " + std::to_string(item));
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

void ReadPhysics(const Reader& r, PhysicsSpec* p) {
  p->timestep = r.Double("timestep", p->timestep, Range::OpenClosed(0, 0.01));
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
    s.time = d.RequiredDouble("time", Range::NonNegative());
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

void ReadOutputs(const Reader& r, const std::vector<CameraSpec>& cams, OutputSpec* o) {
  o->video = r.Bool("video", o->video);
  o->width = r.Int("width", o->width, Range::Closed(16, 4096));
  o->height = r.Int("height", o->height, Range::Closed(16, 4096));
  if (o->width % 2 || o->height % 2)
    r.FailAt(o->width % 2 ? "width" : "height", "must be even (H.264 yuv420p)");
  o->fps = r.Double("fps", o->fps, Range::OpenClosed(0, 240));
  o->camera = r.String("camera", o->camera);
  bool known = false;
  for (const auto& c : cams) known |= c.name == o->camera;
  if (!known) r.FailAt("camera", "no camera named '" + o->camera + "' in cameras");
  o->frames_png = r.Bool("frames_png", o->frames_png);
  o->figures = r.Bool("figures", o->figures);
  o->overlays = r.Bool("overlays", o->overlays);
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
  YAML::Node root = LoadWithIncludes(path, 0, 0, "", sources.get());
  for (size_t i = 0; i < overrides.size(); ++i)
    ApplyOverride(root, overrides[i], static_cast<int>(i + 1), sources.get());

  Scenario s;
  s.file = path;
  s.resolved = std::make_shared<YAML::Node>(YAML::NodeType::Map);
  const Reader r(root, "", sources, s.resolved);
  s.name = r.String("name", fs::path(path).stem().string());
  s.description = r.String("description", "");
  s.seed = static_cast<uint64_t>(r.Int("seed", 1, Range::Closed(0, 2147483647)));
  s.duration = r.Double("duration", s.duration, Range::OpenClosed(0, 3600));
  s.control_rate = r.Double("control_rate", s.control_rate, Range::OpenClosed(0, 10000));
  ReadPhysics(r.MapOr("physics"), &s.physics);
  if (s.control_rate * s.physics.timestep > 1.0 + 1e-9)
    r.FailAt("control_rate", "faster than the physics rate 1/physics.timestep");
  ReadHand(r.MapOr("hand"), &s.hand);
  ReadObject(r.MapOr("object"), &s.object);
  ReadNoise(r.MapOr("noise"), &s.noise);
  for (const Reader& c : r.MapList("cameras")) {
    CameraSpec cam;
    cam.name = c.RequiredString("name");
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
  ReadOutputs(r.MapOr("outputs"), s.cameras, &s.outputs);
  s.controller = r.MapOr("controller");
  r.Finish();
  return s;
}

}  // namespace inhand::scenario
