// One control tick for four fingers: the local manipulation controller (planners, composite
// laws, IK) and the whole task layer on top of it. Target: <= 20 us per tick.
// The synthetic grasp's sensor frame never changes while the commands move, so the fingers
// drift open loop until the thumb's tip target is 1 cm out of reach and every IK solve runs to
// its iteration limit: the worst case of each law. bench_workbench's
// BM_ControllerOnSensorStream times the same controller on the sensor streams of real runs.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/control/finger_ik.h"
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

// range(0): 1 = the grip solver (LP, core/control/grip_solver.h), 2 = the solver with every key
// the shipped controller file sets (the default tick since stop 22; this grasp's last links
// lean over their contacts' planes, so since stop 25 every grip finger here takes link_lean's
// rigid path: a distal-joint target in each IK solve), 3 = the same keys with link_lean off (the
// tick of a grasp that does not lean: every committed scenario), range(1) its pyramid sides,
// range(2): 1 = the tangential force loop (core/control/servo_force.h, the hand's kp 2),
// range(3): the per-finger force bound (core/control/finger_bound.h): 1 = share 1 (here above
// every planned force: one bound per grip contact and tick), 2 = share 0.1 (every grip finger at
// its bound: the plan is made twice each tick, for the anti-windup)
void BM_LocalControllerTick(benchmark::State& state) {
  LocalControllerConfig config;
  config.grip_solver = state.range(0) != 0;
  if (state.range(0) >= 2) {  // the keys scenarios/paper/local_controller.yaml sets (stop 22)
    config.load_floor = 0.5;
    config.stiffness_push = 1.0;
    config.servo_kp = 2.0;
    config.force.max_force = 4.5;
    config.composite.max_force_offset = 0.06;
    config.max_resultant = 4.0;
    config.resultant_d = 20.0;
    config.uptake_time = 0.05;
    config.noise_deadband = 2.0;
    config.link_reaction = true;             // stop 24: costs nothing until a link touches
    config.link_lean = state.range(0) == 2;  // stop 25 (see above)
  }
  config.grip_edges = static_cast<int>(state.range(1));
  if (state.range(2) != 0) {
    config.tangential_gain = 20.0;
    config.servo.kp = 2.0;
  }
  if (state.range(3) != 0) {
    config.finger_bound = state.range(3) == 1 ? 1.0 : 0.1;
    config.servo.kp = 2.0;
  }
  LocalManipulationController local(testing::Hand(), config);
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
BENCHMARK(BM_LocalControllerTick)
    ->Args({0, 4, 0, 0})
    ->Args({0, 4, 0, 1})
    ->Args({0, 4, 0, 2})
    ->Args({1, 4, 0, 0})
    ->Args({1, 4, 0, 1})
    ->Args({1, 4, 0, 2})
    ->Args({1, 8, 0, 0})
    ->Args({1, 4, 1, 0})
    ->Args({2, 4, 0, 0})
    ->Args({3, 4, 0, 0});

// the grip solver alone: a 3-finger grasp of a 150 g sphere plus an explorer
void BM_GripSolver(benchmark::State& state) {
  const Vec3 o(0.085, 0, 0.055);
  std::vector<GripContact> c(4);
  const Vec3 d[4] = {{0.2, 0, -1}, {-0.3, 0.5, 1}, {-0.3, -0.5, 1}, {1, 0, 0}};
  for (int i = 0; i < 4; ++i) {
    c[i].point = o + 0.025 * d[i].normalized();
    c[i].normal = -d[i].normalized();
  }
  c[3].fixed_force = 0.1;
  const GripSolver solver({.edges = static_cast<int>(state.range(0))});
  const Vec3 R(0, 0, 1.47);
  const Vec3 M = (o - (c[0].point + c[1].point + c[2].point) / 3).cross(R);
  for (auto _ : state) benchmark::DoNotOptimize(solver.Solve(c, R, M, 1.0));
}
BENCHMARK(BM_GripSolver)->Arg(4)->Arg(8);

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

// the pose estimator over 500 Hz ticks with 0.05 rad orientation noise stated by vision, a frame
// every 17th tick (30 Hz), the grip contacts turning 0.002 rad about x per tick (the Fig. 8
// motion's pace): range(0) 0 = the scalar per-axis filter, 1 = with the carry bias (the 4-state
// filter per axis, the default of local_controller.yaml since stop 23)
void BM_PoseEstimatorTick(benchmark::State& state) {
  PoseEstimatorConfig c;
  c.orientation_drift = 0.002;
  c.innovation_bound = 3.0;
  if (state.range(0) != 0) {
    c.carry_bias = 0.2;
    c.carry_drift = 0.05;
  }
  PoseEstimator est(c);
  const std::array<bool, kNumFingers> grip = {true, true, true, true};
  const Vec3 o(0.085, 0, 0.055);
  const Vec3 d[4] = {{0.2, 0, -1}, {-0.3, 0.5, 1}, {0, 0, 1}, {-0.3, -0.5, 1}};
  PoseEstimate vision;
  vision.valid = true;
  vision.orientation_sigma = Vec3::Constant(0.05);
  vision.position_sigma = Vec3::Constant(0.005);
  double t = 0, angle = 0;
  int tick = 0;
  for (auto _ : state) {
    t += 0.002;
    angle = std::fmod(angle + 0.002, 0.2);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix();
    std::array<Vec3, kNumFingers> points;
    for (int i = 0; i < kNumFingers; ++i) points[i] = o + R * (0.025 * d[i].normalized());
    if (tick++ % 17 == 0) {
      vision.stamp = t;
      vision.pose.linear() = Eigen::AngleAxisd(angle + 0.01, Vec3::UnitX()).toRotationMatrix();
      vision.pose.translation() = o;
    }
    benchmark::DoNotOptimize(est.Update(vision, grip, points));
  }
}
BENCHMARK(BM_PoseEstimatorTick)->Arg(0)->Arg(1);

// one IK solve of a finger (the default ik block: 8 iterations, damping 0.01) towards a tip
// target 2 mm off, range(0): 0 = the posture pull, 1 = with a distal-joint target (link_motion,
// and the link reaction after a touch: one pass over the chain per iteration for the tip, the
// distal joint and both Jacobians)
void BM_FingerIkSolve(benchmark::State& state) {
  IkConfig c;
  c.damping = 0.01;
  c.max_iterations = 8;
  c.null_gain = 0.05;
  c.max_joint_step = 0.2;
  c.tolerance = 0.0;  // every iteration runs
  const FingerIk ik(testing::Hand(), c);
  const FingerJoints q = HandModel::Slice(testing::GraspPosture(), Finger::kFore);
  const Vec3 target = testing::Hand().TipPosition(Finger::kFore, q) + Vec3(0, 0.001, 0.002);
  const Vec3 link = ik.DistalJoint(Finger::kFore, q) + Vec3(0, 0.001, 0.002);
  const bool with_link = state.range(0) != 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(ik.Solve(Finger::kFore, target, q, q, with_link ? &link : nullptr));
}
BENCHMARK(BM_FingerIkSolve)->Arg(0)->Arg(1);

}  // namespace
}  // namespace inhand

BENCHMARK_MAIN();
