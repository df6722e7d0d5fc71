#include <gtest/gtest.h>

#include <cmath>

#include "core/control/composite_controller.h"

namespace inhand {
namespace {

// a fingertip behind a servo spring pressing on a rigid wall at x = wall (normal -x towards the
// finger): the tip stops at the wall and the force is k (x_cmd - wall) less a constant load
struct SpringContact {
  double wall = 0.1, k = 150.0, load = 0.0;
  Vec3 tip{0.095, 0, 0.05};
  double force = 0.0;
  void Step(const Vec3& x_cmd) {
    tip = x_cmd;
    force = std::max(0.0, k * (x_cmd.x() - wall) - load);
    if (tip.x() > wall) tip.x() = wall;
  }
};

double SettledForce(const CompositeConfig& c, double load, double f_des) {
  const CompositeController law(c);
  SpringContact plant;
  plant.load = load;
  FingerLawState s;
  s.x_cmd = plant.tip;
  law.StartForce(&s, plant.tip, Vec3::UnitX());
  for (int k = 0; k < 5000; ++k) {
    const Vec3 x = law.Composite(&s, plant.tip, Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), f_des,
                                 plant.force, 0.002);
    plant.Step(x);
  }
  return plant.force;
}

TEST(CompositeController, IntegralRemovesAConstantForceOffset) {
  CompositeConfig c;
  c.force_p = 0.002;
  c.force_i = 0.0;
  const double p_only = SettledForce(c, 0.4, 1.0);
  EXPECT_GT(std::abs(p_only - 1.0), 0.3);  // a P law leaves a static error
  c.force_i = 0.04;
  EXPECT_NEAR(SettledForce(c, 0.4, 1.0), 1.0, 1e-3);
  EXPECT_NEAR(SettledForce(c, 0.0, 0.1), 0.1, 1e-3);
}

// the force after `ticks` of a step of the set-point from 1 N to 3 N on the spring contact,
// the force channel feeding the step forward through `compliance` [m/N] (0: the PI alone)
double ForceAfterStep(double compliance, int ticks) {
  CompositeConfig c;
  c.force_p = 0.0005;
  c.force_i = 0.08;
  c.max_force_offset = 0.04;  // the tip starts 5 mm off the wall: 3 N needs 2.5 cm
  const CompositeController law(c);
  SpringContact plant;
  FingerLawState s;
  s.x_cmd = plant.tip;
  law.StartForce(&s, plant.tip, Vec3::UnitX(), 1.0);
  auto step = [&](double f_des) {
    plant.Step(law.Composite(&s, plant.tip, Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), f_des,
                             plant.force, 0.002, compliance));
  };
  for (int k = 0; k < 3000; ++k) step(1.0);
  EXPECT_NEAR(plant.force, 1.0, 1e-3);
  for (int k = 0; k < ticks; ++k) step(3.0);
  return plant.force;
}

TEST(CompositeController, FeedforwardThroughTheComplianceFollowsASetPointStep) {
  // the PI alone (Ki 0.08 m/(N s) against 150 N/m): a time constant of ~80 ms
  EXPECT_LT(ForceAfterStep(0.0, 10), 2.0);
  // the depth moves by the step over the finger's compliance: there within a tick (plus the
  // P term's 0.15 N on the first tick's 2 N error)
  EXPECT_NEAR(ForceAfterStep(1.0 / 150.0, 1), 3.0, 0.25);
  // a compliance off by a third: the integral removes the rest
  EXPECT_NEAR(ForceAfterStep(2.0 / 450.0, 1000), 3.0, 1e-3);
}

TEST(CompositeController, ForceChannelMovesAlongThePushDirection) {
  // a push direction with p·u = 1: the same depth along u, the command moved along p
  const CompositeController law;
  FingerLawState s;
  const Vec3 tip(0.1, 0, 0.05), u = Vec3::UnitX(), push(1.0, 0.5, 0.0);
  s.x_cmd = tip;
  law.StartForce(&s, tip, u);
  FingerLawState t = s;
  const Vec3 along = law.Composite(&s, tip, Vec3::Zero(), Vec3::Zero(), u, 1.0, 0.0, 0.002);
  const Vec3 pushed =
      law.Composite(&t, tip, Vec3::Zero(), Vec3::Zero(), u, 1.0, 0.0, 0.002, 0.0, push);
  const double depth = (along - tip).dot(u);
  EXPECT_GT(depth, 0.0);
  EXPECT_TRUE((pushed - tip).isApprox(push * depth, 1e-12));
}

TEST(CompositeController, PositionChannelMovesTheReference) {
  const CompositeController law;
  FingerLawState s;
  const Vec3 tip(0.1, 0, 0.05);
  s.x_cmd = tip;
  law.StartForce(&s, tip, Vec3::Zero());
  // no force channel (zero direction): the command is tip + ff + fb
  const Vec3 x =
      law.Composite(&s, tip, Vec3(0, 0.001, 0), Vec3(0, 0, 0.002), Vec3::Zero(), 1.0, 0.0, 0.002);
  EXPECT_TRUE(x.isApprox(tip + Vec3(0, 0.001, 0.002)));
}

TEST(CompositeController, HybridSlidesInTheTangentPlaneAndHoldsTheForce) {
  CompositeConfig c;
  const CompositeController law(c);
  SpringContact plant;
  plant.tip = Vec3(0.1, 0, 0.05);
  FingerLawState s;
  s.x_cmd = plant.tip;
  law.StartForce(&s, plant.tip, Vec3::UnitX());
  const Vec3 goal(0.1, 0.02, 0.04);
  double sq = 0;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    plant.Step(law.Hybrid(&s, plant.tip, goal, Vec3::UnitX(), 0.1, plant.force, 0.002));
    if (k > 500) {
      sq += std::pow(plant.force - 0.1, 2);
      ++n;
    }
  }
  EXPECT_LT((plant.tip - goal).norm(), 1e-3);
  EXPECT_LT(std::sqrt(sq / n), 0.01);
}

TEST(CompositeController, PositionLawIsSpeedBounded) {
  CompositeConfig c;
  c.max_speed = 0.05;
  const CompositeController law(c);
  FingerLawState s;
  s.x_cmd = Vec3::Zero();
  law.StartPosition(&s, Vec3::Zero());
  const Vec3 x = law.Position(&s, Vec3(1, 0, 0), 0.01);
  EXPECT_NEAR(x.norm(), 0.0005, 1e-12);
}

// a grip finger (1 N on the spring wall) becoming an explorer at 0.1 N: starting the hybrid law
// with the set-point scales the held depth, so the force is near 0.1 N within a few ticks
// instead of integrating down over a time constant
TEST(CompositeController, SwitchToASmallerForceScalesTheHeldDepth) {
  const CompositeController law;
  for (const bool scaled : {false, true}) {
    SpringContact plant;
    FingerLawState s;
    s.x_cmd = Vec3(plant.wall + 1.0 / plant.k, plant.tip.y(), plant.tip.z());  // holding 1 N
    plant.Step(s.x_cmd);
    ASSERT_NEAR(plant.force, 1.0, 1e-9);
    if (scaled) {
      law.StartForce(&s, plant.tip, Vec3::UnitX(), 0.1, plant.force);
    } else {
      law.StartForce(&s, plant.tip, Vec3::UnitX());
    }
    for (int k = 0; k < 5; ++k)  // 10 ms
      plant.Step(law.Hybrid(&s, plant.tip, plant.tip, Vec3::UnitX(), 0.1, plant.force, 0.002));
    if (scaled) {
      EXPECT_NEAR(plant.force, 0.1, 0.02);
    } else {
      EXPECT_GT(plant.force, 0.5);
    }
  }
}

// a finger that also carries a load (its own weight, 0.4 N into the wall's direction away):
// scaling the depth by f_des / f takes the load's share away too and the finger leaves the
// wall; with the servo's stiffness known only the contact's share (f - f_des) / k goes
TEST(CompositeController, ReleaseByTheServoStiffnessKeepsTheLoadShare) {
  const CompositeController law;
  for (const double stiffness : {0.0, 150.0}) {
    SpringContact plant;
    plant.load = 0.4;
    FingerLawState s;
    s.x_cmd = Vec3(plant.wall + 1.4 / plant.k, plant.tip.y() + 0.001, plant.tip.z());  // 1 N
    plant.Step(s.x_cmd);
    plant.tip.y() -= 0.001;  // the tip lags the command by 1 mm in the tangent plane
    ASSERT_NEAR(plant.force, 1.0, 1e-9);
    law.StartForce(&s, plant.tip, Vec3::UnitX(), 0.1, plant.force, stiffness);
    if (stiffness > 0) {
      EXPECT_NEAR(s.integral, (1.4 - 0.9) / plant.k, 1e-12);
      // the tangential lead is kept: the tangential force does not change at the switch
      EXPECT_NEAR(s.x_ref.y() - plant.tip.y(), 0.001, 1e-12);
    } else {
      EXPECT_NEAR(s.integral, 0.1 * 1.4 / plant.k, 1e-12);
      EXPECT_TRUE(s.x_ref.isApprox(plant.tip));
    }
    // one tick at the set force (no P step), so the command is the start's own
    const Vec3 x = law.Hybrid(&s, plant.tip, plant.tip, Vec3::UnitX(), 0.1, 0.1, 0.0);
    plant.Step(Vec3(x.x(), plant.tip.y(), plant.tip.z()));
    if (stiffness > 0) {
      EXPECT_NEAR(plant.force, 0.1, 1e-6);
    } else {
      EXPECT_EQ(plant.force, 0.0);  // off the wall
    }
  }
}

// the hybrid reference's speed ramps at slide_accel instead of stepping, and reports the
// velocity and acceleration it moved with (the servo feedforward's input)
TEST(CompositeController, SlideAccelerationBoundsTheReference) {
  CompositeConfig c;
  c.tangent_gain = 10.0;
  c.slide_speed = 0.08;
  c.slide_accel = 1.0;
  const CompositeController law(c);
  FingerLawState s;
  const Vec3 tip(0.1, 0, 0.05), goal(0.1, 0.02, 0.05);
  s.x_cmd = tip;
  law.StartForce(&s, tip, Vec3::UnitX());
  const double dt = 0.002;
  double v_last = 0.0;
  for (int k = 0; k < 300; ++k) {
    law.Hybrid(&s, s.x_ref, goal, Vec3::UnitX(), 0.1, 0.1, dt);
    const double v = s.v_ref.y();
    EXPECT_LE(std::abs(v - v_last), c.slide_accel * dt + 1e-12);
    EXPECT_NEAR(s.a_ref.y(), (v - v_last) / dt, 1e-9);
    EXPECT_LE(v, c.slide_speed + 1e-12);
    EXPECT_EQ(s.v_ref.x(), 0.0);  // tangential only
    v_last = v;
  }
  EXPECT_NEAR(s.x_ref.y(), goal.y(), 1e-3);  // and it still gets there (0.6 s)
  // without the bound the speed steps to its limit in one tick
  CompositeConfig stepped = c;
  stepped.slide_accel = 0.0;
  FingerLawState t;
  t.x_cmd = tip;
  CompositeController(stepped).StartForce(&t, tip, Vec3::UnitX());
  CompositeController(stepped).Hybrid(&t, tip, goal, Vec3::UnitX(), 0.1, 0.1, dt);
  EXPECT_NEAR(t.v_ref.y(), c.slide_speed, 1e-12);
}

// a grip finger pressed 1 cm deep along u when the force plan's direction turns by 15 deg
// (a finger leaving or joining the grip moves the contacts' centroid): the command after the
// turn, `ticks` later, with the direction carry `direction_time` (0: off)
struct Turned {
  Vec3 before, at, later;
};
Turned TurnDirection(double direction_time, int ticks, double override_time = -1.0) {
  CompositeConfig c;
  c.force_p = 0.0;
  c.force_i = 0.0;  // the depth stays the one pressed: only the direction changes
  c.direction_time = direction_time;
  const CompositeController law(c);
  FingerLawState s;
  const Vec3 tip(0.1, 0, 0.05), u0 = Vec3::UnitX();
  const Vec3 u1(std::cos(0.26), std::sin(0.26), 0.0);
  s.x_cmd = tip;
  law.StartForce(&s, tip, u0);
  s.integral = 0.01;
  const double dt = 0.002;
  auto step = [&](const Vec3& u) {
    return law.Composite(&s, tip, Vec3::Zero(), Vec3::Zero(), u, 1.0, 1.0, dt, 0.0, Vec3::Zero(),
                         override_time);
  };
  Turned r;
  r.before = step(u0);
  r.at = step(u1);
  r.later = r.at;
  for (int k = 1; k < ticks; ++k) r.later = step(u1);
  return r;
}

TEST(CompositeController, DirectionCarryKeepsTheCommandContinuousWhenTheDirectionTurns) {
  const Vec3 tip(0.1, 0, 0.05), u1(std::cos(0.26), std::sin(0.26), 0.0);
  // off: the command steps sideways with the direction, 1 cm x 0.26 rad ~ 2.6 mm
  const Turned off = TurnDirection(0.0, 1);
  EXPECT_GT((off.at - off.before).norm(), 0.0025);
  EXPECT_TRUE((off.at - tip).isApprox(0.01 * u1, 1e-9));
  // carried: the command stays within a tick's share of the step, and has moved over to the
  // new direction after a few time constants (0.1 s, 0.5 s later)
  const Turned on = TurnDirection(0.1, 250);
  EXPECT_LT((on.at - on.before).norm(), 0.0026 * 0.002 / 0.1 + 1e-9);
  EXPECT_LT((on.later - (tip + 0.01 * u1)).norm(), 0.0026 * std::exp(-4.5));
  // a caller's time overrides the config's (0 there: off), a smaller one moves over sooner
  const Turned over = TurnDirection(0.0, 25, 0.1);
  EXPECT_LT((over.at - over.before).norm(), 0.0001);
  const Turned slow = TurnDirection(0.0, 25, 0.5);
  EXPECT_GT((slow.later - (tip + 0.01 * u1)).norm(), (over.later - (tip + 0.01 * u1)).norm());
}

// new depth after the turn goes along the new direction at once, the carry holds only what was
// pressed before it
TEST(CompositeController, DirectionCarryPressesNewDepthAlongTheNewDirection) {
  CompositeConfig c;
  c.force_p = 0.0;
  c.force_i = 0.0;
  c.direction_time = 1e9;  // never moves over
  const CompositeController law(c);
  FingerLawState s;
  const Vec3 tip(0.1, 0, 0.05), u0 = Vec3::UnitX(), u1 = Vec3::UnitY();
  s.x_cmd = tip;
  law.StartForce(&s, tip, u0);
  s.integral = 0.01;
  law.Composite(&s, tip, Vec3::Zero(), Vec3::Zero(), u0, 1.0, 1.0, 0.002);
  law.Composite(&s, tip, Vec3::Zero(), Vec3::Zero(), u1, 1.0, 1.0, 0.002);
  s.integral = 0.015;  // 5 mm more depth
  const Vec3 x = law.Composite(&s, tip, Vec3::Zero(), Vec3::Zero(), u1, 1.0, 1.0, 0.002);
  EXPECT_TRUE((x - tip).isApprox(0.01 * u0 + 0.005 * u1, 1e-9));
  // a law switch starts without a carry
  law.StartForce(&s, tip, u1);
  EXPECT_TRUE(s.carry.isZero());
}

}  // namespace
}  // namespace inhand
