#include "core/scenario/controller_yaml.h"

#include "core/control/joint_grasp.h"

namespace inhand::scenario {
namespace {

JointVector ReadJointMap(const Reader& r, const std::string& key, const JointVector& fallback) {
  JointVector q = fallback;
  const Reader m = r.MapOr(key);
  for (Finger f : kAllFingers) {
    const std::string k(1, Letter(f));
    const auto d = fallback.segment<kJointsPerFinger>(Index(f) * kJointsPerFinger);
    const auto v = m.Doubles(k, {d[0], d[1], d[2], d[3]}, Range::Closed(-3.2, 3.2));
    if (v.size() != kJointsPerFinger) m.FailAt(k, "must have 4 joint angles");
    for (int j = 0; j < kJointsPerFinger; ++j) q[Index(f) * kJointsPerFinger + j] = v[j];
  }
  m.Finish();
  return q;
}

std::unique_ptr<Controller> BuildJointGrasp(const Reader& r, const HandModel& model) {
  JointGraspConfig c;
  c.q_close = ReadJointMap(r, "q_close", c.q_close);
  c.close_speed = r.Double("close_speed", c.close_speed, Range::OpenClosed(0, 20));
  c.grip_force = r.Double("grip_force", c.grip_force, Range::OpenClosed(0, 50));
  c.force_gain = r.Double("force_gain", c.force_gain, Range::Closed(0, 100));
  c.max_squeeze = r.Double("max_squeeze", c.max_squeeze, Range::Closed(0, 2));
  c.stable_tolerance = r.Double("stable_tolerance", c.stable_tolerance, Range::OpenClosed(0, 10));
  c.stable_time = r.Double("stable_time", c.stable_time, Range::Closed(0, 60));
  r.Finish();
  return std::make_unique<JointGrasp>(c);
}

}  // namespace

std::unique_ptr<Controller> BuildController(const Reader& block, const HandModel& model) {
  const std::string type = block.Choice("type", "joint_grasp", {"joint_grasp"});
  return BuildJointGrasp(block, model);
}

}  // namespace inhand::scenario
