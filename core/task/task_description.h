// The structural task description of paper §III.B, Fig. 6:
//   FIstate  a finger's state: touching the object or not, and its role (grip / explore / free)
//   PTask    one primitive task: which DMPL primitive, the FIstate it is entered from and the
//            one it leaves, the transition condition (an event) that ends it, its parameters
//   CTask    a complex task: a temporal sequence of PTasks per finger plus the desired object
//            motion, how it is interpolated, and the fingers that manipulate
// Validate() checks a CTask before it runs (unknown fingers and primitives are caught by the
// reader; here: unreachable entry states, missing or meaningless transitions, inconsistent
// output states) and says where, so the YAML reader can report file and line.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/control/position_planner.h"
#include "core/task/phases.h"

namespace inhand {

struct FIstate {
  bool in_contact = true;
  FingerRole role = FingerRole::kGrip;
  bool operator==(const FIstate&) const = default;
};
std::string Describe(const FIstate& s);

enum class Transition : int {
  kNone = 0,
  kContact,       // tactile contact sensed
  kLostContact,   // tactile contact gone
  kReached,       // the primitive reached its goal (position / hybrid)
  kForceSettled,  // sensed force within tolerance of the desired one
  kMotionDone,    // the CTask's object motion has finished
  kTime,          // `duration` seconds after the start
};
std::string_view TransitionName(Transition t);
bool TransitionFromName(std::string_view name, Transition* out);

struct PTask {
  std::string name;
  PrimitiveKind primitive = PrimitiveKind::kNone;
  FIstate entry, output;
  Transition transition = Transition::kNone;
  double duration = 0.0;  // kTime: the time; otherwise a timeout (0: none) [s]
  // goal of position / hybrid / composite-with-approach: the finger's nominal (comfortable)
  // contact plus an offset, or an absolute point; palm frame
  bool absolute = false;
  Vec3 point = Vec3::Zero();
  double force = -1.0;  // composite: < 0 planned; hybrid: the set force [N]
  // hybrid: the set force is reached along a ramp this long from the force the finger was asked
  // for (a grip finger switching to exploration) [s]; < 0: the controller's explore_ramp
  double ramp = -1.0;
  bool manipulating = false;  // composite: moves with the object motion
};

struct CTask {
  std::string name;
  std::array<std::vector<PTask>, kNumFingers> fingers;  // canonical finger order
  std::vector<MotionWaypoint> motion;
  Interpolation interpolation = Interpolation::kMinimumJerk;
};

// where a problem is: a finger's PTask (index) and its key, or the CTask itself (finger < 0)
struct TaskIssue {
  int finger = -1;
  int index = -1;
  std::string key;
  std::string message;
};

// `initial`: every finger's FIstate when the task starts (after the grasp: touching, grip)
std::optional<TaskIssue> Validate(const CTask& task,
                                  const std::array<FIstate, kNumFingers>& initial);

// the FIstate a primitive leaves a finger in, given its transition
FIstate NaturalOutput(PrimitiveKind primitive, Transition transition, const FIstate& entry);

}  // namespace inhand
