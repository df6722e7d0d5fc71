#include <gtest/gtest.h>

#include "core/task/regrasp_planner.h"
#include "core/task/task_description.h"

namespace inhand {
namespace {

RegraspEvents All() { return {true, true, true, true, false}; }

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
    EXPECT_TRUE(a.entry == kStateS1 || a.output == kStateS1 || a.entry == a.output) << a.name;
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
  EXPECT_EQ(p.visited(), (std::vector<int>{1, 2, 1, 3, 1, 4, 1, 5, 1}));
  EXPECT_EQ(names.front(), "A4 R Exploration");
  EXPECT_EQ(names[1], "A2 TFM Rotate");
  EXPECT_EQ(names[2], "A3 R Grip");
  EXPECT_EQ(names.back(), "A12 T Grip");
  EXPECT_EQ(names.size(), 12u);
  EXPECT_EQ(p.state(), kStateS1);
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
  EXPECT_EQ(p.state(), kStateS2);
  EXPECT_EQ(p.action().id, 2);
  // the rotation needs both the motion and the explorer back at its comfortable contact
  EXPECT_FALSE(p.Update({true, false, false, true, false}));
  EXPECT_TRUE(p.Update({true, true, false, true, false}));
  EXPECT_EQ(p.action().id, 3);
  EXPECT_FALSE(p.Update({true, true, false, true, false}));   // grip not settled
  EXPECT_TRUE(p.Update({false, false, false, false, true}));  // the timeout gives up waiting
  EXPECT_EQ(p.state(), kStateS1);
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
  std::vector<int> want = {1};
  for (int c = 0; c < 3; ++c) want.insert(want.end(), {2, 1, 3, 1, 4, 1, 5, 1});
  EXPECT_EQ(p.visited(), want);
  EXPECT_EQ(p.state(), kStateS1);
  // done: nothing moves any more
  EXPECT_FALSE(p.Update(All()));
  EXPECT_EQ(p.visited().size(), want.size());
}

TEST(RegraspPlanner, ExplorationAndRotationGuardsAndTheirTimeouts) {
  RegraspPlanner p({1, false});
  p.Start();
  EXPECT_EQ(p.action().id, 4);  // A4 R Exploration
  RegraspEvents e;
  e.motion_done = e.grip_settled = e.explorer_at_goal = true;  // none is A4's guard
  EXPECT_FALSE(p.Update(e));
  EXPECT_EQ(p.state(), kStateS1);
  EXPECT_TRUE(p.Update({false, false, false, false, true}));  // timeout: explores anyway
  EXPECT_EQ(p.state(), kStateS2);
  EXPECT_EQ(p.action().id, 2);  // A2 TFM Rotate: T, F, M move the object, R does not
  EXPECT_TRUE(p.action().rotating[0] && p.action().rotating[1] && p.action().rotating[2]);
  EXPECT_FALSE(p.action().rotating[3]);
  // a timeout never cuts the rotation itself short
  EXPECT_FALSE(p.Update({true, false, false, false, true}));
  EXPECT_TRUE(p.Update({false, false, false, true, true}));
  EXPECT_EQ(p.action().id, 3);
  EXPECT_EQ(p.state(), kStateS2);  // still S2 until R grips
}

TEST(RegraspPlanner, ExplorerOfEachState) {
  EXPECT_EQ(ExplorerOf(kStateS1), -1);
  EXPECT_EQ(ExplorerOf(kStateS2), Index(Finger::kRing));
  EXPECT_EQ(ExplorerOf(kStateS3), Index(Finger::kMiddle));
  EXPECT_EQ(ExplorerOf(kStateS4), Index(Finger::kFore));
  EXPECT_EQ(ExplorerOf(kStateS5), Index(Finger::kThumb));
  for (const RegraspAction& a : RegraspActions()) {
    if (a.kind == ActionKind::kExplore) EXPECT_EQ(a.explorer, ExplorerOf(a.output)) << a.name;
    if (a.kind == ActionKind::kGrip) EXPECT_EQ(a.explorer, ExplorerOf(a.entry)) << a.name;
  }
}

PTask Task(int primitive, Transition until, FIstate entry) {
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

TEST(TaskDescription, AcceptsAnExploreAndRegripSequence) {
  CTask t;
  t.motion = {{Vec3(0.17, 0, 0), Vec3::Zero(), 1.0}};
  const FIstate grip{true, FingerRole::kGrip}, explore{true, FingerRole::kExplore};
  t.fingers[3] = {Task(kPrimitiveHybrid, Transition::kReached, grip),
                  Task(kPrimitiveComposite, Transition::kForceSettled, explore)};
  t.fingers[0] = {Task(kPrimitiveComposite, Transition::kMotionDone, grip)};
  EXPECT_FALSE(Validate(t, Gripping()).has_value());
}

TEST(TaskDescription, RejectsAnUnreachableEntryState) {
  CTask t;
  const FIstate free{false, FingerRole::kFree};
  t.fingers[1] = {Task(kPrimitivePosition, Transition::kReached, free)};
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
      Task(kPrimitiveHybrid, Transition::kNone, grip),
      Task(kPrimitiveComposite, Transition::kForceSettled, {true, FingerRole::kExplore})};
  const auto issue = Validate(t, Gripping());
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->key, "until");
  EXPECT_NE(issue->message.find("missing transition"), std::string::npos);
}

TEST(TaskDescription, RejectsMeaninglessTransitionsAndOutputs) {
  CTask t;
  const FIstate grip{true, FingerRole::kGrip};
  t.fingers[0] = {Task(kPrimitiveComposite, Transition::kReached, grip)};
  EXPECT_EQ(Validate(t, Gripping())->key, "until");
  t.fingers[0] = {Task(kPrimitiveComposite, Transition::kMotionDone, grip)};
  EXPECT_EQ(Validate(t, Gripping())->key, "until");  // no motion in this task
  PTask bad = Task(kPrimitiveHybrid, Transition::kReached, grip);
  bad.output = {true, FingerRole::kGrip};
  t.fingers[0] = {bad};
  EXPECT_EQ(Validate(t, Gripping())->key, "output");
  t.fingers[0] = {Task(kPrimitivePosition, Transition::kTime, grip)};
  EXPECT_EQ(Validate(t, Gripping())->key, "duration");
}

TEST(TaskDescription, RejectsExploringOutOfContactAndBadMotion) {
  CTask t;
  const FIstate free{false, FingerRole::kFree};
  std::array<FIstate, kNumFingers> initial = Gripping();
  initial[3] = free;
  t.fingers[3] = {Task(kPrimitiveHybrid, Transition::kReached, free)};
  auto issue = Validate(t, initial);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->finger, 3);
  EXPECT_EQ(issue->key, "entry");
  EXPECT_NE(issue->message.find("must start in contact"), std::string::npos);
  // approach first (position control until contact), then explore: fine
  t.fingers[3] = {Task(kPrimitivePosition, Transition::kContact, free),
                  Task(kPrimitiveHybrid, Transition::kReached, {true, FingerRole::kFree})};
  EXPECT_FALSE(Validate(t, initial).has_value());
  CTask m;
  m.motion = {{Vec3(0.1, 0, 0), Vec3::Zero(), 0.0}};
  issue = Validate(m, Gripping());
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->finger, -1);
  EXPECT_EQ(issue->key, "motion");
}

}  // namespace
}  // namespace inhand
