#include "core/task/task_description.h"

namespace inhand {
namespace {

constexpr std::array<std::string_view, 7> kTransitionNames = {
    "none", "contact", "lost_contact", "reached", "force_settled", "motion_done", "time"};

bool Allowed(PrimitiveKind primitive, Transition t) {
  switch (t) {
    case Transition::kTime:
    case Transition::kMotionDone:
      return true;
    case Transition::kContact:
      return primitive == PrimitiveKind::kPosition || primitive == PrimitiveKind::kComposite;
    case Transition::kLostContact:
      return primitive == PrimitiveKind::kPosition || primitive == PrimitiveKind::kHybrid;
    case Transition::kReached:
      return primitive == PrimitiveKind::kPosition || primitive == PrimitiveKind::kHybrid;
    case Transition::kForceSettled:
      return primitive == PrimitiveKind::kComposite || primitive == PrimitiveKind::kHybrid;
    case Transition::kNone:
      return false;
  }
  return false;
}

}  // namespace

std::string Describe(const FIstate& s) {
  return std::string("{") + (s.in_contact ? "contact" : "no contact") + ", " +
         std::string(RoleName(s.role)) + "}";
}

std::string_view TransitionName(Transition t) { return kTransitionNames[static_cast<int>(t)]; }

bool TransitionFromName(std::string_view name, Transition* out) {
  for (size_t i = 0; i < kTransitionNames.size(); ++i) {
    if (kTransitionNames[i] == name) {
      *out = static_cast<Transition>(i);
      return true;
    }
  }
  return false;
}

FIstate NaturalOutput(PrimitiveKind primitive, Transition transition, const FIstate& entry) {
  switch (primitive) {
    case PrimitiveKind::kPosition:
      return {transition == Transition::kContact, FingerRole::kFree};
    case PrimitiveKind::kComposite:
      return {true, FingerRole::kGrip};
    case PrimitiveKind::kHybrid:
      return {transition != Transition::kLostContact, FingerRole::kExplore};
    default:
      return entry;
  }
}

std::optional<TaskIssue> Validate(const CTask& task,
                                  const std::array<FIstate, kNumFingers>& initial) {
  for (const MotionWaypoint& w : task.motion) {
    if (!(w.duration > 0)) return TaskIssue{-1, -1, "motion", "every duration must be > 0"};
  }
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    FIstate state = initial[i];
    const auto& seq = task.fingers[i];
    for (int k = 0; k < static_cast<int>(seq.size()); ++k) {
      const PTask& p = seq[k];
      const bool last = k + 1 == static_cast<int>(seq.size());
      if (!(p.entry == state))
        return TaskIssue{i, k, "entry",
                         "entry state " + Describe(p.entry) + " is unreachable: the finger is " +
                             Describe(state) + " here"};
      if (p.transition == Transition::kNone && !last)
        return TaskIssue{i, k, "until",
                         "missing transition condition (only the last task may run to the end)"};
      if (p.transition != Transition::kNone && !Allowed(p.primitive, p.transition))
        return TaskIssue{i, k, "until",
                         "transition '" + std::string(TransitionName(p.transition)) +
                             "' cannot end a '" + std::string(ToString(p.primitive)) + "' task"};
      if (p.transition == Transition::kTime && !(p.duration > 0))
        return TaskIssue{i, k, "duration", "a 'time' transition needs duration > 0"};
      if (p.transition == Transition::kMotionDone && task.motion.empty())
        return TaskIssue{i, k, "until", "'motion_done' but the task has no object motion"};
      if (p.primitive == PrimitiveKind::kHybrid && !p.entry.in_contact)
        return TaskIssue{i, k, "entry", "hybrid control (exploring) must start in contact"};
      const FIstate natural = NaturalOutput(p.primitive, p.transition, p.entry);
      if (!(p.output == natural))
        return TaskIssue{i, k, "output",
                         "output state " + Describe(p.output) +
                             " does not follow from this "
                             "primitive and transition, which leave " +
                             Describe(natural)};
      state = p.output;
    }
  }
  return std::nullopt;
}

}  // namespace inhand
