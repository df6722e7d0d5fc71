#include "core/scenario/controller_yaml.h"

#include "core/task/joint_grasp.h"
#include "core/task/manipulation_controller.h"

namespace inhand::scenario {
namespace {

std::unique_ptr<Controller> BuildJointGrasp(const Reader& r, const HandModel& model) {
  JointGraspConfig c;
  c.q_close = r.JointMap("q_close", c.q_close);
  c.close_speed = r.Double("close_speed", c.close_speed, Range::OpenClosed(0, 20));
  c.grip_force = r.Double("grip_force", c.grip_force, Range::OpenClosed(0, 50));
  c.force_gain = r.Double("force_gain", c.force_gain, Range::Closed(0, 100));
  c.damping = r.Double("damping", c.damping, Range::OpenClosed(0, 1));
  c.stable_tolerance = r.Double("stable_tolerance", c.stable_tolerance, Range::OpenClosed(0, 10));
  c.stable_time = r.Double("stable_time", c.stable_time, Range::Closed(0, 60));
  r.Finish();
  return std::make_unique<JointGrasp>(c, model);
}

// keys of a per-finger mapping must be finger letters of this hand
void CheckFingerKeys(const Reader& m) {
  if (!m.node().IsMap()) return;
  for (const auto& kv : m.node()) {
    const std::string k = kv.first.as<std::string>();
    Finger f;
    if (k.size() != 1 || !FingerFromLetter(k[0], &f))
      m.FailAt(k, "'" + k + "' is not a finger of this hand (T, F, M, R)");
  }
}

std::set<Finger> ReadFingerSet(const Reader& r, const std::string& key) {
  std::set<Finger> out;
  for (const std::string& s : r.Strings(key, {"T", "F", "M", "R"})) {
    Finger f;
    if (s.size() != 1 || !FingerFromLetter(s[0], &f))
      r.FailAt(key, "'" + s + "' is not a finger of this hand (T, F, M, R)");
    out.insert(f);
  }
  if (out.empty()) r.FailAt(key, "needs at least one finger");
  return out;
}

FIstate ReadFIstate(const Reader& r, const std::string& key, const FIstate& fallback) {
  const Reader m = r.MapOr(key);
  FIstate s;
  s.in_contact = m.Bool("contact", fallback.in_contact);
  const std::string role =
      m.Choice("role", std::string(RoleName(fallback.role)), {"free", "grip", "explore"});
  s.role = role == "free"   ? FingerRole::kFree
           : role == "grip" ? FingerRole::kGrip
                            : FingerRole::kExplore;
  m.Finish();
  return s;
}

std::vector<MotionWaypoint> ReadMotion(const Reader& r, Interpolation* interpolation) {
  *interpolation = r.Choice("interpolation", "min_jerk", {"min_jerk", "linear"}) == "linear"
                       ? Interpolation::kLinear
                       : Interpolation::kMinimumJerk;
  std::vector<MotionWaypoint> out;
  for (const Reader& w : r.MapList("motion")) {
    MotionWaypoint m;
    m.rotation = w.Vector3("rotation", Vec3::Zero(), Range::Closed(-100, 100));
    m.translation = w.Vector3("translation", Vec3::Zero(), Range::Closed(-0.1, 0.1));
    m.duration = w.RequiredDouble("duration", Range::OpenClosed(0, 600));
    w.Finish();
    out.push_back(m);
  }
  return out;
}

PTask ReadPTask(const Reader& r) {
  PTask p;
  p.name = r.String("name", "");
  if (!r.Has("primitive"))
    r.FailAt("primitive", "missing (one of none, position, composite, hybrid)");
  const std::string prim = r.Choice("primitive", "", {"none", "position", "composite", "hybrid"});
  PrimitiveFromName(prim, &p.primitive);
  p.entry = ReadFIstate(r, "entry", FIstate{});
  if (r.Has("until")) {
    const std::string until =
        r.Choice("until", "",
                 {"contact", "lost_contact", "reached", "force_settled", "motion_done", "time"});
    TransitionFromName(until, &p.transition);
  }
  p.output = ReadFIstate(r, "output", NaturalOutput(p.primitive, p.transition, p.entry));
  p.duration = r.Double("duration", 0.0, Range::Closed(0, 600));
  p.absolute = r.Has("point");
  p.point = p.absolute ? r.Vector3("point", Vec3::Zero(), Range::Closed(-0.5, 0.5))
                       : r.Vector3("offset", Vec3::Zero(), Range::Closed(-0.2, 0.2));
  p.force = r.Double("force", -1.0, Range::Closed(-1, 50));
  p.manipulating = r.Bool("manipulating", false);
  r.Finish();
  return p;
}

CTask ReadCTask(const Reader& r) {
  CTask t;
  t.name = r.String("name", "");
  t.motion = ReadMotion(r, &t.interpolation);
  const Reader fingers = r.Map("fingers");
  CheckFingerKeys(fingers);
  std::array<std::vector<Reader>, kNumFingers> where;
  for (Finger f : kAllFingers) {
    where[Index(f)] = fingers.MapList(std::string(1, Letter(f)));
    for (const Reader& p : where[Index(f)]) t.fingers[Index(f)].push_back(ReadPTask(p));
  }
  fingers.Finish();
  std::array<FIstate, kNumFingers> initial;
  initial.fill(FIstate{true, FingerRole::kGrip});
  if (const auto issue = Validate(t, initial)) {
    if (issue->finger < 0) r.FailAt(issue->key, issue->message);
    where[issue->finger][issue->index].FailAt(issue->key, issue->message);
  }
  return t;
}

TaskSpec ReadTask(const Reader& r) {
  TaskSpec s;
  if (!r.Has("type")) r.FailAt("type", "missing (one of hold, manipulate, regrasp, rotate, ctask)");
  const std::string type =
      r.Choice("type", "", {"hold", "manipulate", "regrasp", "rotate", "ctask"});
  bool rotate = false;
  if (type == "hold") {
    HoldTask h;
    s.name = r.String("name", "hold");
    h.duration = r.Double("duration", h.duration, Range::Closed(0, 600));
    s.task = h;
  } else if (type == "manipulate") {
    ManipulateTask m;
    s.name = r.String("name", "manipulate");
    m.motion = ReadMotion(r, &m.interpolation);
    if (m.motion.empty()) r.FailAt("motion", "missing (a list of waypoints is required)");
    m.fingers = ReadFingerSet(r, "fingers");
    m.settle = r.Double("settle", m.settle, Range::Closed(0, 60));
    s.task = m;
  } else if (type == "regrasp") {
    RegraspTask g;
    s.name = r.String("name", "regrasp");
    g.regrasp.cycles = r.Int("cycles", g.regrasp.cycles, Range::Closed(1, 1000));
    g.regrasp.rotate_in_s1 = r.Bool("rotate_in_s1", g.regrasp.rotate_in_s1);
    g.step_rotation = r.Vector3("step_rotation", g.step_rotation, Range::Closed(-1, 1));
    g.step_duration = r.Double("step_duration", g.step_duration, Range::OpenClosed(0, 60));
    g.action_timeout = r.Double("action_timeout", g.action_timeout, Range::OpenClosed(0, 60));
    s.task = g;
  } else if (type == "rotate") {
    // the finger gait derived from the commanded rotation (core/task/gait_plan.h)
    RegraspTask g;
    g.rotate = rotate = true;
    s.name = r.String("name", "rotate");
    if (!r.Has("axis")) r.FailAt("axis", "missing (the rotation axis, palm frame)");
    g.command.axis = r.Vector3("axis", Vec3::UnitX(), Range::Closed(-1e3, 1e3));
    if (!(g.command.axis.norm() > 1e-9)) r.FailAt("axis", "must not be zero");
    g.command.angle = r.Double("angle", g.command.angle, Range::Closed(-1000, 1000));
    if (g.command.angle == 0) r.FailAt("angle", "must not be zero");
    g.command.rate = r.Double("rate", g.command.rate, Range::OpenClosed(0, 10));
    g.action_timeout = r.Double("action_timeout", g.action_timeout, Range::OpenClosed(0, 60));
    s.task = g;
  } else {
    CTask c = ReadCTask(r);
    s.name = c.name.empty() ? "ctask" : c.name;
    s.task = std::move(c);
  }
  // default: the task's nominal time plus a margin (in the resolved file; a rotate task's
  // is known once its gait is planned)
  if (!rotate || r.Has("timeout"))
    s.timeout = r.Double("timeout", DefaultTimeout(s), Range::OpenClosed(0, 1e5));
  r.Finish();
  return s;
}

std::unique_ptr<Controller> BuildManipulation(const Reader& r, const HandModel& model) {
  ManipulationConfig c;
  LocalControllerConfig& l = c.local;
  l.force.grip_force = r.Double("grip_force", l.force.grip_force, Range::OpenClosed(0, 50));
  l.force.min_force = r.Double("min_force", l.force.min_force, Range::Closed(0, 50));
  l.force.regularization =
      r.Double("force_regularization", l.force.regularization, Range::OpenClosed(0, 100));
  l.force.mu_min = r.Double("mu_min", l.force.mu_min, Range::OpenClosed(0, 10));
  l.force.friction_margin =
      r.Double("friction_margin", l.force.friction_margin, Range::Closed(1, 100));
  l.force.max_force = r.Double("max_force", l.force.max_force, Range::OpenClosed(0, 100));
  l.normal_filter = r.Double("normal_filter", l.normal_filter, Range::OpenClosed(0, 1));
  l.normal_directions = r.Choice("force_direction", "centroid", {"centroid", "normal"}) == "normal";
  l.max_lost_time = r.Double("max_lost_time", l.max_lost_time, Range::Closed(0, 10));
  c.explore_force = r.Double("explore_force", c.explore_force, Range::Closed(0, 10));
  c.explore_ramp = r.Double("explore_ramp", c.explore_ramp, Range::Closed(0, 10));
  c.pose_filter_time = r.Double("pose_filter_time", c.pose_filter_time, Range::Closed(0, 10));
  // the object pose estimate: vision low-passed (pose_filter_time, both τ), fused with contacts
  l.estimator.position_time = l.estimator.orientation_time = c.pose_filter_time;
  const Reader est = r.MapOr("estimator");
  l.estimator.tactile = est.Bool("tactile", l.estimator.tactile);
  l.estimator.position_time =
      est.Double("position_time", l.estimator.position_time, Range::Closed(0, 60));
  l.estimator.orientation_time =
      est.Double("orientation_time", l.estimator.orientation_time, Range::Closed(0, 60));
  l.estimator.min_translation_contacts = est.Int(
      "min_translation_contacts", l.estimator.min_translation_contacts, Range::Closed(1, 4));
  c.auto_replan = r.Bool("auto_replan", c.auto_replan);
  c.replan_delay = r.Double("replan_delay", c.replan_delay, Range::Closed(0, 10));
  c.replan_retry = r.Double("replan_retry", c.replan_retry, Range::OpenClosed(0, 10));
  c.replan_timeout = r.Double("replan_timeout", c.replan_timeout, Range::OpenClosed(0, 600));

  const Reader pos = r.MapOr("position");
  l.position.max_step_rotation =
      pos.Double("max_step_rotation", l.position.max_step_rotation, Range::OpenClosed(0, 1));
  l.position.max_step_translation = pos.Double(
      "max_step_translation", l.position.max_step_translation, Range::OpenClosed(0, 0.1));
  l.position.rotation_gain =
      pos.Double("rotation_gain", l.position.rotation_gain, Range::Closed(0, 1));
  l.position.translation_gain =
      pos.Double("translation_gain", l.position.translation_gain, Range::Closed(0, 1));
  l.resultant_p = pos.Double("resultant_p", l.resultant_p, Range::Closed(0, 1e5));
  l.resultant_i = pos.Double("resultant_i", l.resultant_i, Range::Closed(0, 1e6));
  l.max_resultant = pos.Double("max_resultant", l.max_resultant, Range::Closed(0, 20));
  l.resultant_margin = pos.Double("resultant_margin", l.resultant_margin, Range::Closed(0, 100));
  l.load_time = pos.Double("load_time", l.load_time, Range::Closed(0, 60));
  pos.Finish();

  const Reader comp = r.MapOr("composite");
  CompositeConfig& k = l.composite;
  k.force_p = comp.Double("force_p", k.force_p, Range::Closed(0, 1));
  k.force_i = comp.Double("force_i", k.force_i, Range::Closed(0, 10));
  k.max_force_offset =
      comp.Double("max_force_offset", k.max_force_offset, Range::OpenClosed(0, 0.2));
  k.max_lead = comp.Double("max_lead", k.max_lead, Range::OpenClosed(0, 0.2));
  k.tangent_gain = comp.Double("tangent_gain", k.tangent_gain, Range::Closed(0, 1000));
  k.max_speed = comp.Double("max_speed", k.max_speed, Range::OpenClosed(0, 5));
  k.slide_speed = comp.Double("slide_speed", k.max_speed, Range::OpenClosed(0, 5));
  k.tangential_feedback = comp.Bool("tangential_feedback", k.tangential_feedback);
  comp.Finish();

  const Reader ik = r.MapOr("ik");
  l.ik.damping = ik.Double("damping", l.ik.damping, Range::Closed(0, 1));
  l.ik.max_iterations = ik.Int("max_iterations", l.ik.max_iterations, Range::Closed(1, 100));
  l.ik.tolerance = ik.Double("tolerance", l.ik.tolerance, Range::OpenClosed(0, 0.01));
  l.ik.null_gain = ik.Double("null_gain", l.ik.null_gain, Range::Closed(0, 1));
  l.ik.max_joint_step = ik.Double("max_joint_step", l.ik.max_joint_step, Range::OpenClosed(0, 3));
  ik.Finish();

  const Reader conv = r.MapOr("convergence");
  ConvergenceConfig& v = c.convergence;
  v.position_tolerance =
      conv.Double("position_tolerance", v.position_tolerance, Range::OpenClosed(0, 0.1));
  v.force_tolerance = conv.Double("force_tolerance", v.force_tolerance, Range::OpenClosed(0, 10));
  v.force_tolerance_abs =
      conv.Double("force_tolerance_abs", v.force_tolerance_abs, Range::Closed(0, 10));
  v.explore_force_filter =
      conv.Double("explore_force_filter", v.explore_force_filter, Range::Closed(0, 10));
  v.dwell = conv.Double("dwell", v.dwell, Range::Closed(0, 10));
  conv.Finish();

  const Reader g = r.Map("grasp");
  const Reader points = g.Map("points");
  CheckFingerKeys(points);
  for (Finger f : kAllFingers) {
    const std::string key(1, Letter(f));
    if (!points.Has(key)) points.FailAt(key, "missing: every finger needs a set contact point");
    c.grasp.points[Index(f)] = points.Vector3(key, Vec3::Zero(), Range::Closed(-0.5, 0.5));
  }
  points.Finish();
  c.grasp.standoff = g.Double("standoff", c.grasp.standoff, Range::Closed(0, 0.1));
  c.grasp.overshoot = g.Double("overshoot", c.grasp.overshoot, Range::Closed(0, 0.1));
  c.grasp.stable_time = g.Double("stable_time", c.grasp.stable_time, Range::Closed(0, 60));
  c.grasp.release_wait = g.Double("release_wait", c.grasp.release_wait, Range::Closed(0, 60));
  c.grasp.timeout = g.Double("timeout", c.grasp.timeout, Range::OpenClosed(0, 600));
  c.grasp.release_timeout =
      g.Double("release_timeout", std::max(c.grasp.release_timeout, c.grasp.release_wait),
               Range::OpenClosed(0, 600));
  c.grasp.hold_from_request = g.Bool("hold_from_request", c.grasp.hold_from_request);
  if (c.grasp.release_timeout < c.grasp.release_wait)
    g.FailAt("release_timeout", "must not be shorter than release_wait");
  if (g.Has("posture")) {
    CheckFingerKeys(g.MapOr("posture"));
    c.grasp.has_posture = true;
    c.grasp.posture = g.JointMap("posture", JointVector::Zero());
    c.grasp.posture = c.grasp.posture.cwiseMax(model.Lower()).cwiseMin(model.Upper());
  }
  g.Finish();

  for (const Reader& t : r.MapList("tasks")) c.tasks.push_back(ReadTask(t));
  r.Finish();
  return std::make_unique<ManipulationController>(model, c);
}

}  // namespace

std::unique_ptr<Controller> BuildController(const Reader& block, const HandModel& model) {
  // the block a run cannot do without: an empty, truncated or include-only file has none
  if (!block.Has("type"))
    block.FailAt("type",
                 "missing: a scenario needs a controller block with a type (joint_grasp or "
                 "manipulation); a file meant to be included, like scenarios/common/hand.yaml, "
                 "is not a scenario by itself");
  const std::string type = block.Choice("type", "joint_grasp", {"joint_grasp", "manipulation"});
  if (type == "manipulation") return BuildManipulation(block, model);
  return BuildJointGrasp(block, model);
}

}  // namespace inhand::scenario
