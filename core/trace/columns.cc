#include "core/trace/columns.h"

#include <stdexcept>

#include "core/task/phases.h"

namespace inhand::trace {
namespace {

// code -> name lookups of the coded columns: the vocabularies' own (core/task/phases.h,
// core/common/types.h), which name a code read from a trace and "?" past the last
std::vector<CodeName> CodesUntilUnknown(std::string_view (*name)(int)) {
  std::vector<CodeName> out;
  for (int v = 0; name(v) != "?"; ++v) out.push_back({v, std::string(name(v))});
  return out;
}
std::vector<CodeName> StateCodes() { return CodesUntilUnknown(StateName); }
std::vector<CodeName> PhaseCodes() { return CodesUntilUnknown(PhaseName); }
std::vector<CodeName> FaultCodes() { return CodesUntilUnknown(FaultName); }
std::vector<CodeName> ActionCodes() { return CodesUntilUnknown(ActionName); }
std::vector<CodeName> PrimitiveCodes() { return CodesUntilUnknown(PrimitiveName); }
std::vector<CodeName> RoleCodes() {
  return CodesUntilUnknown([](int r) { return RoleName(static_cast<FingerRole>(r)); });
}

using R = TraceRecord;
constexpr Shape k1 = Shape::kScalar, k3 = Shape::kVec3, kQ = Shape::kQuat;
constexpr Per kRun = Per::kRun, kFinger = Per::kFinger, kJoint = Per::kJoint;
constexpr Source kSim = Source::kSim, kTruth = Source::kGroundTruth, kSensor = Source::kSensor,
                 kCtl = Source::kController;

// the table
const std::vector<ColumnGroup> kGroups = {
    {Col::kTime, "time", k1, kRun, "s", kSim, "simulated time", nullptr,
     [](R& r, int) { return &r.time; }},
    {Col::kObjPos, "obj/true/pos", k3, kRun, "m", kTruth, "true object position, palm frame",
     nullptr, [](R& r, int) { return r.obj_pos.data(); }},
    {Col::kObjQuat, "obj/true/quat", kQ, kRun, "", kTruth, "true object orientation", nullptr,
     [](R& r, int) { return r.obj_quat.coeffs().data(); }},
    {Col::kObjVel, "obj/true/vel", k3, kRun, "m/s", kTruth, "true linear velocity, palm frame",
     nullptr, [](R& r, int) { return r.obj_vel.data(); }},
    {Col::kObjAngvel, "obj/true/angvel", k3, kRun, "rad/s", kTruth,
     "true angular velocity, palm frame", nullptr, [](R& r, int) { return r.obj_angvel.data(); }},
    {Col::kRelRot, "obj/true/rel_rot", k3, kRun, "rad", kTruth,
     "rotation vector of the true rotation since the start of the current manipulation (0 "
     "outside one; restarts when `task/motion_id` changes)",
     nullptr, [](R& r, int) { return r.rel_rot.data(); }},
    {Col::kCumRot, "obj/true/cum_rot", k3, kRun, "rad", kTruth,
     "cumulative rotation about the palm axes since the start (integrated, does not wrap)", nullptr,
     [](R& r, int) { return r.cum_rot.data(); }},
    {Col::kEstPos, "obj/est/pos", k3, kRun, "m", kSensor,
     "vision estimate of the position the controller saw", nullptr,
     [](R& r, int) { return r.est_pos.data(); }},
    {Col::kEstQuat, "obj/est/quat", kQ, kRun, "", kSensor,
     "vision estimate of the orientation the controller saw", nullptr,
     [](R& r, int) { return r.est_quat.coeffs().data(); }},
    {Col::kTargetPos, "obj/target/pos", k3, kRun, "m", kCtl,
     "target position of O' the controller steered to", nullptr,
     [](R& r, int) { return r.target_pos.data(); }},
    {Col::kTargetQuat, "obj/target/quat", kQ, kRun, "", kCtl,
     "target orientation of O' the controller steered to", nullptr,
     [](R& r, int) { return r.target_quat.coeffs().data(); }},
    {Col::kDesRot, "task/des_rot", k3, kRun, "rad", kCtl,
     "desired object rotation (rotation vector) since the start of the manipulation", nullptr,
     [](R& r, int) { return r.des_rot.data(); }},
    {Col::kDesTrans, "task/des_trans", k3, kRun, "m", kCtl,
     "desired object translation since the start of the manipulation", nullptr,
     [](R& r, int) { return r.des_trans.data(); }},
    {Col::kMotionActive, "task/motion_active", k1, kRun, "", kCtl,
     "1 while a desired object motion is being tracked", nullptr,
     [](R& r, int) { return &r.motion_active; }},
    {Col::kMotionId, "task/motion_id", k1, kRun, "", kCtl,
     "changes when a new desired motion starts (`rel_rot` and `des_rot` restart from 0)", nullptr,
     [](R& r, int) { return &r.motion_id; }},
    {Col::kState, "task/state", k1, kRun, "", kCtl,
     "regrasp FSM state, 0 outside the regrasp planner (`RegraspState`, core/task/phases.h; "
     "paper Fig. 4)",
     StateCodes, [](R& r, int) { return &r.state; }},
    {Col::kAction, "task/action", k1, kRun, "", kCtl,
     "the regrasp FSM's running action A1..A13 (paper Fig. 4), 0 outside a regrasp task and in "
     "its final hold (`RegraspActions`, core/task/regrasp_planner.h)",
     ActionCodes, [](R& r, int) { return &r.action; }},
    {Col::kPhase, "task/phase", k1, kRun, "", kCtl,
     "human-robot statechart phase (`TaskPhase`, core/task/phases.h; paper Fig. 5)", PhaseCodes,
     [](R& r, int) { return &r.phase; }},
    {Col::kFault, "task/fault", k1, kRun, "", kCtl,
     "0, or the timeout that stopped the controller (`TaskFault`, core/task/phases.h)", FaultCodes,
     [](R& r, int) { return &r.fault; }},
    {Col::kPending, "task/pending", k1, kRun, "", kCtl,
     "1 while the controller still has tasks to finish (0 once every task is done)", nullptr,
     [](R& r, int) { return &r.pending; }},
    {Col::kContact, "contact", k1, kFinger, "", kSensor, "tactile contact flag as sensed", nullptr,
     [](R& r, int i) { return &r.finger[i].contact; }},
    {Col::kForce, "force", k1, kFinger, "N", kSensor, "sensed normal force magnitude", nullptr,
     [](R& r, int i) { return &r.finger[i].force; }},
    {Col::kForceTrue, "force_true", k1, kFinger, "N", kTruth,
     "true normal force on the fingertip pad", nullptr,
     [](R& r, int i) { return &r.finger[i].force_true; }},
    {Col::kForceTangentialTrue, "force_tangential_true", k1, kFinger, "N", kTruth,
     "true friction force magnitude on the fingertip pad (tangential to its contacts): over "
     "force_true, the share of the pad's friction cone in use (sliding at the true µ)",
     nullptr, [](R& r, int i) { return &r.finger[i].force_tangential_true; }},
    {Col::kForceDes, "force_des", k1, kFinger, "N", kCtl, "desired normal force", nullptr,
     [](R& r, int i) { return &r.finger[i].force_des; }},
    {Col::kPoint, "point", k3, kFinger, "m", kSensor, "sensed contact point, palm frame", nullptr,
     [](R& r, int i) { return r.finger[i].point.data(); }},
    {Col::kPointTrue, "point_true", k3, kFinger, "m", kTruth,
     "true contact point (force-weighted over the pad's contacts), palm frame", nullptr,
     [](R& r, int i) { return r.finger[i].point_true.data(); }},
    {Col::kRole, "role", k1, kFinger, "", kCtl,
     "the finger's role in the grasp (`FingerRole`, core/common/types.h)", RoleCodes,
     [](R& r, int i) { return &r.finger[i].role; }},
    {Col::kPrimitive, "primitive", k1, kFinger, "", kCtl,
     "the DMPL primitive driving the finger (`PrimitiveKind`, core/common/types.h)", PrimitiveCodes,
     [](R& r, int i) { return &r.finger[i].primitive; }},
    {Col::kQ, "q", k1, kJoint, "rad", kTruth, "true joint angle", nullptr,
     [](R& r, int k) { return &r.joint[k].q; }},
    {Col::kQDes, "q_des", k1, kJoint, "rad", kCtl, "servo target", nullptr,
     [](R& r, int k) { return &r.joint[k].q_des; }},
    {Col::kHolding, "human/holding", k1, kRun, "", kSim,
     "1 while the human's weld holds the object", nullptr, [](R& r, int) { return &r.holding; }},
    {Col::kOtherContacts, "contact/other", k1, kRun, "", kTruth,
     "number of contacts between the object and hand geoms other than the fingertip pads", nullptr,
     [](R& r, int) { return &r.other_contacts; }},
};

int Components(Shape s) { return s == Shape::kScalar ? 1 : s == Shape::kVec3 ? 3 : 4; }
int Copies(Per p) { return p == Per::kRun ? 1 : p == Per::kFinger ? kNumFingers : kNumJoints; }

// where component k of a group's value is stored: Eigen keeps a quaternion as x, y, z, w
int Storage(Shape s, int k) { return s == Shape::kQuat ? (k + 3) % 4 : k; }

std::string Suffix(Shape s, int k) {
  if (s == Shape::kScalar) return "";
  return std::string("/") + (s == Shape::kVec3 ? "xyz" : "wxyz")[k];
}

std::string Prefix(Per p, int index) {
  if (p == Per::kFinger) return std::string("finger/") + kFingerLetter[index] + "/";
  if (p == Per::kJoint)
    return std::string("joint/") + kFingerLetter[index / kJointsPerFinger] +
           std::to_string(index % kJointsPerFinger) + "/";
  return "";
}

// one column of the trace
struct Slot {
  const ColumnGroup* group;
  int index, component;
  double Get(const TraceRecord& r) const {
    return group->field(const_cast<TraceRecord&>(r), index)[Storage(group->shape, component)];
  }
  void Set(TraceRecord* r, double v) const {
    group->field(*r, index)[Storage(group->shape, component)] = v;
  }
};

// every column in trace order: a run of per-finger (per-joint) groups is written finger by
// finger (joint by joint)
const std::vector<Slot>& Slots() {
  static const std::vector<Slot> slots = [] {
    std::vector<Slot> out;
    for (size_t g = 0; g < kGroups.size();) {
      size_t end = g + 1;
      while (end < kGroups.size() && kGroups[end].per == kGroups[g].per) ++end;
      if (kGroups[g].per == Per::kRun) end = g + 1;
      for (int i = 0; i < Copies(kGroups[g].per); ++i)
        for (size_t k = g; k < end; ++k)
          for (int c = 0; c < Components(kGroups[k].shape); ++c) out.push_back({&kGroups[k], i, c});
      g = end;
    }
    return out;
  }();
  return slots;
}

std::string ColumnName(const Slot& s) {
  return Prefix(s.group->per, s.index) + s.group->name + Suffix(s.group->shape, s.component);
}

const char* SourceName(Source s) {
  switch (s) {
    case Source::kSim:
      return "sim";
    case Source::kGroundTruth:
      return "ground truth";
    case Source::kSensor:
      return "sensor";
    case Source::kController:
      return "controller";
  }
  return "?";
}

// the group as COLUMNS.md writes it: `finger/{T,F,M,R}/point/{x,y,z}`
std::string Pattern(const ColumnGroup& g) {
  const char* prefix[] = {"", "finger/{T,F,M,R}/", "joint/{T,F,M,R}{0..3}/"};
  const char* suffix[] = {"", "/{x,y,z}", "/{w,x,y,z}"};
  return std::string(prefix[static_cast<int>(g.per)]) + g.name + suffix[static_cast<int>(g.shape)];
}

}  // namespace

void TraceRecord::SetSensed(const SensorFrame& frame) {
  est_pos = frame.object.pose.translation();
  est_quat = Quat(frame.object.pose.linear());
  for (int i = 0; i < kNumFingers; ++i) {
    finger[i].contact = frame.tactile[i].in_contact;
    finger[i].force = frame.tactile[i].force;
    finger[i].point = frame.tactile[i].point;
  }
}

void TraceRecord::SetCommand(const ControlCommand& c) {
  target_pos = c.target.translation();
  target_quat = Quat(c.target.linear());
  des_rot = c.motion_rotation;
  des_trans = c.motion_translation;
  motion_active = c.motion_active;
  motion_id = c.motion_id;
  state = c.task_state;
  action = c.task_action;
  phase = c.task_phase;
  fault = c.fault;
  pending = c.pending;
  for (int i = 0; i < kNumFingers; ++i) {
    finger[i].force_des = c.finger[i].force_desired;
    finger[i].role = static_cast<int>(c.finger[i].role);
    finger[i].primitive = c.finger[i].primitive;
  }
  for (int k = 0; k < kNumJoints; ++k) joint[k].q_des = c.q_desired[k];
}

const std::vector<ColumnGroup>& Groups() { return kGroups; }

const ColumnGroup& Group(Col c) {
  for (const ColumnGroup& g : kGroups)
    if (g.id == c) return g;
  throw std::logic_error("trace column group missing from the table");
}

std::string Name(Col c, int index, int component) {
  const ColumnGroup& g = Group(c);
  return Prefix(g.per, index) + g.name + Suffix(g.shape, component);
}

std::string Name(Col c, Finger f, int component) { return Name(c, Index(f), component); }

std::string GroupName(Col c) {
  const ColumnGroup& g = Group(c);
  const char* prefix[] = {"", "finger/X/", "joint/XN/"};
  return prefix[static_cast<int>(g.per)] + std::string(g.name);
}

const std::vector<std::string>& Names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Slot& s : Slots()) out.push_back(ColumnName(s));
    return out;
  }();
  return names;
}

void DeclareColumns(TraceWriter* w) {
  const std::vector<std::string>& names = Names();
  for (size_t i = 1; i < names.size(); ++i) w->Add(names[i]);
}

void WriteRecord(const TraceRecord& r, TraceWriter* w) {
  const std::vector<Slot>& slots = Slots();
  for (size_t i = 0; i < slots.size(); ++i) w->Set(static_cast<int>(i), slots[i].Get(r));
  w->EndRow();
}

RecordReader::RecordReader(const TraceTable& t) {
  for (const std::string& name : Names()) {
    const auto i = t.Find(name);
    columns_.push_back(i ? &t.Column(*i) : nullptr);
  }
}

TraceRecord RecordReader::At(size_t row) const {
  TraceRecord r;
  const std::vector<Slot>& slots = Slots();
  for (size_t i = 0; i < slots.size(); ++i)
    if (columns_[i]) slots[i].Set(&r, (*columns_[i])[row]);
  return r;
}

bool RecordReader::Has(Col c) const {
  const std::vector<Slot>& slots = Slots();
  for (size_t i = 0; i < slots.size(); ++i)
    if (slots[i].group->id == c && !columns_[i]) return false;
  return true;
}

void RecordReader::Require(Col c) const {
  const std::vector<Slot>& slots = Slots();
  for (size_t i = 0; i < slots.size(); ++i)
    if (slots[i].group->id == c && !columns_[i])
      throw std::out_of_range("trace has no column '" + Names()[i] + "'");
}

std::string ColumnsMarkdown() {
  std::string md = "| column | unit | source | meaning |\n|---|---|---|---|\n";
  for (const ColumnGroup& g : kGroups)
    md += "| `" + Pattern(g) + "` | " + (*g.unit ? g.unit : "-") + " | " + SourceName(g.source) +
          " | " + g.meaning + (g.codes ? " (codes below)" : "") + " |\n";
  md += "\nCodes of the coded columns (the trace keeps the numbers, PlotJuggler plots them):\n\n";
  md += "| column | code: name |\n|---|---|\n";
  for (const ColumnGroup& g : kGroups) {
    if (!g.codes) continue;
    md += "| `" + Pattern(g) + "` |";
    const std::vector<CodeName> codes = g.codes();
    for (size_t i = 0; i < codes.size(); ++i)
      md += (i ? ", " : " ") + std::to_string(codes[i].value) + ": " + codes[i].name;
    md += " |\n";
  }
  return md;
}

}  // namespace inhand::trace
