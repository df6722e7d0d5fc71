// The trace schema, written once: one table of trace.csv's column groups (name, unit, source,
// meaning, and the names of a coded column's codes), in the order the trace writes them. The
// writer (WriteRecord), the readers (RecordReader, Name) and core/trace/COLUMNS.md
// (ColumnsMarkdown; a test fails when the file and the table disagree) all come from it.
//
// A group is one value (`task/phase`), a vector (`obj/true/pos/{x,y,z}`) or a quaternion
// (`obj/true/quat/{w,x,y,z}`), once per run, per finger (`finger/T/force`, T F M R) or per
// joint (`joint/T0/q`, T0..R3). Consecutive per-finger groups are written finger by finger
// (all of T's, then F's, ...), as are consecutive per-joint ones.
//
// TraceRecord is one control tick as the trace stores it, every column a field; the run loop
// fills it from the ground truth, the sensor frame and the command.
#pragma once

#include <string>
#include <vector>

#include "core/common/types.h"
#include "core/trace/trace_table.h"
#include "core/trace/trace_writer.h"

namespace inhand::trace {

// the column groups, in trace order
// clang-format off
enum class Col : int {
  kTime,
  kObjPos, kObjQuat, kObjVel, kObjAngvel, kRelRot, kCumRot,
  kEstPos, kEstQuat, kTargetPos, kTargetQuat,
  kDesRot, kDesTrans, kMotionActive, kMotionId, kState, kAction, kPhase, kFault, kPending,
  kContact, kForce, kForceTrue, kForceTangentialTrue, kForceDes, kPoint, kPointTrue,  // per finger
  kRole, kPrimitive,                                                                  // per finger
  kQ, kQDes,                                                                          // per joint
  kHolding, kOtherContacts,
};
// clang-format on
enum class Shape : int { kScalar, kVec3, kQuat };  // NAME, NAME/{x,y,z}, NAME/{w,x,y,z}
enum class Per : int { kRun, kFinger, kJoint };    // once, per finger, per joint
enum class Source : int { kSim, kGroundTruth, kSensor, kController };

// one control tick, as trace.csv stores it (flags and codes as numbers)
struct TraceRecord {
  double time = 0;
  // ground truth
  Vec3 obj_pos = Vec3::Zero();
  Quat obj_quat = Quat::Identity();
  Vec3 obj_vel = Vec3::Zero(), obj_angvel = Vec3::Zero();
  Vec3 rel_rot = Vec3::Zero(), cum_rot = Vec3::Zero();
  // what the controller saw and steered to
  Vec3 est_pos = Vec3::Zero();
  Quat est_quat = Quat::Identity();
  Vec3 target_pos = Vec3::Zero();
  Quat target_quat = Quat::Identity();
  Vec3 des_rot = Vec3::Zero(), des_trans = Vec3::Zero();
  double motion_active = 0, motion_id = 0, state = 0, action = 0, phase = 0, fault = 0;
  double pending = 0;
  struct FingerColumns {
    double contact = 0, force = 0, force_true = 0, force_tangential_true = 0, force_des = 0;
    Vec3 point = Vec3::Zero(), point_true = Vec3::Zero();
    double role = 0, primitive = 0;
  };
  std::array<FingerColumns, kNumFingers> finger{};
  struct JointColumns {
    double q = 0, q_des = 0;
  };
  std::array<JointColumns, kNumJoints> joint{};
  double holding = 0, other_contacts = 0;

  // the columns that come from the sensor frame and from the command
  void SetSensed(const SensorFrame& frame);
  void SetCommand(const ControlCommand& command);
};

// a coded column's codes and their names
struct CodeName {
  int value;
  std::string name;
};

struct ColumnGroup {
  Col id;
  const char* name;  // the whole name, or the leaf under finger/X/ or joint/XN/
  Shape shape;
  Per per;
  const char* unit;  // "" for flags, codes and counts
  Source source;
  const char* meaning;
  std::vector<CodeName> (*codes)();           // a coded column's codes; null otherwise
  double* (*field)(TraceRecord&, int index);  // the record's storage (index: finger or joint)
};

// the table
const std::vector<ColumnGroup>& Groups();
const ColumnGroup& Group(Col c);

// one column's name, e.g. Name(Col::kObjPos, 0, 1) = "obj/true/pos/y",
// Name(Col::kForceTrue, Finger::kRing) = "finger/R/force_true", Name(Col::kQ, 5) = "joint/F1/q";
// `index` is the finger or joint, `component` x,y,z or w,x,y,z
std::string Name(Col c, int index = 0, int component = 0);
std::string Name(Col c, Finger f, int component = 0);
// a group's name as a prefix or pattern: "obj/true/pos" (no component), "finger/X/force"
std::string GroupName(Col c);
// every column of the trace, "time" first, in the order the trace writes them
const std::vector<std::string>& Names();

// declares the table's columns on a fresh writer (its column 0 is already "time")
void DeclareColumns(TraceWriter* w);
// sets the writer's row from the record and writes it
void WriteRecord(const TraceRecord& r, TraceWriter* w);

// a trace read back as records; a column the trace lacks keeps the record's default
class RecordReader {
 public:
  explicit RecordReader(const TraceTable& t);
  TraceRecord At(size_t row) const;
  // every column of the group is in the trace
  bool Has(Col c) const;
  // throws std::out_of_range naming the first column of the group the trace lacks
  void Require(Col c) const;

 private:
  std::vector<const std::vector<double>*> columns_;  // per column of Names(), null if absent
};

// the column table of core/trace/COLUMNS.md (between its "generated" markers)
std::string ColumnsMarkdown();
// the markers; the test compares what is between them with ColumnsMarkdown()
inline constexpr const char* kMarkdownBegin =
    "<!-- generated from core/trace/columns.cc (INHAND_UPDATE_GOLDEN=1 ctest -R Columns) -->";
inline constexpr const char* kMarkdownEnd = "<!-- end of generated columns -->";

}  // namespace inhand::trace
