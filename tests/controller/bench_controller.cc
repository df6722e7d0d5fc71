// One control tick for four fingers: the local manipulation controller (planners, composite
// laws, IK) and the whole task layer on top of it. Target: <= 20 us per tick.
#include <benchmark/benchmark.h>

#include "core/control/local_controller.h"
#include "core/task/manipulation_controller.h"
#include "tests/controller/test_util.h"

namespace inhand {
namespace {

SensorFrame GraspFrame() {
  SensorFrame s;
  s.q = testing::GraspPosture();
  for (Finger f : kAllFingers) {
    const Vec3 tip = testing::Hand().TipPosition(f, HandModel::Slice(s.q, f));
    TactileReading& t = s.tactile[Index(f)];
    t.in_contact = true;
    t.force = 0.9;
    t.point = tip + 0.012 * (Vec3(0.09, 0, 0.05) - tip).normalized();
  }
  s.object.valid = true;
  s.object.pose.translation() = Vec3(0.09, 0, 0.05);
  return s;
}

void BM_LocalControllerTick(benchmark::State& state) {
  LocalManipulationController local(testing::Hand(), LocalControllerConfig{});
  SensorFrame s = GraspFrame();
  local.Reset(s);
  std::array<FingerAssignment, kNumFingers> a{};
  for (auto& x : a) {
    x.law = PrimitiveKind::kComposite;
    x.manipulating = true;
  }
  a[3].law = PrimitiveKind::kHybrid;
  a[3].force = 0.1;
  ObjectTarget target;
  target.active = true;
  target.estimate = s.object.pose;
  target.previous = s.object.pose;
  target.target = s.object.pose * Pose(Eigen::AngleAxisd(0.002, Vec3::UnitX()));
  for (auto _ : state) {
    s.t += 0.002;
    benchmark::DoNotOptimize(local.Step(s, target, a));
  }
}
BENCHMARK(BM_LocalControllerTick);

void BM_ManipulationControllerTick(benchmark::State& state) {
  ManipulationConfig c;
  SensorFrame s = GraspFrame();
  for (Finger f : kAllFingers)
    c.grasp.points[Index(f)] = testing::Hand().TipPosition(f, HandModel::Slice(s.q, f));
  ManipulationController ctl(testing::Hand(), c);
  ctl.Reset(s);
  for (auto _ : state) {
    s.t += 0.002;
    s.object.stamp = s.t;
    benchmark::DoNotOptimize(ctl.Step(s));
  }
}
BENCHMARK(BM_ManipulationControllerTick);

}  // namespace
}  // namespace inhand

BENCHMARK_MAIN();
