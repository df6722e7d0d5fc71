// DMPL primitives against a tiny stand-in plant: the real hand's kinematics with perfect joint
// servos, and one fingertip meeting a rigid wall through a servo spring (force = k x depth of
// the commanded tip behind the wall).
#include "core/task/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/controller/test_util.h"

namespace inhand {
namespace {

using testing::Hand;

class WallPlant {
 public:
  WallPlant(Finger f, const JointVector& q0, const Vec3& w0, const Vec3& n, double k)
      : finger_(f), w0_(w0), n_(n), k_(k), ik_(Hand(), Exact()) {
    frame.q = q0;
    Step(q0, 0.0);
  }
  void Step(const JointVector& q_des, double dt) {
    frame.t += dt;
    frame.q = q_des;
    const FingerJoints qf = HandModel::Slice(q_des, finger_);
    const Vec3 x_cmd = Hand().TipPosition(finger_, qf);
    const double r = Hand().tip_radius(finger_);
    const double depth = r - (x_cmd - w0_).dot(n_);
    TactileReading& tac = frame.tactile[Index(finger_)];
    tac = TactileReading{};
    if (depth <= 0) return;
    const Vec3 x = x_cmd + depth * n_;
    HandModel::Place(finger_, ik_.Solve(finger_, x, qf, qf).q, &frame.q);
    tac.force = k_ * depth;
    tac.in_contact = tac.force > 0.02;
    tac.point = x - r * n_;
  }
  double force() const { return frame.tactile[Index(finger_)].force; }
  Vec3 tip() const { return Hand().TipPosition(finger_, HandModel::Slice(frame.q, finger_)); }
  SensorFrame frame;

 private:
  static IkConfig Exact() {
    IkConfig c;
    c.max_iterations = 30;
    c.max_joint_step = 10;
    c.null_gain = 0;
    return c;
  }
  Finger finger_;
  Vec3 w0_, n_;
  double k_;
  FingerIk ik_;
};

class PrimitiveTest : public ::testing::Test {
 protected:
  static constexpr Finger kF = Finger::kMiddle;
  static constexpr double kDt = 0.002;
  PrimitiveTest() : local_(Hand(), LocalControllerConfig{}) {
    q0_ = testing::GraspPosture();
    HandModel::Place(kF, FingerJoints(0, 0.5, 0.6, 0.6), &q0_);
    tip0_ = Hand().TipPosition(kF, HandModel::Slice(q0_, kF));
    // a wall 1 cm in front of the fingertip, facing it
    wall_ = tip0_ + Vec3(0.01 + Hand().tip_radius(kF), 0, 0);
  }
  // runs `p` on the middle finger until it converges or `seconds` pass; returns the time
  double Run(FingerPrimitive* p, WallPlant* plant, double seconds, std::vector<double>* forces,
             bool stop = true) {
    const double t0 = plant->frame.t;
    while (plant->frame.t - t0 < seconds) {
      FingerView v;
      v.t = plant->frame.t;
      v.tip = plant->tip();
      v.tactile = plant->frame.tactile[Index(kF)];
      v.force_desired = last_.finger[Index(kF)].force_desired;
      v.direction = last_.finger[Index(kF)].direction;
      std::array<FingerAssignment, kNumFingers> a{};
      a[Index(kF)] = p->Assign(v);
      if (stop && p->Converged()) return plant->frame.t - t0;
      last_ = local_.Step(plant->frame, ObjectTarget{}, a);
      plant->Step(last_.q_desired, kDt);
      if (forces) forces->push_back(plant->force());
    }
    return -1;
  }
  LocalManipulationController local_;
  LocalOutput last_;
  JointVector q0_;
  Vec3 tip0_, wall_;
};

TEST_F(PrimitiveTest, PositionControlReachesAFreePoint) {
  WallPlant plant(kF, q0_, wall_ + Vec3(1, 0, 0), -Vec3::UnitX(), 150);  // wall out of reach
  local_.Reset(plant.frame);
  const Vec3 goal = tip0_ + Vec3(-0.01, 0.01, 0.015);
  FingerPositionControl p(goal, false, ConvergenceConfig{});
  EXPECT_GT(Run(&p, &plant, 3.0, nullptr), 0.0);
  EXPECT_LT((plant.tip() - goal).norm(), 0.002);
  EXPECT_EQ(p.kind(), PrimitiveKind::kPosition);
  EXPECT_EQ(p.role(), FingerRole::kFree);
}

TEST_F(PrimitiveTest, PositionControlStopsOnContact) {
  WallPlant plant(kF, q0_, wall_, -Vec3::UnitX(), 150);
  local_.Reset(plant.frame);
  FingerPositionControl p(tip0_ + Vec3(0.03, 0, 0), true, ConvergenceConfig{});
  EXPECT_GT(Run(&p, &plant, 3.0, nullptr), 0.0);
  EXPECT_TRUE(plant.frame.tactile[Index(kF)].in_contact);
}

TEST_F(PrimitiveTest, CompositeControlContactsAPointWithASetForce) {
  WallPlant plant(kF, q0_, wall_, -Vec3::UnitX(), 150);
  local_.Reset(plant.frame);
  FingerCompositeControl p(tip0_ + Vec3(0.01, 0, 0), Vec3::UnitX(), 0.01, 0.5, false,
                           ConvergenceConfig{});
  EXPECT_GT(Run(&p, &plant, 4.0, nullptr), 0.0);
  EXPECT_TRUE(p.touched());
  // keep it running: no static error
  std::vector<double> f;
  Run(&p, &plant, 2.0, &f, false);
  EXPECT_NEAR(plant.force(), 0.5, 0.01) << last_.finger[2].ik_residual;
  EXPECT_EQ(p.role(), FingerRole::kGrip);
}

TEST_F(PrimitiveTest, HybridControlExploresWithASmallForce) {
  WallPlant plant(kF, q0_, wall_, -Vec3::UnitX(), 150);
  local_.Reset(plant.frame);
  FingerCompositeControl touch(tip0_ + Vec3(0.01, 0, 0), Vec3::UnitX(), 0.01, 0.1, false,
                               ConvergenceConfig{});
  ASSERT_GT(Run(&touch, &plant, 4.0, nullptr), 0.0);
  // slide 1.5 cm along the wall at 0.1 N
  const Vec3 goal = plant.tip() + Vec3(0, 0.015, 0.0);
  FingerHybridControl p(goal, 0.1, ConvergenceConfig{});
  std::vector<double> f;
  EXPECT_GT(Run(&p, &plant, 4.0, &f), 0.0);
  double sq = 0;
  for (double v : f) sq += (v - 0.1) * (v - 0.1);
  EXPECT_LT(std::sqrt(sq / f.size()), 0.03);
  EXPECT_LT((plant.tip() - goal).norm(), 0.003);
  EXPECT_EQ(p.role(), FingerRole::kExplore);
}

// slip (local_controller.h): a grip contact that stays put on the fingertip keeps s_i = 1; one
// whose sensed point runs over the fingertip faster than slip_speed raises s_i, which relaxes
// back once the point stops
TEST_F(PrimitiveTest, AContactRunningOverTheFingertipRaisesItsSlipFactor) {
  LocalControllerConfig config;
  config.slip_speed = 0.005;
  LocalManipulationController local(Hand(), config);
  // the wall just touching the fingertip (0.5 mm deep), so the grip law presses from the start
  WallPlant plant(kF, q0_, tip0_ + Vec3(Hand().tip_radius(kF) - 0.0005, 0, 0), -Vec3::UnitX(), 150);
  local.Reset(plant.frame);
  std::array<FingerAssignment, kNumFingers> a{};
  a[Index(kF)].law = PrimitiveKind::kComposite;
  a[Index(kF)].force = 0.5;
  Vec3 offset = Vec3::Zero();  // the sensed point's run over the fingertip
  auto run = [&](double seconds, const Vec3& speed) {
    for (double t = 0; t < seconds; t += kDt) {
      offset += speed * kDt;
      plant.frame.tactile[Index(kF)].point += offset;
      const LocalOutput out = local.Step(plant.frame, ObjectTarget{}, a);
      plant.Step(out.q_desired, kDt);
    }
  };
  run(2.0, Vec3::Zero());
  ASSERT_TRUE(plant.frame.tactile[Index(kF)].in_contact);
  EXPECT_NEAR(local.slip(kF), 1.0, 1e-9);  // pressing, not sliding
  run(0.2, Vec3(0, 0.02, 0));              // 2 cm/s along the wall
  EXPECT_GT(local.slip_speed(kF), 0.015);
  EXPECT_GT(local.slip(kF), 1.4);
  run(4.0, Vec3::Zero());  // relaxes with slip_relax_time (2 s)
  EXPECT_LT(local.slip(kF), 1.2);
}

// relative slip (local_controller.h, slip_relative; contact_slip.h): four grip contacts on an
// object the fingertips hold still. The contact point running over a fingertip that does not
// move (what a tip rolling on the object shows) is no slide; the middle finger moving while the
// other three hold the object where it is slides its pad over it: only its s_i rises (the
// thumb's prediction from three fingers in one line is left out, contact_slip.h)
TEST(RelativeSlip, AFingerMovingAgainstTheObjectTheOthersHoldSlidesARollDoesNot) {
  JointVector q = testing::GraspPosture();
  Vec3 centre = Vec3::Zero();
  for (Finger f : kAllFingers) centre += Hand().TipPosition(f, HandModel::Slice(q, f)) / 4;
  SensorFrame frame;
  frame.q = q;
  for (Finger f : kAllFingers) {
    const Vec3 tip = Hand().TipPosition(f, HandModel::Slice(q, f));
    TactileReading& tac = frame.tactile[Index(f)];
    tac.in_contact = true;
    tac.force = 1.0;
    tac.point = tip + Hand().tip_radius(f) * (centre - tip).normalized();
  }
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : kAllFingers) a[Index(f)].law = PrimitiveKind::kComposite;
  LocalControllerConfig config;
  config.slip_speed = 0.0006;
  config.slip_relative = true;
  LocalManipulationController local(Hand(), config);
  local.Reset(frame);
  const int M = Index(Finger::kMiddle);
  const Vec3 start = frame.tactile[M].point;
  double t = 0;
  auto run = [&](double seconds, const Vec3& point_speed, double joint_speed) {
    for (double end = t + seconds; t < end; t += 0.002) {
      frame.t = t;
      frame.tactile[M].point += point_speed * 0.002;
      frame.q[M * kJointsPerFinger + 1] += joint_speed * 0.002;
      local.Step(frame, ObjectTarget{}, a);
    }
  };
  run(0.3, Vec3::Zero(), 0.0);
  for (Finger f : kAllFingers) EXPECT_NEAR(local.slip(f), 1.0, 1e-9);
  // 1 cm/s over the middle finger's pad, every fingertip still: a roll, not a slide
  run(0.3, Vec3(0, 0.01, 0), 0.0);
  EXPECT_GT((frame.tactile[M].point - start).norm(), 0.0025);
  for (Finger f : kAllFingers) EXPECT_NEAR(local.slip(f), 1.0, 1e-9) << Index(f);
  // the middle finger flexes at 0.1 rad/s, its contact point staying on the still object
  frame.tactile[M].point = start;
  run(0.01, Vec3::Zero(), 0.0);
  run(0.3, Vec3::Zero(), 0.1);
  EXPECT_GT(local.slip_speed(Finger::kMiddle), 0.002);
  EXPECT_GT(local.slip(Finger::kMiddle), 1.5);
  for (Finger f : {Finger::kThumb, Finger::kFore, Finger::kRing})
    EXPECT_NEAR(local.slip(f), 1.0, 1e-9) << Index(f);
}

// thumb and middle finger pinching an object between their tips in the grasp posture, 1 N
// each, held still (the object's pose: its centre, from vision)
constexpr Finger kT = Finger::kThumb, kM = Finger::kMiddle;
SensorFrame PinchFrame() { return testing::ThumbMiddleGrasp(); }

// the load floor (local_controller.h, load_floor): with the grip solver, a load the light
// grip's friction cannot carry (ρ = |L| / (μ n g) > 1) raises every contact's floor to
// min_force ρ^e; a light load (ρ <= 1) and e = 0 leave it at min_force
TEST(LoadFloor, TheSolversFloorRisesWithTheInferredLoadOnly) {
  // thumb and middle finger on a 2.5 cm object between them, 1 N each, held still; the
  // target sits `error` above the estimate, so the resultant integral (the inferred load L)
  // grows at resultant_i x error
  const Finger fingers[2] = {kT, kM};
  SensorFrame frame = PinchFrame();
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) a[Index(f)].law = PrimitiveKind::kComposite;
  // the last tick's smallest planned normal force and ρ, and the largest ρ of the run
  auto run = [&](double load_floor, double error, double* rho) {
    LocalControllerConfig config;
    config.grip_solver = true;
    config.normal_directions = true;
    config.force.min_force = 0.6;
    config.force.max_force = 10.0;
    config.max_resultant = 4.0;
    config.load_floor = load_floor;
    LocalManipulationController local(Hand(), config);
    local.Reset(frame);
    ObjectTarget object;
    object.active = true;
    object.estimate = object.target = object.previous = frame.object.pose;
    object.target.translation() += Vec3(0, 0, error);
    object.previous = object.target;
    double least = 1e9;
    *rho = 0.0;
    for (double t = 0; t < 1.0; t += 0.002) {
      frame.t = t;
      local.UpdateEstimate(frame);
      const LocalOutput out = local.Step(frame, object, a);
      if (!out.plan.valid) continue;
      *rho = std::max(*rho, local.load_ratio());
      least = 1e9;  // this tick's smallest planned normal force
      for (double m : out.plan.magnitude) least = std::min(least, m);
    }
    return std::make_pair(least, local.load_ratio());
  };
  // C = (0.4 / 1.5) x 2 contacts x 1 N = 0.53 N; 2 mm of error: L -> 2 N in 1 s, ρ ~3.7
  double rho = 0.0;
  const auto heavy = run(0.5, 0.002, &rho);
  EXPECT_GT(heavy.second, 3.0);
  EXPECT_GE(heavy.first, 0.6 * std::sqrt(heavy.second) - 1e-6);  // at the end: min_force √ρ
  EXPECT_GT(heavy.first, 1.0);
  // 0.1 mm: L -> 0.1 N, ρ < 1: the floor stays
  const auto light = run(0.5, 0.0001, &rho);
  EXPECT_LT(rho, 1.0);
  EXPECT_GT(rho, 0.0);
  // off: no ratio, the solver keeps its floor
  const auto off = run(0.0, 0.002, &rho);
  EXPECT_EQ(rho, 0.0);
  EXPECT_LT(off.first, heavy.first);
  EXPECT_LT(light.first, heavy.first);
}

// the resultant's anti-windup (local_controller.h, resultant_span; resultant_reach.h): thumb and
// middle finger pinch an object along one line, so their normals reach nothing across it; a
// pose error across that line winds the integral up to its bound without the key and not at
// all with it (φ = 0), while an error along the line is integrated either way
TEST(ResultantReach, TheIntegralDoesNotWindUpWhereTheNormalsDoNotReach) {
  const Finger fingers[2] = {kT, kM};
  SensorFrame frame = PinchFrame();
  const Vec3 line = (Hand().TipPosition(kM, HandModel::Slice(frame.q, kM)) -
                     Hand().TipPosition(kT, HandModel::Slice(frame.q, kT)))
                        .normalized();
  const Vec3 across = line.unitOrthogonal();
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) a[Index(f)].law = PrimitiveKind::kComposite;
  // the integral after 1 s with the target 2 mm off along `error`
  auto run = [&](double span, const Vec3& error) {
    LocalControllerConfig config;
    config.max_resultant = 4.0;
    config.resultant_span = span;
    config.span_friction = 0.0;
    LocalManipulationController local(Hand(), config);
    local.Reset(frame);
    ObjectTarget object;
    object.active = true;
    object.estimate = object.target = frame.object.pose;
    object.target.translation() += 0.002 * error;
    object.previous = object.target;
    for (double t = 0; t < 1.0; t += 0.002) {
      frame.t = t;
      local.UpdateEstimate(frame);
      local.Step(frame, object, a);
    }
    return local.resultant_integral();
  };
  // 2 mm at 1000 N/(m s): 2 N in 1 s
  EXPECT_GT(std::abs(run(0.0, across).dot(across)), 1.5);
  EXPECT_LT(run(0.1, across).norm(), 1e-6);
  EXPECT_GT(run(0.1, line).dot(line), 1.5);
  EXPECT_NEAR(run(0.1, line).dot(line), run(0.0, line).dot(line), 1e-9);
}

TEST(NoiseDeadband, AnErrorWithinTheVisionNoiseMovesTheContactsLessASagAsBefore) {
  // thumb and middle finger on a 2.5 cm object between them, both manipulating; the target
  // sits `error` beside the estimate; vision states its position noise `sigma`
  const Finger fingers[2] = {kT, kM};
  const SensorFrame frame = PinchFrame();
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) {
    a[Index(f)].law = PrimitiveKind::kComposite;
    a[Index(f)].manipulating = true;
  }
  // the thumb's command step in the third tick (vision frames 1/30 s apart: the estimator
  // states its noise from the second on)
  auto command = [&](double deadband, double gain, double error, double sigma) {
    LocalControllerConfig config;
    config.normal_directions = true;
    config.noise_deadband = deadband;
    config.position.translation_gain = gain;
    config.estimator.position_time = 1.0;
    LocalManipulationController local(Hand(), config);
    SensorFrame v = frame;
    v.object.position_sigma = Vec3::Constant(sigma);
    local.Reset(v);
    ObjectTarget object;
    object.active = true;
    object.estimate = object.target = object.previous = v.object.pose;
    object.target.translation() += Vec3(0, error, 0);
    object.previous = object.target;
    Vec3 x[3];
    for (int k = 0; k < 3; ++k) {
      v.t = v.object.stamp = k / 30.0;
      local.UpdateEstimate(v);
      x[k] = local.Step(v, object, a).finger[Index(kT)].x_cmd;
    }
    return Vec3(x[2] - x[1]);
  };
  // the feedback's share of the command: against the same run without translation feedback
  auto feedback = [&](double deadband, double error, double sigma) {
    return (command(deadband, 0.03, error, sigma) - command(deadband, 0.0, error, sigma)).norm();
  };
  // 0.5 cm vision: the estimate keeps ~0.7 mm per axis, 1.2 mm in all; c 1.5: s = 1.8 mm
  const double sigma = 0.005;
  ASSERT_GT(feedback(0.0, 0.0005, sigma), 1e-6);
  // 0.5 mm: within the noise, (0.5² / (0.5² + 1.8²)) ~ 7 % of the feedback
  EXPECT_LT(feedback(1.5, 0.0005, sigma), 0.15 * feedback(0.0, 0.0005, sigma));
  // 8 mm (a released weight's sag): ~95 %
  EXPECT_GT(feedback(1.5, 0.008, sigma), 0.9 * feedback(0.0, 0.008, sigma));
  // exact vision: nothing changes
  EXPECT_EQ(command(1.5, 0.03, 0.0005, 0.0), command(0.0, 0.03, 0.0005, 0.0));
}

// rolling_motion (local_controller.h): an object rotation moves the contact point as a material
// point (eq. 2); with k = 1 the tip centre moves as one instead, so the moved tip keeps its
// place against the moved contact (c' - p' = R (c - p): the normal turns with the object and
// the contact keeps its place on it), while k = 0 keeps c - p fixed in the palm frame (the
// tip rolls); a pure translation moves both alike
TEST(RollingMotion, TheTipCentreMovesWithTheObjectAndTheNormalTurnsWithIt) {
  const Finger fingers[2] = {kT, kM};
  SensorFrame frame = PinchFrame();
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) {
    a[Index(f)].law = PrimitiveKind::kComposite;
    a[Index(f)].manipulating = true;
  }
  const Vec3 c = Hand().TipPosition(kT, HandModel::Slice(frame.q, kT));
  const Vec3 p = frame.tactile[Index(kT)].point;
  const Vec3 across = (p - c).unitOrthogonal();
  // the thumb's command after one tick of the object moving by (rotation, translation)
  auto command = [&](double k, const Vec3& rotation, const Vec3& translation) {
    LocalControllerConfig config;
    config.normal_directions = true;
    config.rolling_motion = k;
    config.position.rotation_gain = config.position.translation_gain = 0.0;
    LocalManipulationController local(Hand(), config);
    local.Reset(frame);
    ObjectTarget object;
    object.active = true;
    object.estimate = object.previous = frame.object.pose;
    object.target = ObjectMotionProfile::Apply(frame.object.pose, rotation, translation);
    return local.Step(frame, object, a).finger[Index(kT)].x_cmd;
  };
  const Vec3 still = command(0.0, Vec3::Zero(), Vec3::Zero());
  ASSERT_EQ(command(1.0, Vec3::Zero(), Vec3::Zero()), still);
  const double theta = 0.003;  // within max_step_rotation: one tick does it all
  const Eigen::Matrix3d R = RotationFromVector(theta * across);
  const Vec3 o = frame.object.pose.translation();
  const Vec3 p_moved = o + R * (p - o);
  // k = 0: the tip centre moves by the contact's displacement, c - p stays in the palm frame
  const Vec3 paper = command(0.0, theta * across, Vec3::Zero()) - still;
  EXPECT_LT((c + paper - p_moved - (c - p)).norm(), 1e-12);
  // k = 1: it moves as a material point, c' - p' = R (c - p)
  const Vec3 rolling = command(1.0, theta * across, Vec3::Zero()) - still;
  EXPECT_LT((c + rolling - p_moved - R * (c - p)).norm(), 1e-12);
  // the two differ by (R - I)(c - p): about r θ (12 mm x 3 mrad = 36 µm), across the normal
  const Vec3 d = rolling - paper;
  EXPECT_NEAR(d.norm(), Hand().tip_radius(kT) * theta, 1e-6);
  EXPECT_LT(std::abs(d.dot((p - c).normalized())), 1e-6);
  // k = 0.5: half of it
  EXPECT_LT((command(0.5, theta * across, Vec3::Zero()) - still - paper - 0.5 * d).norm(), 1e-12);
  // a translation: no difference
  const Vec3 t(0.0003, -0.0002, 0.0001);
  EXPECT_LT((command(1.0, Vec3::Zero(), t) - command(0.0, Vec3::Zero(), t)).norm(), 1e-15);
}

// the controllers of the link-law tests: normal force directions, no pose feedback (the
// commands then follow the feedforward motion only), the link keys as given
std::unique_ptr<LocalManipulationController> LinkLawController(bool reaction, bool lean, double k,
                                                               bool link) {
  LocalControllerConfig config;
  config.normal_directions = true;
  config.link_reaction = reaction;
  config.link_lean = lean;
  config.rolling_motion = k;
  config.link_motion = link;
  config.position.rotation_gain = config.position.translation_gain = 0.0;
  return std::make_unique<LocalManipulationController>(Hand(), config);
}

// a manipulation target turning the object at `pose` by the rotation vector `turn` each tick
ObjectTarget TurningTarget(const Pose& pose, const Vec3& turn) {
  ObjectTarget object;
  object.active = true;
  object.estimate = object.previous = pose;
  object.target = ObjectMotionProfile::Apply(pose, turn, Vec3::Zero());
  return object;
}

// link_reaction (local_controller.h): a manipulating grip finger whose link skin senses the
// object moves from then on as rolling_motion 1 + link_motion would move it, until its
// manipulation ends; without a link touch it moves as the paper's eq. (2) does
TEST(LinkReaction, ALinkTouchFixesThatFingerToTheObjectUntilItsManipulationEnds) {
  const Finger fingers[2] = {kT, kM};
  const SensorFrame frame = PinchFrame();
  SensorFrame touched = frame;
  touched.link_tactile[Index(kT)] = LinkTactileReading{true, 0.3, 3};
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : fingers) {
    a[Index(f)].law = PrimitiveKind::kComposite;
    a[Index(f)].manipulating = true;
  }
  const Vec3 c = Hand().TipPosition(kT, HandModel::Slice(frame.q, kT));
  const Vec3 across = (frame.tactile[Index(kT)].point - c).unitOrthogonal();
  auto make = [](bool reaction, double k, bool link) {
    return LinkLawController(reaction, false, k, link);
  };
  const ObjectTarget object = TurningTarget(frame.object.pose, 0.003 * across);
  auto step = [&](LocalManipulationController& local, const SensorFrame& f,
                  const std::array<FingerAssignment, kNumFingers>& assign) {
    return local.Step(f, object, assign);
  };
  auto reacting = make(true, 0.0, false), fixed = make(false, 1.0, true),
       paper = make(true, 0.0, false), plain = make(false, 0.0, false);
  for (auto* l : {reacting.get(), fixed.get(), paper.get(), plain.get()}) l->Reset(frame);
  // the touch: the thumb moves as the fixed finger does (tip centre and distal joint), M too
  // (it is rigid in neither: its command is the plain one in both)
  const LocalOutput r1 = step(*reacting, touched, a), f1 = step(*fixed, frame, a);
  const LocalOutput p1 = step(*paper, frame, a), n1 = step(*plain, frame, a);
  EXPECT_EQ(r1.finger[Index(kT)].x_cmd, f1.finger[Index(kT)].x_cmd);
  EXPECT_EQ(HandModel::Slice(r1.q_desired, kT), HandModel::Slice(f1.q_desired, kT));
  EXPECT_EQ(r1.finger[Index(kM)].x_cmd, n1.finger[Index(kM)].x_cmd);
  // without a touch the key changes nothing, and the fixed finger differs from the rolling one
  EXPECT_EQ(p1.finger[Index(kT)].x_cmd, n1.finger[Index(kT)].x_cmd);
  EXPECT_EQ(p1.q_desired, n1.q_desired);
  ASSERT_GT((f1.finger[Index(kT)].x_cmd - n1.finger[Index(kT)].x_cmd).norm(), 1e-6);
  // latched: the skin reads nothing in the next tick, the thumb still moves as the fixed one
  const LocalOutput r2 = step(*reacting, frame, a), f2 = step(*fixed, frame, a);
  EXPECT_EQ(r2.finger[Index(kT)].x_cmd, f2.finger[Index(kT)].x_cmd);
  // the manipulation ends (a tick holding): the latch is gone; the next manipulating tick moves
  // the thumb's command by the rolling law's step, not the fixed one's
  std::array<FingerAssignment, kNumFingers> holding = a;
  for (Finger f : fingers) holding[Index(f)].manipulating = false;
  step(*reacting, frame, holding);
  step(*fixed, frame, holding);
  step(*plain, frame, holding);
  const Vec3 x_r = step(*reacting, frame, holding).finger[Index(kT)].x_cmd;
  const Vec3 x_f = step(*fixed, frame, holding).finger[Index(kT)].x_cmd;
  const Vec3 d_r = step(*reacting, frame, a).finger[Index(kT)].x_cmd - x_r;
  const Vec3 d_f = step(*fixed, frame, a).finger[Index(kT)].x_cmd - x_f;
  const Vec3 x_n = step(*plain, frame, holding).finger[Index(kT)].x_cmd;
  const Vec3 d_n = step(*plain, frame, a).finger[Index(kT)].x_cmd - x_n;
  EXPECT_LT((d_r - d_n).norm(), 1e-9);
  EXPECT_GT((d_f - d_n).norm(), 1e-6);
}

// normal_rate (local_controller.h): under a tactile point of stated accuracy σ the normal's EMA
// weight is the steady-state Kalman gain of its random walk, at most normal_filter; exact
// sensing (or normal_rate 0) keeps normal_filter
TEST(NormalFilterWeight, IsTheSteadyKalmanGainOfTheNormalsWalkUnderTheStatedTactileNoise) {
  const double R = 0.012, dt = 0.002;
  EXPECT_EQ(NormalFilterWeight(0.2, 1.0, 0.0, R, dt), 0.2);     // exact sensing
  EXPECT_EQ(NormalFilterWeight(0.2, 0.0, 0.0005, R, dt), 0.2);  // off
  // 0.5 mm on a 12 mm pad (2.4 deg a sample), the normal turning 1 rad/s: about 0.047
  const double w = NormalFilterWeight(0.2, 1.0, 0.0005, R, dt);
  EXPECT_NEAR(w, 0.0468, 5e-4);
  // the gain of a Kalman filter in steady state: the prior variance P- = w r / (1 - w) comes
  // back after the update ((1 - w) P-) and one step of the walk (+ q)
  const double q = std::pow(1.0 * dt, 2), r = std::pow(0.0005 / R, 2);
  const double prior = w * r / (1 - w);
  EXPECT_NEAR((1 - w) * prior + q, prior, 1e-15);
  // more noise, less weight; a fast walk or tiny noise: no more than normal_filter
  EXPECT_LT(NormalFilterWeight(0.2, 1.0, 0.001, R, dt), w);
  EXPECT_EQ(NormalFilterWeight(0.2, 1000.0, 0.0005, R, dt), 0.2);
  EXPECT_EQ(NormalFilterWeight(0.2, 1.0, 1e-9, R, dt), 0.2);
}

// point_filter (local_controller.h): under a tactile point of stated accuracy σ the contact
// point the planners read is the sample low-passed on the pad with PadWalkGain; its scatter
// about the true contact is that of a first-order filter, σ sqrt(g / (2 - g)) per axis. Exact
// sensing, or the key off, reads the sample itself, bit for bit.
TEST(PointFilter, TheContactPointUnderStatedTactileNoiseIsTheSampleLowPassedOnThePad) {
  const double R = Hand().tip_radius(kT), dt = 0.002, sigma = 0.0005;
  EXPECT_EQ(PadWalkGain(1.0, 0.0, R, dt), 1.0);    // exact sensing
  EXPECT_EQ(PadWalkGain(0.0, sigma, R, dt), 1.0);  // normal_rate off
  const double g = PadWalkGain(1.0, sigma, R, dt);
  EXPECT_EQ(g, NormalFilterWeight(1.0, 1.0, sigma, R, dt));  // the normal's gain, uncapped
  ASSERT_LT(g, 0.1);
  const SensorFrame base = PinchFrame();
  const Vec3 truth = base.tactile[Index(kT)].point;
  std::array<FingerAssignment, kNumFingers> a{};
  a[Index(kT)].law = a[Index(kM)].law = PrimitiveKind::kComposite;
  ObjectTarget object;
  object.active = true;
  object.estimate = object.target = object.previous = base.object.pose;
  // the thumb's contact point read by the planners after each tick, the thumb's samples
  // drawn about the true point (seeded), with `stated` the accuracy the sensor states
  auto run = [&](bool filter, double stated, std::vector<Vec3>* samples) {
    LocalControllerConfig config;
    config.normal_rate = 1.0;
    config.point_filter = filter;
    LocalManipulationController local(Hand(), config);
    SensorFrame frame = base;
    local.Reset(frame);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<Vec3> read;
    for (int k = 0; k < 1500; ++k) {
      frame.t = k * dt;
      frame.tactile[Index(kT)].point = truth + Vec3(noise(rng), noise(rng), noise(rng));
      frame.tactile[Index(kT)].point_sigma = stated;
      if (samples) samples->push_back(frame.tactile[Index(kT)].point);
      local.Step(frame, object, a);
      read.push_back(local.contact_point(kT));
    }
    return read;
  };
  std::vector<Vec3> samples;
  const std::vector<Vec3> filtered = run(true, sigma, &samples);
  const std::vector<Vec3> exact = run(true, 0.0, nullptr), off = run(false, sigma, nullptr);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ASSERT_EQ(exact[k], samples[k]) << k;
    ASSERT_EQ(off[k], samples[k]) << k;
  }
  // the scatter after the filter has settled (10 time constants) against the samples'
  double sum = 0.0, raw = 0.0;
  int n = 0;
  for (std::size_t k = static_cast<std::size_t>(10 / g); k < filtered.size(); ++k, ++n) {
    sum += (filtered[k] - truth).squaredNorm();
    raw += (samples[k] - truth).squaredNorm();
  }
  const double rms = std::sqrt(sum / n), rms_raw = std::sqrt(raw / n);
  EXPECT_NEAR(rms_raw, std::sqrt(3.0) * sigma, 0.1 * sigma);
  EXPECT_NEAR(rms, std::sqrt(3.0) * sigma * std::sqrt(g / (2 - g)), 0.05 * sigma);
  EXPECT_LT(rms, 0.25 * rms_raw);
}

// the laws for uncertain contact points (point_filter, moment_band, grip_stick) act only
// where the sensor states an accuracy: under exact sensing a grip-solver grasp turning its
// object commands the same joints, bit for bit, with them on or off; stated, they change it
TEST(PointNoiseLaws, UnderExactSensingTheyChangeNothing) {
  const SensorFrame base = PinchFrame();
  std::array<FingerAssignment, kNumFingers> a{};
  for (Finger f : {kT, kM}) {
    a[Index(f)].law = PrimitiveKind::kComposite;
    a[Index(f)].manipulating = true;
  }
  const ObjectTarget object = TurningTarget(base.object.pose, Vec3(0.002, 0, 0));
  auto run = [&](bool laws, double stated) {
    LocalControllerConfig config;
    config.grip_solver = config.normal_directions = true;
    config.normal_rate = 1.0;
    config.point_filter = config.moment_band = laws;
    config.grip_stick = laws ? 0.01 : 0.0;
    LocalManipulationController local(Hand(), config);
    SensorFrame frame = base;
    local.Reset(frame);
    std::vector<JointVector> q;
    for (int k = 0; k < 200; ++k) {
      frame.t = k * 0.002;
      for (Finger f : {kT, kM}) frame.tactile[Index(f)].point_sigma = stated;
      q.push_back(local.Step(frame, object, a).q_desired);
    }
    return q;
  };
  const auto on = run(true, 0.0), off = run(false, 0.0);
  for (std::size_t k = 0; k < on.size(); ++k) ASSERT_EQ(on[k], off[k]) << k;
  const auto stated_on = run(true, 0.0005), stated_off = run(false, 0.0005);
  EXPECT_NE(stated_on.back(), stated_off.back());
}

// link_lean (local_controller.h): a grip finger that starts manipulating with its last link
// leaning over its contact's tangent plane ((c - d)·n < 0) moves every grip finger as
// rolling_motion 1 + link_motion would, from that tick until the manipulation ends; a finger
// pointing into the object, or the key off, leaves the paper's eq. (2)
TEST(LinkLean, ALastLinkLeaningOverTheContactPlaneAtTheStartFixesTheGraspToTheObject) {
  const Finger fingers[2] = {kT, kM};
  const SensorFrame base = PinchFrame();
  const FingerJoints qt = HandModel::Slice(base.q, kT);
  const Vec3 c = Hand().TipPosition(kT, qt);
  const Vec3 d = Hand().Frames(kT, qt)[kJointsPerFinger - 1].translation();
  const Vec3 along = (c - d).normalized();  // the last link, distal joint -> tip centre
  const Vec3 n0 = base.tactile[Index(kT)].point - c;
  const Vec3 side = (n0 - n0.dot(along) * along).normalized();  // across the last link
  // the thumb's contact on its pad, the normal 0.1 rad behind (leaning) or ahead of the link
  auto touching = [&](double tilt) {
    SensorFrame f = base;
    const Vec3 n = (std::cos(tilt) * side + std::sin(tilt) * along).normalized();
    f.tactile[Index(kT)].point = c + Hand().tip_radius(kT) * n;
    return f;
  };
  const SensorFrame leaning = touching(-0.1), pointing = touching(0.1);
  ASSERT_LT((c - d).dot(leaning.tactile[Index(kT)].point - c), 0.0);
  ASSERT_GT((c - d).dot(pointing.tactile[Index(kT)].point - c), 0.0);
  using Assignments = std::array<FingerAssignment, kNumFingers>;
  Assignments a{};
  for (Finger f : fingers) {
    a[Index(f)].law = PrimitiveKind::kComposite;
    a[Index(f)].manipulating = true;
  }
  Assignments holding = a;
  for (Finger f : fingers) holding[Index(f)].manipulating = false;
  auto make = [](bool lean, double k, bool link) {
    return LinkLawController(false, lean, k, link);
  };
  const ObjectTarget object = TurningTarget(base.object.pose, 0.003 * side.cross(along));
  // M carries, the thumb holds (it joins later)
  Assignments m_only = a;
  m_only[Index(kT)].manipulating = false;
  // the commands of both fingers and the joint targets after a run of frames, each with the
  // fingers' assignments (run_with) or with all manipulating / all holding (run)
  using Ticks = std::vector<std::pair<const SensorFrame*, const Assignments*>>;
  auto run_with = [&](LocalManipulationController& local, const Ticks& ticks) {
    local.Reset(base);
    LocalOutput out;
    for (const auto& [frame, assign] : ticks) out = local.Step(*frame, object, *assign);
    return out;
  };
  auto run = [&](LocalManipulationController& local,
                 const std::vector<std::pair<const SensorFrame*, bool>>& ticks) {
    Ticks with;
    for (const auto& [frame, manipulating] : ticks)
      with.emplace_back(frame, manipulating ? &a : &holding);
    return run_with(local, with);
  };
  auto same = [](const LocalOutput& x, const LocalOutput& y) {
    return x.finger[Index(kT)].x_cmd == y.finger[Index(kT)].x_cmd &&
           x.finger[Index(kM)].x_cmd == y.finger[Index(kM)].x_cmd && x.q_desired == y.q_desired;
  };
  auto lean = make(true, 0.0, false), fixed = make(false, 1.0, true), plain = make(false, 0, false);
  auto off = make(false, 0.0, false);
  // leaning at the start: both fingers (M points into the object) move as the fixed grasp
  const LocalOutput l1 = run(*lean, {{&leaning, true}}), f1 = run(*fixed, {{&leaning, true}});
  const LocalOutput n1 = run(*plain, {{&leaning, true}});
  EXPECT_TRUE(same(l1, f1));
  ASSERT_GT((f1.finger[Index(kT)].x_cmd - n1.finger[Index(kT)].x_cmd).norm(), 1e-6);
  ASSERT_GT((f1.finger[Index(kM)].x_cmd - n1.finger[Index(kM)].x_cmd).norm(), 1e-6);
  // the key off, or the thumb pointing into the object: eq. (2)
  EXPECT_TRUE(same(run(*off, {{&leaning, true}}), n1));
  EXPECT_TRUE(same(run(*lean, {{&pointing, true}}), run(*plain, {{&pointing, true}})));
  // judged at the start: leaning later (the filtered normal has turned) does not latch,
  // pointing later does not unlatch
  std::vector<std::pair<const SensorFrame*, bool>> later = {{&pointing, true}};
  later.insert(later.end(), 30, {&leaning, true});
  EXPECT_TRUE(same(run(*lean, later), run(*plain, later)));
  EXPECT_TRUE(same(run(*lean, {{&leaning, true}, {&pointing, true}}),
                   run(*fixed, {{&leaning, true}, {&pointing, true}})));
  // a finger joining a grasp that already carries (a replan's) is not judged: the thumb leans
  // from its first tick, joins M in the second, and moves by eq. (2)
  const Ticks joins = {{&leaning, &m_only}, {&leaning, &a}};
  EXPECT_TRUE(same(run_with(*lean, joins), run_with(*plain, joins)));
  EXPECT_FALSE(same(run_with(*fixed, joins), run_with(*plain, joins)));
  // the manipulation ends (held while the filtered normal settles on the new contact): a new one
  // that starts pointing into the object steps the thumb's command by eq. (2), not as the
  // fixed grasp
  std::vector<std::pair<const SensorFrame*, bool>> ended = {{&leaning, true}};
  ended.insert(ended.end(), 30, {&pointing, false});
  std::vector<std::pair<const SensorFrame*, bool>> again = ended;
  again.emplace_back(&pointing, true);
  auto last_step = [&](LocalManipulationController& local) -> Vec3 {
    return run(local, again).finger[Index(kT)].x_cmd - run(local, ended).finger[Index(kT)].x_cmd;
  };
  EXPECT_LT((last_step(*lean) - last_step(*plain)).norm(), 1e-9);
  EXPECT_GT((last_step(*fixed) - last_step(*plain)).norm(), 1e-6);
}

// a grip finger turning explorer: the set force ramps down from the grip force, and "settled"
// is judged on the low-passed force, so a flickering 0.1 N reading still converges
TEST(FingerHybridControl, RampsDownFromTheGripForceAndSettlesOnTheFilteredForce) {
  ConvergenceConfig c;  // dwell 0.1 s, band max(25 %, 0.03 N), filter 0.03 s
  FingerHybridControl p(Vec3(0.08, 0, 0.09), 0.1, c, 0.4);
  FingerView v;
  v.tip = Vec3(0.08, 0, 0.09);
  v.direction = -Vec3::UnitZ();
  v.tactile.in_contact = true;
  v.force_desired = 0.9;  // what the grip asked for last tick
  v.tactile.force = 0.9;
  FingerAssignment a = p.Assign(v);
  EXPECT_EQ(a.law, PrimitiveKind::kHybrid);
  EXPECT_NEAR(a.force, 0.9, 1e-12);
  EXPECT_NEAR(p.ForceAt(0.2), 0.5, 1e-12);  // smoothstep half way
  EXPECT_NEAR(p.ForceAt(0.4), 0.1, 1e-12);
  EXPECT_NEAR(p.ForceAt(5.0), 0.1, 1e-12);
  // the reading alternates 0.06 / 0.14 N: every single sample is out of the 0.03 N band
  double t = 0, converged_at = -1;
  for (int k = 1; k <= 500 && converged_at < 0; ++k) {
    t = 0.002 * k;
    v.t = t;
    v.force_desired = a.force;
    v.tactile.force = std::max(0.0, p.ForceAt(t)) + (k % 2 ? 0.04 : -0.04);
    a = p.Assign(v);
    EXPECT_GE(a.force, 0.1 - 1e-12);
    if (p.Converged()) converged_at = t;
  }
  // not before the ramp is done (+ dwell), but soon after
  EXPECT_GT(converged_at, 0.4 + c.dwell - 1e-9);
  EXPECT_LT(converged_at, 0.4 + c.dwell + 0.15);
}

TEST(FingerHybridControl, NoRampWhenTheFingerAlreadyExplores) {
  FingerHybridControl p(Vec3::Zero(), 0.1, ConvergenceConfig{}, 0.4);
  FingerView v;
  v.tactile.in_contact = true;
  v.tactile.force = 0.1;
  v.force_desired = 0.1;
  double t = 0;
  for (int k = 0; k < 100 && !p.Converged(); ++k) {
    v.t = t = 0.002 * k;
    EXPECT_NEAR(p.Assign(v).force, 0.1, 1e-12);
  }
  EXPECT_TRUE(p.Converged());
  EXPECT_LT(t, 0.15);
}

TEST(ObjectCompositeManipulation, TargetsFollowTheProfile) {
  ObjectCompositeManipulation m(
      ObjectMotionProfile({{Vec3(0.2, 0, 0), Vec3::Zero(), 1.0}}, Interpolation::kLinear),
      {Finger::kThumb, Finger::kFore});
  Pose O0 = Pose::Identity();
  O0.translation() = Vec3(0.09, 0, 0.05);
  m.Start(O0, 0.0);
  ObjectTarget t = m.Target(O0, 0.5, false);
  EXPECT_TRUE(t.active);
  EXPECT_NEAR(Eigen::AngleAxisd(t.target.linear()).angle(), 0.1, 1e-12);
  t = m.Target(O0, 0.6, true);  // paused: no progress
  EXPECT_NEAR(Eigen::AngleAxisd(t.target.linear()).angle(), 0.1, 1e-12);
  EXPECT_FALSE(m.Done());
  t = m.Target(O0, 1.0, false);
  EXPECT_FALSE(m.Done());
  t = m.Target(O0, 1.2, false);
  EXPECT_TRUE(m.Done());
  EXPECT_TRUE(t.target.translation().isApprox(O0.translation()));
}

}  // namespace
}  // namespace inhand
