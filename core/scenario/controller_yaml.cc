#include "core/scenario/controller_yaml.h"

#include <algorithm>

#include "core/scenario/archive.h"

namespace inhand::scenario {
namespace {

std::string LetterKey(Finger f) { return std::string(1, Letter(f)); }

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

void VisitJointGrasp(Archive& a, JointGraspConfig* c) {
  a.Visit("q_close", &c->q_close);
  a.Visit("close_speed", &c->close_speed, Range::OpenClosed(0, 20));
  a.Visit("grip_force", &c->grip_force, Range::OpenClosed(0, 50));
  a.Visit("force_gain", &c->force_gain, Range::Closed(0, 100));
  a.Visit("damping", &c->damping, Range::OpenClosed(0, 1));
  a.Visit("stable_tolerance", &c->stable_tolerance, Range::OpenClosed(0, 10));
  a.Visit("stable_time", &c->stable_time, Range::Closed(0, 60));
}

void VisitFingerSet(Archive& a, const std::string& key, std::set<Finger>* fingers) {
  std::vector<std::string> names;
  for (Finger f : *fingers) names.push_back(LetterKey(f));
  a.Visit(key, &names);
  if (!a.reading()) return;
  fingers->clear();
  for (const std::string& s : names) {
    Finger f;
    if (s.size() != 1 || !FingerFromLetter(s[0], &f))
      a.FailAt(key, "'" + s + "' is not a finger of this hand (T, F, M, R)");
    fingers->insert(f);
  }
  if (fingers->empty()) a.FailAt(key, "needs at least one finger");
}

void VisitFIstate(Archive& a, FIstate* s) {
  a.Visit("contact", &s->in_contact);
  a.Enum("role", &s->role,
         {{"free", FingerRole::kFree},
          {"grip", FingerRole::kGrip},
          {"explore", FingerRole::kExplore}});
}

void VisitMotion(Archive& a, std::vector<MotionWaypoint>* motion, Interpolation* interpolation) {
  a.Enum("interpolation", interpolation,
         {{"min_jerk", Interpolation::kMinimumJerk}, {"linear", Interpolation::kLinear}});
  a.List("motion", motion, [](Archive& w, MotionWaypoint* m) {
    w.Visit("rotation", &m->rotation, Range::Closed(-100, 100));
    w.Visit("translation", &m->translation, Range::Closed(-0.1, 0.1));
    w.Require("duration", "a number");
    w.Visit("duration", &m->duration, Range::OpenClosed(0, 600));
  });
}

void VisitPTask(Archive& a, PTask* p) {
  a.Visit("name", &p->name);
  if (!a.Has("primitive"))
    a.FailAt("primitive", "missing (one of none, position, composite, hybrid)");
  std::string primitive(ToString(p->primitive));
  a.Choice("primitive", &primitive, {"none", "position", "composite", "hybrid"});
  PrimitiveFromName(primitive, &p->primitive);
  a.Map("entry", [&](Archive& m) { VisitFIstate(m, &p->entry); });
  // no `until`: no transition (Validate says whether the primitive needs one)
  if (a.reading() ? a.Has("until") : p->transition != Transition::kNone) {
    std::string until(TransitionName(p->transition));
    a.Choice("until", &until,
             {"contact", "lost_contact", "reached", "force_settled", "motion_done", "time"});
    TransitionFromName(until, &p->transition);
  }
  // no `output`: the state the primitive naturally leaves the finger in
  if (a.reading()) p->output = NaturalOutput(p->primitive, p->transition, p->entry);
  a.Map("output", [&](Archive& m) { VisitFIstate(m, &p->output); });
  a.Visit("duration", &p->duration, Range::Closed(0, 600));
  // the goal: an absolute `point`, or an `offset` from the finger's comfortable contact
  if (a.reading()) p->absolute = a.Has("point");
  if (p->absolute) {
    a.Visit("point", &p->point, Range::Closed(-0.5, 0.5));
  } else {
    a.Visit("offset", &p->point, Range::Closed(-0.2, 0.2));
  }
  a.Visit("force", &p->force, Range::Closed(-1, 50));
  a.Visit("manipulating", &p->manipulating);
}

void VisitCTask(Archive& a, CTask* t) {
  a.Visit("name", &t->name);
  VisitMotion(a, &t->motion, &t->interpolation);
  a.Map(
      "fingers",
      [&](Archive& fingers) {
        if (fingers.reading()) CheckFingerKeys(fingers.in());
        for (Finger f : kAllFingers) fingers.List(LetterKey(f), &t->fingers[Index(f)], VisitPTask);
      },
      true);
  if (!a.reading()) return;
  std::array<FIstate, kNumFingers> initial;
  initial.fill(FIstate{true, FingerRole::kGrip});
  if (const auto issue = Validate(*t, initial)) {
    if (issue->finger < 0) a.FailAt(issue->key, issue->message);
    a.in().Map("fingers").MapList(LetterKey(kAllFingers[issue->finger]))[issue->index].FailAt(
        issue->key, issue->message);
  }
}

// the `type` key of a task: its kind, and for a regrasp whether the gait comes from a rotation
std::string TaskType(const TaskSpec& s) {
  return std::visit(
      Overloaded{[](const HoldTask&) { return std::string("hold"); },
                 [](const ManipulateTask&) { return std::string("manipulate"); },
                 [](const RegraspTask& g) { return std::string(g.rotate ? "rotate" : "regrasp"); },
                 [](const CTask&) { return std::string("ctask"); }},
      s.task);
}

bool IsRotate(const TaskSpec& s) {
  const auto* g = std::get_if<RegraspTask>(&s.task);
  return g && g->rotate;
}

void VisitTask(Archive& a, TaskSpec* s) {
  if (!a.Has("type")) a.FailAt("type", "missing (one of hold, manipulate, regrasp, rotate, ctask)");
  std::string type = TaskType(*s);
  a.Choice("type", &type, {"hold", "manipulate", "regrasp", "rotate", "ctask"});
  if (a.reading()) {
    if (type == "hold") {
      s->task = HoldTask{};
    } else if (type == "manipulate") {
      s->task = ManipulateTask{};
    } else if (type == "ctask") {
      s->task = CTask{};
    } else {
      RegraspTask g;
      g.rotate = type == "rotate";
      s->task = g;
    }
    s->name = type;  // a task's default name is its type
  }
  if (type != "ctask") a.Visit("name", &s->name);
  if (auto* h = std::get_if<HoldTask>(&s->task)) {
    a.Visit("duration", &h->duration, Range::Closed(0, 600));
  } else if (auto* m = std::get_if<ManipulateTask>(&s->task)) {
    VisitMotion(a, &m->motion, &m->interpolation);
    if (m->motion.empty()) a.FailAt("motion", "missing (a list of waypoints is required)");
    VisitFingerSet(a, "fingers", &m->fingers);
    a.Visit("settle", &m->settle, Range::Closed(0, 60));
  } else if (auto* g = std::get_if<RegraspTask>(&s->task); g && !g->rotate) {
    a.Visit("cycles", &g->regrasp.cycles, Range::Closed(1, 1000));
    a.Visit("rotate_in_s1", &g->regrasp.rotate_in_s1);
    a.Visit("step_rotation", &g->step_rotation, Range::Closed(-1, 1));
    a.Visit("step_duration", &g->step_duration, Range::OpenClosed(0, 60));
    a.Visit("action_timeout", &g->action_timeout, Range::OpenClosed(0, 60));
    a.Visit("final_hold", &g->final_hold, Range::Closed(0, 60));
  } else if (g) {
    // the finger gait derived from the commanded rotation (core/task/gait_plan.h)
    if (!a.Has("axis")) a.FailAt("axis", "missing (the rotation axis, palm frame)");
    a.Visit("axis", &g->command.axis, Range::Closed(-1e3, 1e3));
    if (!(g->command.axis.norm() > 1e-9)) a.FailAt("axis", "must not be zero");
    a.Visit("angle", &g->command.angle, Range::Closed(-1000, 1000));
    if (g->command.angle == 0) a.FailAt("angle", "must not be zero");
    a.Visit("rate", &g->command.rate, Range::OpenClosed(0, 10));
    a.Visit("action_timeout", &g->action_timeout, Range::OpenClosed(0, 60));
    a.Visit("final_hold", &g->final_hold, Range::Closed(0, 60));
  } else {
    CTask& c = std::get<CTask>(s->task);
    VisitCTask(a, &c);
    if (a.reading()) s->name = c.name.empty() ? "ctask" : c.name;
  }
  // default: the task's nominal time plus a margin, written out; a rotate task's is known once
  // its gait is planned (timeout < 0 until then, and not written)
  if (a.reading() ? !IsRotate(*s) || a.Has("timeout") : s->timeout >= 0) {
    if (a.reading()) s->timeout = DefaultTimeout(*s);
    a.Visit("timeout", &s->timeout, Range::OpenClosed(0, 1e5));
  }
}

// The YAML layout of the manipulation controller, the one place where keys meet fields: the
// force planner's and a few local-controller keys sit at the top of the block, the resultant PI
// under `position` (with the position planner), the pose estimator under `estimator`.
void VisitManipulation(Archive& a, ManipulationConfig* c) {
  LocalControllerConfig& l = c->local;
  a.Visit("grip_force", &l.force.grip_force, Range::OpenClosed(0, 50));
  a.Visit("min_force", &l.force.min_force, Range::Closed(0, 50));
  a.Visit("force_regularization", &l.force.regularization, Range::OpenClosed(0, 100));
  a.Visit("mu_min", &l.force.mu_min, Range::OpenClosed(0, 10));
  a.Visit("friction_margin", &l.force.friction_margin, Range::Closed(1, 100));
  a.Visit("max_force", &l.force.max_force, Range::OpenClosed(0, 100));
  a.Visit("normal_filter", &l.normal_filter, Range::OpenClosed(0, 1));
  a.Visit("normal_rate", &l.normal_rate, Range::NonNegative());
  a.Visit("point_filter", &l.point_filter);
  a.Visit("moment_band", &l.moment_band);
  a.Visit("grip_stick", &l.grip_stick, Range::Closed(0, 0.5));
  a.Enum("force_direction", &l.normal_directions, {{"centroid", false}, {"normal", true}});
  a.Visit("moment_balance", &l.balance_moments);
  a.Visit("load_balance", &l.balance_load);
  a.Visit("servo_kp", &l.servo_kp, Range::Closed(0, 1000));
  a.Visit("stiffness_push", &l.stiffness_push, Range::Closed(0, 1));
  a.Visit("rolling_motion", &l.rolling_motion, Range::Closed(0, 1));
  a.Visit("link_motion", &l.link_motion);
  a.Visit("link_reaction", &l.link_reaction);
  a.Visit("link_lean", &l.link_lean);
  a.Visit("grip_solver", &l.grip_solver);
  a.Visit("grip_edges", &l.grip_edges, Range::Closed(3, 16));
  a.Visit("tangential_gain", &l.tangential_gain, Range::Closed(0, 1000));
  a.Visit("tangential_max_offset", &l.tangential_max_offset, Range::OpenClosed(0, 0.1));
  a.Enum("tangential_part", &l.tangential_part,
         {{"all", TangentialPart::kAll},
          {"force", TangentialPart::kForce},
          {"internal", TangentialPart::kInternal}});
  a.Visit("tangential_grasp_only", &l.tangential_grasp_only);
  a.Visit("tangential_hold_time", &l.tangential_hold_time, Range::Closed(0, 1e6));
  a.Visit("load_floor", &l.load_floor, Range::Closed(0, 1));
  a.Visit("finger_bound", &l.finger_bound, Range::Closed(0, 1));
  a.Visit("finger_bound_windup", &l.finger_bound_windup, Range::Closed(0, 60));
  a.Visit("max_lost_time", &l.max_lost_time, Range::Closed(0, 10));
  a.Map("slip", [&](Archive& p) {
    p.Visit("speed", &l.slip_speed, Range::Closed(0, 10));
    p.Visit("rise", &l.slip_rise, Range::Closed(0, 1000));
    p.Visit("max", &l.max_slip, Range::Closed(1, 20));
    p.Visit("relax_time", &l.slip_relax_time, Range::Closed(0, 600));
    p.Visit("filter_time", &l.slip_filter_time, Range::Closed(0, 10));
    p.Visit("relative", &l.slip_relative);
  });
  a.Visit("explore_force", &c->explore_force, Range::Closed(0, 10));
  a.Visit("explore_ramp", &c->explore_ramp, Range::Closed(0, 10));
  // `pose_filter_time`: both estimator time constants at once (the vision low-pass); read, not
  // written (the resolved file has the estimator's two)
  if (a.reading()) {
    const bool given = a.Has("pose_filter_time");
    double t = l.estimator.position_time;
    a.Visit("pose_filter_time", &t, Range::Closed(0, 10));
    if (given) l.estimator.position_time = l.estimator.orientation_time = t;
  }
  a.Map("estimator", [&](Archive& e) {
    e.Visit("tactile", &l.estimator.tactile);
    e.Visit("rolling", &l.estimator.rolling);
    e.Visit("position_time", &l.estimator.position_time, Range::Closed(0, 60));
    e.Visit("orientation_time", &l.estimator.orientation_time, Range::Closed(0, 60));
    e.Visit("orientation_drift", &l.estimator.orientation_drift, Range::Closed(0, 100));
    e.Visit("innovation_time", &l.estimator.innovation_time, Range::Closed(0, 60));
    e.Visit("innovation_bound", &l.estimator.innovation_bound, Range::Closed(0, 100));
    e.VisitPerAxis("orientation_sigma", &l.estimator.orientation_sigma, Range::Closed(-1, 1));
    e.Visit("min_translation_contacts", &l.estimator.min_translation_contacts, Range::Closed(1, 4));
    e.Visit("min_rotation_contacts", &l.estimator.min_rotation_contacts, Range::Closed(2, 4));
    e.Visit("carry_bias", &l.estimator.carry_bias, Range::Closed(0, 10));
    e.Visit("carry_bias_limit", &l.estimator.carry_bias_limit, Range::Closed(0, 10));
    e.Visit("carry_drift", &l.estimator.carry_drift, Range::Closed(0, 100));
  });
  a.Visit("auto_replan", &c->auto_replan);
  a.Visit("replan_delay", &c->replan_delay, Range::Closed(0, 10));
  a.Visit("replan_retry", &c->replan_retry, Range::OpenClosed(0, 10));
  a.Visit("replan_timeout", &c->replan_timeout, Range::OpenClosed(0, 600));

  a.Map("position", [&](Archive& p) {
    p.Visit("max_step_rotation", &l.position.max_step_rotation, Range::OpenClosed(0, 1));
    p.Visit("max_step_translation", &l.position.max_step_translation, Range::OpenClosed(0, 0.1));
    p.Visit("rotation_gain", &l.position.rotation_gain, Range::Closed(0, 1));
    p.Visit("translation_gain", &l.position.translation_gain, Range::Closed(0, 1));
    p.Visit("resultant_p", &l.resultant_p, Range::Closed(0, 1e5));
    p.Visit("resultant_i", &l.resultant_i, Range::Closed(0, 1e6));
    p.Visit("max_resultant", &l.max_resultant, Range::Closed(0, 20));
    p.Visit("resultant_margin", &l.resultant_margin, Range::Closed(0, 100));
    p.Visit("load_time", &l.load_time, Range::Closed(0, 60));
    p.Visit("resultant_d", &l.resultant_d, Range::Closed(0, 1e4));
    p.Visit("uptake_time", &l.uptake_time, Range::Closed(0, 60));
    p.Visit("noise_deadband", &l.noise_deadband, Range::Closed(0, 100));
    p.Visit("velocity_time", &l.velocity_time, Range::Closed(0, 10));
    p.Visit("resultant_span", &l.resultant_span, Range::Closed(0, 1));
    p.Visit("span_friction", &l.span_friction, Range::Closed(0, 10));
  });
  a.Map("composite", [&](Archive& p) {
    CompositeConfig& k = l.composite;
    p.Visit("force_p", &k.force_p, Range::Closed(0, 1));
    p.Visit("force_i", &k.force_i, Range::Closed(0, 10));
    p.Visit("max_force_offset", &k.max_force_offset, Range::OpenClosed(0, 0.2));
    p.Visit("max_lead", &k.max_lead, Range::OpenClosed(0, 0.2));
    p.Visit("tangent_gain", &k.tangent_gain, Range::Closed(0, 1000));
    p.Visit("max_speed", &k.max_speed, Range::OpenClosed(0, 5));
    if (p.reading()) k.slide_speed = k.max_speed;  // no slide_speed: as fast as max_speed
    p.Visit("slide_speed", &k.slide_speed, Range::OpenClosed(0, 5));
    p.Visit("slide_accel", &k.slide_accel, Range::Closed(0, 1000));
    p.Visit("servo_release", &l.servo_release);
    p.Visit("servo_feedforward", &l.servo_feedforward);
    p.Visit("tangential_feedback", &k.tangential_feedback);
    p.Visit("max_retract_speed", &k.max_retract_speed, Range::Closed(0, 5));
    p.Visit("direction_time", &k.direction_time, Range::Closed(0, 1e9));
  });
  a.Map("ik", [&](Archive& p) {
    p.Visit("damping", &l.ik.damping, Range::Closed(0, 1));
    p.Visit("max_iterations", &l.ik.max_iterations, Range::Closed(1, 100));
    p.Visit("tolerance", &l.ik.tolerance, Range::OpenClosed(0, 0.01));
    p.Visit("null_gain", &l.ik.null_gain, Range::Closed(0, 1));
    p.Visit("max_joint_step", &l.ik.max_joint_step, Range::OpenClosed(0, 3));
  });
  a.Map("convergence", [&](Archive& p) {
    ConvergenceConfig& v = c->convergence;
    p.Visit("position_tolerance", &v.position_tolerance, Range::OpenClosed(0, 0.1));
    p.Visit("force_tolerance", &v.force_tolerance, Range::OpenClosed(0, 10));
    p.Visit("force_tolerance_abs", &v.force_tolerance_abs, Range::Closed(0, 10));
    p.Visit("explore_force_filter", &v.explore_force_filter, Range::Closed(0, 10));
    p.Visit("dwell", &v.dwell, Range::Closed(0, 10));
  });
  a.Map("gait", [&](Archive& p) {
    GaitLimits& g = c->gait;
    p.Visit("max_step", &g.max_step, Range::OpenClosed(0, 1));
    p.Visit("min_step", &g.min_step, Range::OpenClosed(0, 1));
    p.Visit("search", &g.search, Range::OpenClosed(0, 3));
    p.Visit("resolution", &g.resolution, Range::OpenClosed(0, 0.5));
    p.Visit("joint_margin", &g.joint_margin, Range::Closed(0, 1));
    p.Visit("ik_tolerance", &g.ik_tolerance, Range::OpenClosed(0, 0.01));
    p.Visit("min_pad_angle", &g.min_pad_angle, Range::Closed(0, M_PI));
    p.Visit("min_step_duration", &g.min_step_duration, Range::OpenClosed(0, 60));
    p.Visit("guard_dwell", &g.guard_dwell, Range::Closed(0, 10));
    p.Visit("release_band", &g.release_band, Range::Closed(0, 10));
    p.Visit("off_axis_gain", &g.off_axis_gain, Range::Closed(0, 1));
    p.Visit("transition_off_axis_gain", &g.transition_off_axis_gain, Range::Closed(0, 1));
    p.Visit("transition_direction_time", &g.transition_direction_time, Range::Closed(0, 10));
    p.Visit("link_fault_time", &g.link_fault_time, Range::Closed(0, 10));
    p.Visit("grip_stall_time", &g.grip_stall_time, Range::Closed(0, 10));
    p.Visit("pair_order", &g.pair_order);
    p.Visit("circle_angle", &g.circle_angle, Range::Closed(0, M_PI / 2));
    p.Visit("down", &g.down);
    if (!(g.down.norm() > 0)) p.FailAt("down", "must not be zero");
    if (g.min_step > g.max_step) p.FailAt("min_step", "must not exceed max_step");
  });
  a.Map(
      "grasp",
      [&](Archive& g) {
        GraspConfig& k = c->grasp;
        g.Map(
            "points",
            [&](Archive& points) {
              if (points.reading()) CheckFingerKeys(points.in());
              for (Finger f : kAllFingers) {
                if (!points.Has(LetterKey(f)))
                  points.FailAt(LetterKey(f), "missing: every finger needs a set contact point");
                points.Visit(LetterKey(f), &k.points[Index(f)], Range::Closed(-0.5, 0.5));
              }
            },
            true);
        g.Visit("standoff", &k.standoff, Range::Closed(0, 0.1));
        g.Visit("overshoot", &k.overshoot, Range::Closed(0, 0.1));
        g.Visit("stable_time", &k.stable_time, Range::Closed(0, 60));
        g.Visit("release_wait", &k.release_wait, Range::Closed(0, 60));
        g.Visit("timeout", &k.timeout, Range::OpenClosed(0, 600));
        // no release_timeout: at least release_wait
        if (g.reading()) k.release_timeout = std::max(k.release_timeout, k.release_wait);
        g.Visit("release_timeout", &k.release_timeout, Range::OpenClosed(0, 600));
        g.Visit("hold_from_request", &k.hold_from_request);
        if (k.release_timeout < k.release_wait)
          g.FailAt("release_timeout", "must not be shorter than release_wait");
        // the approach posture: optional (clamped to the joint limits by BuildController)
        if (g.reading()) {
          k.has_posture = g.Has("posture");
          if (k.has_posture) CheckFingerKeys(g.in().MapOr("posture"));
        }
        if (k.has_posture) g.Visit("posture", &k.posture);
      },
      true);
  a.List("tasks", &c->tasks, VisitTask);
}

}  // namespace

void VisitController(Archive& a, ControllerSpec* spec) {
  // the block a run cannot do without: an empty, truncated or include-only file has none. Such
  // a scenario still loads (a physics test needs no controller); BuildController refuses it.
  if (a.reading() && !a.Has("type")) {
    try {
      a.FailAt("type",
               "missing: a scenario needs a controller block with a type (joint_grasp or "
               "manipulation); a file meant to be included, like scenarios/common/hand.yaml, is "
               "not a scenario by itself");
    } catch (const ScenarioError& e) {
      spec->missing = e;
    }
    return;
  }
  a.Choice("type", &spec->type, {"joint_grasp", "manipulation"});
  if (spec->type == "manipulation") {
    VisitManipulation(a, &spec->manipulation);
  } else {
    VisitJointGrasp(a, &spec->joint_grasp);
  }
}

std::unique_ptr<Controller> BuildController(const ControllerSpec& spec, const HandModel& model) {
  if (spec.type.empty()) {
    if (spec.missing) throw *spec.missing;
    throw std::logic_error("BuildController: a controller spec without a type");
  }
  if (spec.type == "joint_grasp") return std::make_unique<JointGrasp>(spec.joint_grasp, model);
  ManipulationConfig c = spec.manipulation;
  if (c.grasp.has_posture)
    c.grasp.posture = c.grasp.posture.cwiseMax(model.Lower()).cwiseMin(model.Upper());
  return std::make_unique<ManipulationController>(model, c);
}

std::unique_ptr<Controller> BuildController(const Reader& block, const HandModel& model) {
  ControllerSpec spec;
  Archive a(block);
  VisitController(a, &spec);
  if (!spec.type.empty()) a.Finish();
  return BuildController(spec, model);
}

}  // namespace inhand::scenario
