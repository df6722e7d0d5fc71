#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/task/gait_executor.h"
#include "core/task/gait_plan.h"
#include "core/task/regrasp_planner.h"
#include "core/task/task_description.h"
#include "tests/controller/test_util.h"

namespace inhand {
namespace {

RegraspEvents All() { return {true, true, true, true, false}; }

// "S1 S2 S1 ..." (Fig. 10's labels)
std::string Names(const std::vector<RegraspState>& states) {
  std::string s;
  for (RegraspState x : states) s += (s.empty() ? "" : " ") + std::string(ToString(x));
  return s;
}

TEST(RegraspPlanner, ActionTableHasThePaperNames) {
  const auto& a = RegraspActions();
  EXPECT_EQ(a[0].name, "A1 TFMR Rotate");
  EXPECT_EQ(a[3].name, "A4 R Exploration");
  EXPECT_EQ(a[10].name, "A11 FMR Rotate");
  EXPECT_EQ(a[12].name, "A13 T Exploration");
  for (int i = 0; i < 13; ++i) EXPECT_EQ(a[i].id, i + 1);
}

TEST(RegraspPlanner, EveryRoleChangePassesThroughS1) {
  for (const RegraspAction& a : RegraspActions()) {
    EXPECT_TRUE(a.entry == RegraspState::kS1 || a.output == RegraspState::kS1 ||
                a.entry == a.output)
        << a.name;
    // in a state other than S1 exactly its explorer explores
    for (int i = 0; i < kNumFingers; ++i) {
      const bool explores = a.during[i].role == FingerRole::kExplore;
      if (a.kind == ActionKind::kGrip || a.id == 1) {
        EXPECT_FALSE(explores) << a.name;
      }
      if (a.kind == ActionKind::kRotate && a.id != 1) {
        EXPECT_EQ(explores, i == ExplorerOf(a.entry)) << a.name;
      }
      EXPECT_FALSE(a.rotating[i] && explores) << a.name;
    }
  }
}

TEST(RegraspPlanner, OneCycleVisitsTheFig10Sequence) {
  RegraspPlanner p({1, false});
  p.Start();
  std::vector<std::string_view> names;
  while (!p.done()) {
    names.push_back(p.action().name);
    ASSERT_TRUE(p.Update(All()));
  }
  EXPECT_EQ(Names(p.visited()), "S1 S2 S1 S3 S1 S4 S1 S5 S1");
  EXPECT_EQ(names.front(), "A4 R Exploration");
  EXPECT_EQ(names[1], "A2 TFM Rotate");
  EXPECT_EQ(names[2], "A3 R Grip");
  EXPECT_EQ(names.back(), "A12 T Grip");
  EXPECT_EQ(names.size(), 12u);
  EXPECT_EQ(p.state(), RegraspState::kS1);
}

TEST(RegraspPlanner, GuardsWaitForTheirEvents) {
  RegraspPlanner p({2, true});
  p.Start();
  EXPECT_EQ(p.action().id, 1);  // A1 first when rotating in S1
  EXPECT_FALSE(p.Update({}));
  RegraspEvents e;
  e.explorer_at_goal = true;  // not the A1 guard
  EXPECT_FALSE(p.Update(e));
  e.motion_done = true;
  EXPECT_TRUE(p.Update(e));
  EXPECT_EQ(p.action().id, 4);
  EXPECT_FALSE(p.Update({false, false, true, true, false}));  // explorer not settled
  EXPECT_TRUE(p.Update({true, false, false, false, false}));
  EXPECT_EQ(p.state(), RegraspState::kS2);
  EXPECT_EQ(p.action().id, 2);
  // the rotation needs both the motion and the explorer back at its comfortable contact
  EXPECT_FALSE(p.Update({true, false, false, true, false}));
  EXPECT_TRUE(p.Update({true, true, false, true, false}));
  EXPECT_EQ(p.action().id, 3);
  EXPECT_FALSE(p.Update({true, true, false, true, false}));   // grip not settled
  EXPECT_TRUE(p.Update({false, false, false, false, true}));  // the timeout gives up waiting
  EXPECT_EQ(p.state(), RegraspState::kS1);
  EXPECT_EQ(p.plan().size(), 32u);
}

TEST(RegraspPlanner, CyclesRepeatTheRoleOrderAndEndInS1) {
  RegraspPlanner p({3, false});
  p.Start();
  ASSERT_EQ(p.plan().size(), 36u);
  int steps = 0;
  while (!p.done()) {
    // an action only starts from the state the FSM is in
    EXPECT_EQ(p.action().entry, p.state()) << p.action().name;
    ASSERT_TRUE(p.Update(All()));
    ++steps;
  }
  EXPECT_EQ(steps, 36);
  std::string want = "S1";
  for (int c = 0; c < 3; ++c) want += " S2 S1 S3 S1 S4 S1 S5 S1";
  EXPECT_EQ(Names(p.visited()), want);
  EXPECT_EQ(p.state(), RegraspState::kS1);
  // done: nothing moves any more
  EXPECT_FALSE(p.Update(All()));
  EXPECT_EQ(Names(p.visited()), want);
}

TEST(RegraspPlanner, ExplorationAndRotationGuardsAndTheirTimeouts) {
  RegraspPlanner p({1, false});
  p.Start();
  EXPECT_EQ(p.action().id, 4);  // A4 R Exploration
  RegraspEvents e;
  e.motion_done = e.grip_settled = e.explorer_at_goal = true;  // none is A4's guard
  EXPECT_FALSE(p.Update(e));
  EXPECT_EQ(p.state(), RegraspState::kS1);
  EXPECT_TRUE(p.Update({false, false, false, false, true}));  // timeout: explores anyway
  EXPECT_EQ(p.state(), RegraspState::kS2);
  EXPECT_EQ(p.action().id, 2);  // A2 TFM Rotate: T, F, M move the object, R does not
  EXPECT_TRUE(p.action().rotating[0] && p.action().rotating[1] && p.action().rotating[2]);
  EXPECT_FALSE(p.action().rotating[3]);
  // a timeout never cuts the rotation itself short
  EXPECT_FALSE(p.Update({true, false, false, false, true}));
  EXPECT_TRUE(p.Update({false, false, false, true, true}));
  EXPECT_EQ(p.action().id, 3);
  EXPECT_EQ(p.state(), RegraspState::kS2);  // still S2 until R grips
}

// a finger link touching the object (issue 10, item 4): the planner gives that finger an
// exploration period right after the running one and goes on with its plan after it
TEST(RegraspPlanner, ALinkContactGivesThatFingerTheNextExplorationPeriod) {
  constexpr int T = 0, F = 1, M = 2, R = 3;
  RegraspPlanner p({1, false});
  p.Start();
  ASSERT_EQ(p.action().id, 4);  // A4 R Exploration
  EXPECT_FALSE(p.React(R));     // the explorer itself
  EXPECT_FALSE(p.React(M));     // M's period is next anyway
  // during R's exploration F's link touches: F's period follows R's
  EXPECT_TRUE(p.React(F));
  EXPECT_FALSE(p.React(F));  // already next
  ASSERT_TRUE(p.Update(All()));
  ASSERT_EQ(p.action().id, 2);  // A2 TFM Rotate: R's period goes on
  // during that rotation T's link touches too: after R's grip, F's period is next, so T's
  // comes first (the latest fault first), then F's
  EXPECT_TRUE(p.React(T));
  std::vector<int> rest;
  while (!p.done()) {
    EXPECT_EQ(p.action().entry, p.state()) << p.action().name;
    rest.push_back(p.action().id);
    ASSERT_TRUE(p.Update(All()));
  }
  EXPECT_EQ(rest, (std::vector<int>{2, 3, 13, 11, 12, 10, 8, 9, 7, 5, 6, 10, 8, 9, 13, 11, 12}));
  EXPECT_EQ(p.reactions(), 2);
  EXPECT_EQ(Names(p.visited()), "S1 S2 S1 S5 S1 S4 S1 S3 S1 S4 S1 S5 S1");
  EXPECT_FALSE(p.React(F));  // done
}

TEST(RegraspPlanner, ALinkThatKeepsTouchingGetsOnePeriodPerCycle) {
  constexpr int F = 1;
  RegraspPlanner p({1, false});
  p.Start();
  int added = 0, actions = 0;
  while (!p.done()) {
    added += p.React(F);  // F's link touches all the time
    ASSERT_TRUE(p.Update(All()));
    ++actions;
  }
  // R, F (added), M, F, T, F (added: four periods after the first)
  EXPECT_EQ(added, 2);
  EXPECT_EQ(actions, 18);
  EXPECT_EQ(Names(p.visited()), "S1 S2 S1 S4 S1 S3 S1 S4 S1 S5 S1 S4 S1");
}

TEST(RegraspPlanner, ExplorerOfEachState) {
  EXPECT_EQ(ExplorerOf(RegraspState::kS1), -1);
  EXPECT_EQ(ExplorerOf(RegraspState::kS2), Index(Finger::kRing));
  EXPECT_EQ(ExplorerOf(RegraspState::kS3), Index(Finger::kMiddle));
  EXPECT_EQ(ExplorerOf(RegraspState::kS4), Index(Finger::kFore));
  EXPECT_EQ(ExplorerOf(RegraspState::kS5), Index(Finger::kThumb));
  for (const RegraspAction& a : RegraspActions()) {
    if (a.kind == ActionKind::kExplore) {
      EXPECT_EQ(a.explorer, ExplorerOf(a.output)) << a.name;
    }
    if (a.kind == ActionKind::kGrip) {
      EXPECT_EQ(a.explorer, ExplorerOf(a.entry)) << a.name;
    }
  }
}

// the FIstates of the fingers in a regrasp state: all grip, the state's explorer exploring
std::array<FIstate, kNumFingers> FIstatesOf(RegraspState state) {
  std::array<FIstate, kNumFingers> s;
  s.fill({true, FingerRole::kGrip});
  if (ExplorerOf(state) >= 0) s[ExplorerOf(state)].role = FingerRole::kExplore;
  return s;
}

// the regrasp FSM coded in the structural task description (paper §III.B): every action
// A1..A13 compiles into a CTask that is valid from the FIstates of its entry state and leaves the
// fingers in those of its output state; a rotation's CTask carries the step, moved by exactly
// the fingers that rotate
TEST(GaitExecutor, EveryActionCompilesIntoAValidCTask) {
  const MotionWaypoint step{Vec3(0.17, 0, 0), Vec3::Zero(), 1.0};
  for (const RegraspAction& a : RegraspActions()) {
    const CTask t = CompileAction(a, Vec3(0.01, 0, 0.1), Vec3(0.02, 0, 0.1), 0.1, step);
    const auto issue = Validate(t, FIstatesOf(a.entry));
    EXPECT_FALSE(issue.has_value()) << a.name << ": " << issue->message;
    EXPECT_EQ(t.motion.size(), a.kind == ActionKind::kRotate ? 1u : 0u) << a.name;
    for (int i = 0; i < kNumFingers; ++i) {
      ASSERT_EQ(t.fingers[i].size(), 1u) << a.name;
      const PTask& p = t.fingers[i][0];
      EXPECT_EQ(p.output, FIstatesOf(a.output)[i]) << a.name << " finger " << i;
      if (a.kind == ActionKind::kRotate && p.primitive == PrimitiveKind::kComposite) {
        EXPECT_EQ(p.manipulating, a.rotating[i]) << a.name << " finger " << i;
      }
    }
  }
  // A4 R Exploration: R explores with the small force where it is, the others grip
  const CTask a4 = CompileAction(RegraspActions()[3], Vec3(0.01, 0, 0.1), Vec3(), 0.1, step);
  const PTask& r = a4.fingers[Index(Finger::kRing)][0];
  EXPECT_EQ(ToString(r.primitive), "hybrid");
  EXPECT_EQ(TransitionName(r.transition), "force_settled");
  EXPECT_TRUE(r.absolute && r.point.isApprox(Vec3(0.01, 0, 0.1)));
  EXPECT_DOUBLE_EQ(r.force, 0.1);
  EXPECT_EQ(ToString(a4.fingers[Index(Finger::kThumb)][0].primitive), "composite");
}

// a re-grip that stops rising below its planned force has settled as far as it will (the 9 cm
// cylinder's thumb at 2.3 of 3.4 N waited 3 s for its action timeout); one still rising, one
// below the minimum force or out of contact has not
TEST(GripStall, StallsOnceTheForceHasStoppedRising) {
  constexpr double kDt = 0.002, kStall = 0.2;
  GripStall g(kStall, 0.6, 0.03, 0.03);
  g.Start(0.0);
  TactileReading tac{true, Vec3::Zero(), 0.0};
  double t = 0.0, stalled_at = -1.0;
  for (int k = 1; k <= 500 && stalled_at < 0; ++k) {
    t = k * kDt;
    tac.force = std::min(2.3, 10.0 * t);  // rises at 10 N/s to 2.3 N (t = 0.23 s), then flat
    if (g.Update(t, tac)) stalled_at = t;
  }
  // the low-passed force stops rising ~0.03 s after the sensed one, then 0.2 s of no rise
  EXPECT_GT(stalled_at, 0.23 + kStall);
  EXPECT_LT(stalled_at, 0.23 + kStall + 0.1);

  // rising slowly but steadily (0.5 N/s: a band of 0.03 N every 0.06 s) never stalls
  GripStall rising(kStall, 0.6, 0.03, 0.03);
  rising.Start(0.0);
  bool ever = false;
  for (int k = 1; k <= 500; ++k) {
    tac.force = 0.8 + 0.5 * k * kDt;
    ever = ever || rising.Update(k * kDt, tac);
  }
  EXPECT_FALSE(ever);

  // flat but below the minimum force, or out of contact: not a grip
  for (bool contact : {true, false}) {
    GripStall weak(kStall, 0.6, 0.03, 0.03);
    weak.Start(0.0);
    TactileReading w{contact, Vec3::Zero(), contact ? 0.4 : 0.0};
    bool any = false;
    for (int k = 1; k <= 500; ++k) any = any || weak.Update(k * kDt, w);
    EXPECT_FALSE(any) << "contact " << contact;
  }

  // off (stall time 0)
  GripStall off(0.0, 0.6, 0.03, 0.03);
  off.Start(0.0);
  tac.force = 2.0;
  bool any = false;
  for (int k = 1; k <= 500; ++k) any = any || off.Update(k * kDt, tac);
  EXPECT_FALSE(any);
}

PTask Task(PrimitiveKind primitive, Transition until, FIstate entry) {
  PTask p;
  p.primitive = primitive;
  p.transition = until;
  p.entry = entry;
  p.output = NaturalOutput(primitive, until, entry);
  return p;
}

std::array<FIstate, kNumFingers> Gripping() {
  std::array<FIstate, kNumFingers> s;
  s.fill({true, FingerRole::kGrip});
  return s;
}

// the trace carries codes; their names come from one table per vocabulary, and a code read
// back from a trace names the same value
TEST(Vocabulary, CodesAndNamesAgree) {
  EXPECT_EQ(ToString(TaskPhase::kReleaseRequested), "release requested");
  EXPECT_EQ(ToString(TaskPhase::kReplan), "replan");
  EXPECT_EQ(ToString(RegraspState::kS5), "S5");
  EXPECT_EQ(ToString(TaskFault::kReplan), "auto-replan timeout");
  EXPECT_EQ(ToString(PrimitiveKind::kHybrid), "hybrid");
  for (int c = 0; c <= Code(TaskPhase::kReplan); ++c)
    EXPECT_EQ(PhaseName(c), ToString(static_cast<TaskPhase>(c)));
  for (int c = 0; c <= Code(RegraspState::kS5); ++c)
    EXPECT_EQ(StateName(c), ToString(static_cast<RegraspState>(c)));
  for (int c = 0; c <= Code(TaskFault::kReplan); ++c)
    EXPECT_EQ(FaultName(c), ToString(static_cast<TaskFault>(c)));
  for (int c = 0; c <= Code(PrimitiveKind::kHybrid); ++c) {
    PrimitiveKind k;
    ASSERT_TRUE(PrimitiveFromName(PrimitiveName(c), &k));
    EXPECT_EQ(k, static_cast<PrimitiveKind>(c));
  }
  EXPECT_EQ(PhaseName(9), "?");
  EXPECT_EQ(StateName(-1), "?");
  EXPECT_EQ(PrimitiveName(4), "?");
  PrimitiveKind k;
  EXPECT_FALSE(PrimitiveFromName("hold", &k));
}

TEST(TaskDescription, AcceptsAnExploreAndRegripSequence) {
  CTask t;
  t.motion = {{Vec3(0.17, 0, 0), Vec3::Zero(), 1.0}};
  const FIstate grip{true, FingerRole::kGrip}, explore{true, FingerRole::kExplore};
  t.fingers[3] = {Task(PrimitiveKind::kHybrid, Transition::kReached, grip),
                  Task(PrimitiveKind::kComposite, Transition::kForceSettled, explore)};
  t.fingers[0] = {Task(PrimitiveKind::kComposite, Transition::kMotionDone, grip)};
  EXPECT_FALSE(Validate(t, Gripping()).has_value());
}

TEST(TaskDescription, RejectsAnUnreachableEntryState) {
  CTask t;
  const FIstate free{false, FingerRole::kFree};
  t.fingers[1] = {Task(PrimitiveKind::kPosition, Transition::kReached, free)};
  const auto issue = Validate(t, Gripping());
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->finger, 1);
  EXPECT_EQ(issue->index, 0);
  EXPECT_EQ(issue->key, "entry");
  EXPECT_NE(issue->message.find("unreachable"), std::string::npos);
}

TEST(TaskDescription, RejectsAMissingTransition) {
  CTask t;
  const FIstate grip{true, FingerRole::kGrip};
  t.fingers[2] = {
      Task(PrimitiveKind::kHybrid, Transition::kNone, grip),
      Task(PrimitiveKind::kComposite, Transition::kForceSettled, {true, FingerRole::kExplore})};
  const auto issue = Validate(t, Gripping());
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->key, "until");
  EXPECT_NE(issue->message.find("missing transition"), std::string::npos);
}

TEST(TaskDescription, RejectsMeaninglessTransitionsAndOutputs) {
  CTask t;
  const FIstate grip{true, FingerRole::kGrip};
  t.fingers[0] = {Task(PrimitiveKind::kComposite, Transition::kReached, grip)};
  EXPECT_EQ(Validate(t, Gripping())->key, "until");
  t.fingers[0] = {Task(PrimitiveKind::kComposite, Transition::kMotionDone, grip)};
  EXPECT_EQ(Validate(t, Gripping())->key, "until");  // no motion in this task
  PTask bad = Task(PrimitiveKind::kHybrid, Transition::kReached, grip);
  bad.output = {true, FingerRole::kGrip};
  t.fingers[0] = {bad};
  EXPECT_EQ(Validate(t, Gripping())->key, "output");
  t.fingers[0] = {Task(PrimitiveKind::kPosition, Transition::kTime, grip)};
  EXPECT_EQ(Validate(t, Gripping())->key, "duration");
}

TEST(TaskDescription, RejectsExploringOutOfContactAndBadMotion) {
  CTask t;
  const FIstate free{false, FingerRole::kFree};
  std::array<FIstate, kNumFingers> initial = Gripping();
  initial[3] = free;
  t.fingers[3] = {Task(PrimitiveKind::kHybrid, Transition::kReached, free)};
  auto issue = Validate(t, initial);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->finger, 3);
  EXPECT_EQ(issue->key, "entry");
  EXPECT_NE(issue->message.find("must start in contact"), std::string::npos);
  // approach first (position control until contact), then explore: fine
  t.fingers[3] = {Task(PrimitiveKind::kPosition, Transition::kContact, free),
                  Task(PrimitiveKind::kHybrid, Transition::kReached, {true, FingerRole::kFree})};
  EXPECT_FALSE(Validate(t, initial).has_value());
  CTask m;
  m.motion = {{Vec3(0.1, 0, 0), Vec3::Zero(), 0.0}};
  issue = Validate(m, Gripping());
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->finger, -1);
  EXPECT_EQ(issue->key, "motion");
}

// GaitPlan: the finger gait derived from the commanded axis, on the repository hand and the
// gait grasp of scenarios/paper/gait_controller.yaml (the "cross": T below, M on top, F at +y,
// R at -y of an object about (0.085, 0, 0.05))
class GaitPlanTest : public ::testing::Test {
 protected:
  GaitPlanTest() {
    tips_ = {Vec3(0.0937, 0.000932, 0.010501), Vec3(0.0694, 0.035838, 0.051014),
             Vec3(0.0855, 0.000980, 0.081429), Vec3(0.0694, -0.033950, 0.051056)};
    const std::array<std::array<double, 4>, 4> q = {{{-0.090, 0.198, 0.370, 1.100},
                                                     {0.193, 0.363, 1.214, 1.107},
                                                     {-0.117, 0.578, 0.308, 0.873},
                                                     {-0.188, 0.131, 1.369, 0.523}}};
    for (int i = 0; i < kNumFingers; ++i)
      for (int j = 0; j < kJointsPerFinger; ++j) posture_[i * kJointsPerFinger + j] = q[i][j];
    for (const Vec3& p : tips_) centre_ += p / kNumFingers;
  }
  GaitPlan Plan(const Vec3& axis, double angle = 2 * M_PI, double rate = 0.3,
                const GaitLimits& limits = {}) const {
    return PlanGait(testing::Hand(), tips_, centre_, posture_, {axis, angle, rate}, limits);
  }
  std::array<Vec3, kNumFingers> tips_;
  JointVector posture_ = JointVector::Zero();
  Vec3 centre_ = Vec3::Zero();
};

std::string Order(const GaitPlan& p) {
  std::string s;
  for (int i : p.order) s += kFingerLetter[i];
  return s;
}

TEST_F(GaitPlanTest, AboutPlusXIsThePapersGait) {
  GaitLimits travel;
  travel.pair_order = false;
  const GaitPlan p = Plan(Vec3::UnitX(), 2 * M_PI, 0.3, travel);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(Order(p), "RMFT");  // S2, S3, S4, S5 in turn: Fig. 10
  EXPECT_LE(p.step, GaitLimits{}.max_step + 1e-12);
  EXPECT_NEAR(p.step * p.steps, 2 * M_PI, 1e-9);
  // the comfortable contacts sit behind the grasp, so each sweep is centred on the reach
  for (int i = 0; i < kNumFingers; ++i) EXPECT_LT(p.offset[i], 0) << kFingerLetter[i];
}

TEST_F(GaitPlanTest, TheOppositeSenseReversesOrderAndOffsets) {
  GaitLimits travel;
  travel.pair_order = false;
  const GaitPlan plus = Plan(Vec3::UnitX(), 2 * M_PI, 0.3, travel),
                 minus = Plan(-Vec3::UnitX(), 2 * M_PI, 0.3, travel);
  ASSERT_TRUE(minus.valid);
  EXPECT_EQ(Order(minus), "RTFM");
  // a negative angle about +x is the same command as a positive one about -x
  const GaitPlan neg = Plan(Vec3::UnitX(), -2 * M_PI, 0.3, travel);
  EXPECT_TRUE(neg.axis.isApprox(-Vec3::UnitX()));
  EXPECT_EQ(Order(neg), "RTFM");
  for (int i = 0; i < kNumFingers; ++i) {
    EXPECT_NEAR(neg.offset[i], minus.offset[i], 1e-12);
    // about -x a finger reaches as far as about +x the other way
    EXPECT_NEAR(minus.hi[i], -plus.lo[i], 1e-9) << kFingerLetter[i];
  }
}

// a rotate task explores the opposite pairs (T-M, F-R on the cross) in consecutive periods,
// R first, T (under the object) before M; of the two such orders, the one nearer the travel
// order. Not about x, where all four contacts go round one circle, and not in a regrasp task:
// those keep the travel order (Fig. 10: R, M, F, T)
TEST_F(GaitPlanTest, RotateTasksExploreOppositePairsBackToBack) {
  const std::vector<std::pair<Vec3, std::string>> expected = {{Vec3::UnitX(), "RMFT"},
                                                              {-Vec3::UnitX(), "RTFM"},
                                                              {Vec3::UnitY(), "RFTM"},
                                                              {-Vec3::UnitY(), "RTMF"},
                                                              {Vec3::UnitZ(), "RFTM"},
                                                              {-Vec3::UnitZ(), "RTMF"},
                                                              {Vec3(1, 1, 0).normalized(), "RFTM"}};
  for (const auto& [axis, order] : expected) {
    const GaitPlan p = Plan(axis);
    ASSERT_TRUE(p.valid) << axis.transpose();
    EXPECT_EQ(Order(p), order) << axis.transpose();
    if (std::abs(axis.x()) == 1) continue;
    const std::string o = Order(p) + Order(p);  // cyclic
    EXPECT_NE(o.find("TM"), std::string::npos) << axis.transpose();
    EXPECT_TRUE(o.find("RF") != std::string::npos || o.find("FR") != std::string::npos)
        << axis.transpose();
  }
  // the finger under the object is the one further along `down`: upside down, M explores first
  GaitLimits flipped;
  flipped.down = Vec3::UnitZ();
  EXPECT_EQ(Order(Plan(Vec3::UnitZ(), 2 * M_PI, 0.3, flipped)), "RFMT");
  GaitLimits travel;
  travel.pair_order = false;
  EXPECT_EQ(Order(Plan(Vec3::UnitZ(), 2 * M_PI, 0.3, travel)), "RFMT");  // the travel order
  EXPECT_EQ(Order(Plan(Vec3(1, 1, 0).normalized(), 2 * M_PI, 0.3, travel)), "RMFT");
  EXPECT_EQ(Order(PlanGait(testing::Hand(), tips_, centre_, posture_,
                           CommandOfSteps(Vec3(0.1745, 0, 0), 10, 1.0))),
            "RMFT");
}

TEST_F(GaitPlanTest, EveryFingerSweepsInsideItsReachAboutAnyAxis) {
  const std::vector<Vec3> axes = {Vec3::UnitX(),
                                  -Vec3::UnitX(),
                                  Vec3::UnitY(),
                                  -Vec3::UnitY(),
                                  Vec3::UnitZ(),
                                  -Vec3::UnitZ(),
                                  Vec3(1, 1, 0) / std::sqrt(2.0)};
  for (const Vec3& axis : axes) {
    const GaitPlan p = Plan(axis, 7.0, 0.5);
    ASSERT_TRUE(p.valid) << axis.transpose();
    EXPECT_GE(p.step, GaitLimits{}.min_step);
    EXPECT_NEAR(p.step * p.steps, 7.0, 1e-9);
    EXPECT_NEAR(p.step_duration, std::max(GaitLimits{}.min_step_duration, p.step / 0.5), 1e-12);
    std::string order = Order(p);
    std::sort(order.begin(), order.end());
    EXPECT_EQ(order, "FMRT") << "each finger explores once per cycle";
    for (int i = 0; i < kNumFingers; ++i) {
      EXPECT_LE(p.lo[i], 0.0);
      EXPECT_GE(p.hi[i], 0.0);
      EXPECT_GE(p.offset[i], p.lo[i] - 1e-12) << axis.transpose() << " " << kFingerLetter[i];
      EXPECT_LE(p.offset[i] + 3 * p.step, p.hi[i] + 1e-12)
          << axis.transpose() << " " << kFingerLetter[i];
    }
  }
}

TEST_F(GaitPlanTest, ARegraspTaskKeepsItsStepAndCycles) {
  const RotationCommand c = CommandOfSteps(Vec3(0.1745, 0, 0), 10, 1.0);
  EXPECT_NEAR(c.angle, 40 * 0.1745, 1e-12);
  EXPECT_NEAR(c.rate, 0.1745, 1e-12);
  const GaitPlan p = PlanGait(testing::Hand(), tips_, centre_, posture_, c);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(p.steps, 40);
  EXPECT_NEAR(p.step, 0.1745, 1e-12);
  EXPECT_EQ(Order(p), "RMFT");
}

TEST_F(GaitPlanTest, OutOfReachIsNoPlan) {
  std::array<Vec3, kNumFingers> far = tips_;
  for (Vec3& p : far) p += Vec3(0.3, 0, 0);  // no finger reaches 30 cm out
  EXPECT_FALSE(
      PlanGait(testing::Hand(), far, centre_ + Vec3(0.3, 0, 0), posture_, {Vec3::UnitX(), 1.0, 0.3})
          .valid);
  EXPECT_FALSE(Plan(Vec3::Zero()).valid);
}

TEST_F(GaitPlanTest, PrintsThePlans) {
  for (const Vec3& axis : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ()),
                           Vec3(Vec3(1, 1, 0).normalized())}) {
    for (double sign : {1.0, -1.0}) {
      const GaitPlan p = Plan(sign * axis);
      std::printf("axis %+.0f %+.0f %+.0f step %.3f order %s", p.axis.x(), p.axis.y(), p.axis.z(),
                  p.step, Order(p).c_str());
      for (int i = 0; i < kNumFingers; ++i)
        std::printf("  %c [%.2f %.2f] c %.2f", kFingerLetter[i], p.lo[i], p.hi[i], p.offset[i]);
      std::printf("\n");
    }
  }
}

}  // namespace
}  // namespace inhand
