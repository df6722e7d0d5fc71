// DMPL, the dexterous manipulation primitives library (paper §III.A), as one family with a
// common interface: every primitive has a kind (PrimitiveKind), a role for the fingers it
// drives and an event that says it has converged; the task layer (PTask, CTask, the regrasp
// planner) only ever starts primitives and waits for their events.
//
//  FingerPositionControl      free motion of a fingertip to a point (no interaction)
//  FingerCompositeControl     contact a point with a set (or planned) force; composite law
//  FingerHybridControl        tangent-plane position + normal force: exploring the surface
//  ObjectCompositeManipulation  the object-centred action: a desired object motion, carried
//                             out by a set of manipulating fingers in composite control
//
// inputs per tick: FingerView (sensed tip, tactile, the force the local controller asked for).
// outputs: the FingerAssignment for the local manipulation controller; Converged().
#pragma once

#include <memory>
#include <set>
#include <string>

#include "core/control/local_controller.h"

namespace inhand {

// what a finger primitive may look at each tick
struct FingerView {
  double t = 0.0;
  Vec3 tip = Vec3::Zero();  // measured fingertip centre, palm frame
  TactileReading tactile;
  double force_desired = 0.0;     // what the local controller asked for last tick [N]
  Vec3 direction = Vec3::Zero();  // its last force direction (unit or zero)
};

struct ConvergenceConfig {
  double position_tolerance = 0.002;  // [m]
  double force_tolerance = 0.25;      // |f - f_des| / f_des [-]
  double force_tolerance_abs = 0.03;  // ... or this absolute band [N], whichever is larger
  double dwell = 0.1;                 // the condition must hold this long [s]
  // an exploring finger judges "settled" on its sensed force low-passed with this time
  // constant: at 0.1 N the pad is near the tactile threshold and single readings flicker [s]
  double explore_force_filter = 0.03;
  // an exploring finger has let go (Released) once its low-passed force is within
  // max(this, the force band) above its set force (a rotate task's GaitLimits::release_band)
  double release_band = 0.0;
};

class Primitive {
 public:
  virtual ~Primitive() = default;
  virtual PrimitiveKind kind() const = 0;
  virtual std::string Describe() const = 0;
};

class FingerPrimitive : public Primitive {
 public:
  explicit FingerPrimitive(const ConvergenceConfig& c) : convergence_(c) {}
  virtual FingerRole role() const = 0;
  // the law for this tick; updates the convergence event
  virtual FingerAssignment Assign(const FingerView& v) = 0;
  bool Converged() const { return converged_; }
  // in contact control since its first touch (composite control); false for the others
  virtual bool touched() const { return false; }
  // the finger has let go of the object (an exploring finger, FingerHybridControl); false for
  // the others
  virtual bool Released() const { return false; }
  // at its goal and touching (an exploring finger, FingerHybridControl); false for the others
  virtual bool AtGoal() const { return false; }

 protected:
  // true once `condition` has held for the dwell time
  void Track(bool condition, double t);
  bool ForceSettled(const FingerView& v) const;
  ConvergenceConfig convergence_;

 private:
  double since_ = -1.0;
  bool converged_ = false;
};

class FingerPositionControl final : public FingerPrimitive {
 public:
  // stop_on_contact: converge at the first touch (approach) instead of at the goal
  FingerPositionControl(const Vec3& goal, bool stop_on_contact, const ConvergenceConfig& c)
      : FingerPrimitive(c), goal_(goal), stop_on_contact_(stop_on_contact) {}
  PrimitiveKind kind() const override { return PrimitiveKind::kPosition; }
  std::string Describe() const override;
  FingerRole role() const override { return FingerRole::kFree; }
  FingerAssignment Assign(const FingerView& v) override;

 private:
  Vec3 goal_;
  bool stop_on_contact_;
};

class FingerCompositeControl final : public FingerPrimitive {
 public:
  // force < 0: planned by the force planner. Without a point the finger starts in contact;
  // with one it moves there (through it by `overshoot` along the approach) until it touches.
  FingerCompositeControl(double force, bool manipulating, const ConvergenceConfig& c)
      : FingerPrimitive(c), force_(force), manipulating_(manipulating) {}
  FingerCompositeControl(const Vec3& point, const Vec3& approach, double overshoot, double force,
                         bool manipulating, const ConvergenceConfig& c);
  PrimitiveKind kind() const override { return PrimitiveKind::kComposite; }
  std::string Describe() const override;
  FingerRole role() const override { return FingerRole::kGrip; }
  FingerAssignment Assign(const FingerView& v) override;
  bool touched() const override { return touched_; }

 private:
  double force_;
  bool manipulating_;
  bool has_point_ = false, touched_ = true;
  Vec3 point_ = Vec3::Zero();
};

class FingerHybridControl final : public FingerPrimitive {
 public:
  // ramp > 0: the set force is reached from the force the finger was asked for last tick (a
  // grip finger switching to exploration) along a smooth ramp of that length, so the force
  // channel does not step back from the grip force and lose the contact [s]
  FingerHybridControl(const Vec3& goal, double force, const ConvergenceConfig& c, double ramp = 0.0)
      : FingerPrimitive(c), goal_(goal), force_(force), ramp_(ramp) {}
  PrimitiveKind kind() const override { return PrimitiveKind::kHybrid; }
  std::string Describe() const override;
  FingerRole role() const override { return FingerRole::kExplore; }
  FingerAssignment Assign(const FingerView& v) override;
  void set_goal(const Vec3& g) { goal_ = g; }
  // the force asked for at time t (the ramp's value while it runs)
  double ForceAt(double t) const;
  // the finger has let go: its low-passed force at or below the set force's band (touching
  // lightly or lifted) for the dwell time, the ramp done. The others may move the object then.
  bool Released() const override {
    return released_since_ >= 0 && last_t_ - released_since_ >= dwell();
  }
  // at the goal in the tangent plane and touching (low-passed force at least half the set
  // force), whether or not the force has settled on its set-point yet
  bool AtGoal() const override { return at_goal_; }

 private:
  double dwell() const { return convergence_.dwell; }
  double released_since_ = -1.0;
  bool at_goal_ = false;
  Vec3 goal_;
  double force_;
  double ramp_ = 0.0;
  double start_t_ = -1.0, start_force_ = 0.0;
  double filtered_ = 0.0, last_t_ = -1.0;
};

class ObjectCompositeManipulation final : public Primitive {
 public:
  ObjectCompositeManipulation(ObjectMotionProfile profile, std::set<Finger> fingers)
      : profile_(std::move(profile)), fingers_(std::move(fingers)) {}
  PrimitiveKind kind() const override { return PrimitiveKind::kComposite; }
  std::string Describe() const override;
  // O0: the pose the motion is relative to
  void Start(const Pose& O0, double t);
  // O'(t) and O'(t - dt) for the position planner; `paused` time does not advance the motion
  ObjectTarget Target(const Pose& estimate, double t, bool paused);
  bool Done() const { return started_ && elapsed_ >= profile_.duration(); }
  const std::set<Finger>& fingers() const { return fingers_; }
  // desired motion since Start (rotation vector, translation; palm frame)
  void Desired(Vec3* rotation, Vec3* translation) const;
  const Pose& start() const { return O0_; }
  const Pose& last_target() const { return last_target_; }

 private:
  ObjectMotionProfile profile_;
  std::set<Finger> fingers_;
  Pose O0_ = Pose::Identity(), last_target_ = Pose::Identity();
  double last_t_ = 0.0, elapsed_ = 0.0;
  bool started_ = false;
};

}  // namespace inhand
