// Vocabulary shared by every layer: finger order, joint layout, and what the controller sees
// (SensorFrame) and says (ControlCommand). Nothing here knows about MuJoCo, GL or the object.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <string_view>

namespace inhand {

// canonical order, written once: thumb, fore, middle, ring; proximal to distal within a finger
enum class Finger : int { kThumb = 0, kFore = 1, kMiddle = 2, kRing = 3 };
inline constexpr int kNumFingers = 4;
inline constexpr int kJointsPerFinger = 4;
inline constexpr int kNumJoints = kNumFingers * kJointsPerFinger;
inline constexpr std::array<char, kNumFingers> kFingerLetter = {'T', 'F', 'M', 'R'};
inline constexpr std::array<Finger, kNumFingers> kAllFingers = {Finger::kThumb, Finger::kFore,
                                                                Finger::kMiddle, Finger::kRing};

constexpr int Index(Finger f) { return static_cast<int>(f); }
constexpr char Letter(Finger f) { return kFingerLetter[Index(f)]; }
// 'T','F','M','R' -> finger; returns false for anything else
bool FingerFromLetter(char c, Finger* out);

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Pose = Eigen::Isometry3d;  // homogeneous transform, as the paper uses
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
using FingerJoints = Eigen::Matrix<double, kJointsPerFinger, 1>;

// rotation vector of a rotation matrix (log map) and back
Vec3 RotationVector(const Eigen::Matrix3d& R);
Eigen::Matrix3d RotationFromVector(const Vec3& r);

// role of a finger in the grasp (paper §II.C, FIstate)
enum class FingerRole : int { kFree = 0, kGrip = 1, kExplore = 2 };
std::string_view RoleName(FingerRole r);

// the DMPL finger primitives (paper §III.A), which are also the local controller's laws
enum class PrimitiveKind : int {
  kNone = 0,       // hold the last joint targets
  kPosition = 1,   // finger position control (free motion)
  kComposite = 2,  // finger composite control (contact, force)
  kHybrid = 3,     // finger hybrid control (exploring)
};
// "none", "position", "composite", "hybrid"
std::string_view ToString(PrimitiveKind k);
// the name of a primitive code read from a trace; "?" for anything else
std::string_view PrimitiveName(int code);
// false for a name not in the list above
bool PrimitiveFromName(std::string_view name, PrimitiveKind* out);

// the numeric code of a vocabulary's value, as ControlCommand and the trace carry it
template <class Enum>
constexpr int Code(Enum e) {
  return static_cast<int>(e);
}
// names[code], or "?" for a code outside the table
template <size_t N>
constexpr std::string_view NameOfCode(const std::array<std::string_view, N>& names, int code) {
  return code >= 0 && code < static_cast<int>(N) ? names[code] : "?";
}

// one fingertip's tactile sensor: contact flag, contact point and normal force magnitude only
// (no force direction), as a real fingertip sensor would give
struct TactileReading {
  bool in_contact = false;
  Vec3 point = Vec3::Zero();  // contact point, palm frame [m]
  double force = 0.0;         // normal force magnitude [N]
  // the accuracy the sensor states for its contact point (standard deviation per palm axis [m];
  // zero: exact), as vision states its own (PoseEstimate)
  double point_sigma = 0.0;
};

// one finger's link skin: the tactile sensing of the finger's links other than the fingertip pad
// (its phalanges and the back of the distal link), as a tactile skin over them gives: a contact
// flag, the sum of the normal forces there and which link touches (0 nearest the palm; the one
// nearest the palm where several do), no contact point. A finger link touching the object is a
// fault of the grasp (the planner reacts to it), never a contact the grasp force relies on.
struct LinkTactileReading {
  bool in_contact = false;
  double force = 0.0;  // normal force magnitude over the finger's links [N]
  int link = -1;       // 0..kJointsPerFinger-1, -1 without contact
};

// "vision": a noisy estimate of the object pose in the palm frame, refreshed at the vision rate
struct PoseEstimate {
  bool valid = false;
  double stamp = 0.0;  // time the image was taken [s]
  Pose pose = Pose::Identity();
  // the accuracy the vision system states (standard deviation per palm axis; zero: exact)
  Vec3 position_sigma = Vec3::Zero();     // [m]
  Vec3 orientation_sigma = Vec3::Zero();  // [rad], of the rotation vector
};

// everything the controller may know about the world at one control tick
struct SensorFrame {
  double t = 0.0;                       // [s]
  JointVector q = JointVector::Zero();  // measured joint angles [rad]
  std::array<TactileReading, kNumFingers> tactile{};
  std::array<LinkTactileReading, kNumFingers> link_tactile{};
  PoseEstimate object;
};

// per-finger status the controller reports for the trace and the overlays
struct FingerStatus {
  FingerRole role = FingerRole::kFree;
  int primitive = 0;           // Code(PrimitiveKind) of the primitive driving the finger
  double force_desired = 0.0;  // [N]; 0 where the finger is not force controlled
};

// what the controller asks of the hand at one control tick, plus what it believes (trace only)
struct ControlCommand {
  JointVector q_desired = JointVector::Zero();  // joint servo targets [rad]
  std::array<FingerStatus, kNumFingers> finger{};
  // the controller's codes (for the ManipulationController Code(RegraspState) and
  // Code(TaskPhase), core/task/phases.h): the trace keeps numbers
  int task_state = 0;  // regrasp FSM state code (1..5 = S1..S5 while regrasping)
  // the regrasp action running (1..13 = A1..A13; 0 outside a regrasp task and in its final hold)
  int task_action = 0;
  int task_phase = 0;  // phase code (approach, grasp, hold, manipulate, ...)
  // the grasp is stable: the human holding the object may let go (paper Fig. 5)
  bool release_object = false;
  // desired object motion relative to the pose at the start of the current manipulation,
  // expressed in the palm frame: rotation vector [rad] and translation [m]
  bool motion_active = false;
  // changes whenever a new desired motion starts (a new task), so that the reference pose of
  // motion_rotation / motion_translation is taken again even between back-to-back motions
  int motion_id = 0;
  Vec3 motion_rotation = Vec3::Zero();
  Vec3 motion_translation = Vec3::Zero();
  // the target object pose O' the controller steers to this tick (palm frame, its own estimate)
  bool target_valid = false;
  Pose target = Pose::Identity();
  // how the controller's work stands: a phase that ran past its timeout (Code(TaskFault),
  // core/task/phases.h; 0 none), and whether tasks it was given are still unfinished
  int fault = 0;
  bool pending = false;
};

}  // namespace inhand
