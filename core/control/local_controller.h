// LocalManipulationController: the low level of the paper (Fig. 3). One tick takes the
// sensed frame, the object pose estimate O, the target O' and a law per finger, and returns
// joint servo targets:
//
//   position planner (eqs. 1-2) ─ Δp_ff (the desired motion of this cycle), Δp_fb (share of O⁻¹O')
//   force planner (Fig. 2)      ─ force direction and magnitude per grip contact, around the
//                                 resultant a PI on the position error asks for (unknown weight)
//   composite / hybrid / position law per finger ─ fingertip command x_cmd
//   damped-least-squares IK per finger, joint limits ─ q_desired
//
// inputs: SensorFrame (q, tactile), O estimate, O' (this and last cycle), FingerAssignment per
// finger. outputs: LocalOutput (q_desired, desired force, force direction, x_cmd per finger).
// Uses the HandModel and the sensed frame only: no object geometry, mass or friction.
#pragma once

#include <array>

#include "core/control/composite_controller.h"
#include "core/control/finger_ik.h"
#include "core/control/force_planner.h"
#include "core/control/pose_estimator.h"
#include "core/control/position_planner.h"
#include "core/model/hand_model.h"

namespace inhand {

struct LocalControllerConfig {
  PositionPlannerConfig position;
  ForcePlannerConfig force;
  CompositeConfig composite;
  IkConfig ik;
  PoseEstimatorConfig estimator;
  // the object's weight is unknown: a PI on the vision position error asks the force planner
  // for a resultant force that holds the object where it should be
  double resultant_p = 100.0;   // [N/m]
  double resultant_i = 1000.0;  // [N/(m s)]
  // the bound on |resultant| adapts to the inferred load L (the integral, low-passed with
  // load_time): max(max_resultant, resultant_margin |L|), at most the finger's max_force (one
  // finger alone may have to oppose the load). An integral pressing on the bound raises it by
  // the margin per load_time, so a released weight is taken up within a few load_time.
  double max_resultant = 1.5;     // [N]
  double resultant_margin = 0.0;  // [-]; 0: the bound stays max_resultant
  double load_time = 0.02;        // [s]
  double normal_filter = 0.2;     // EMA weight of a new contact-normal sample per tick [-]
  // grip forces towards the contact centroid (the paper) or along the contact-normal estimate
  bool normal_directions = false;
  double max_lost_time = 0.5;  // a lost contact's last point stays in the force plan [s]
};

// the law of a finger is the DMPL primitive driving it (PrimitiveKind, core/common/types.h)
struct FingerAssignment {
  PrimitiveKind law = PrimitiveKind::kNone;
  Vec3 goal = Vec3::Zero();   // position and hybrid laws: fingertip centre goal, palm frame
  double force = -1.0;        // composite: < 0 planned, else fixed; hybrid: the set force [N]
  bool manipulating = false;  // the object motion moves this finger's contact
};

struct ObjectTarget {
  bool active = false;
  Pose estimate = Pose::Identity();  // O
  Pose target = Pose::Identity();    // O'(t)
  Pose previous = Pose::Identity();  // O'(t - dt): the feedforward step is previous⁻¹ target
};

struct FingerOutput {
  PrimitiveKind law = PrimitiveKind::kNone;
  Vec3 x_cmd = Vec3::Zero();
  Vec3 direction = Vec3::Zero();  // force direction on the object (composite, hybrid)
  double force_desired = 0.0;
  double ik_residual = 0.0;
};

struct LocalOutput {
  JointVector q_desired = JointVector::Zero();
  std::array<FingerOutput, kNumFingers> finger{};
  ForcePlan plan;
};

class LocalManipulationController {
 public:
  // keeps its own copy of the model
  LocalManipulationController(const HandModel& model, const LocalControllerConfig& config);
  LocalManipulationController(const LocalManipulationController&) = delete;
  LocalManipulationController& operator=(const LocalManipulationController&) = delete;

  // starts from the sensed posture: q_desired = q, every law in hold
  void Reset(const SensorFrame& frame);
  // the posture the IK null space pulls towards (a comfortable grasp)
  void SetPosture(const JointVector& q) { posture_ = q; }
  // the object pose estimate from this frame: vision fused with the contacts of the fingers
  // that were in composite (grip) control last tick. Call before Step; false until vision
  // has given a first pose.
  bool UpdateEstimate(const SensorFrame& frame);
  const Pose& estimate() const { return estimator_.pose(); }
  const PoseEstimator& estimator() const { return estimator_; }
  // @pre frame.t >= the previous frame's t
  LocalOutput Step(const SensorFrame& frame, const ObjectTarget& object,
                   const std::array<FingerAssignment, kNumFingers>& assignment);

  // measured fingertip centre and the best known contact point of a finger
  const Vec3& tip(Finger f) const { return tip_[Index(f)]; }
  const Vec3& contact_point(Finger f) const { return contact_[Index(f)]; }
  bool has_contact_point(Finger f) const { return contact_time_[Index(f)] > -1e299; }
  const Vec3& normal(Finger f) const { return normal_[Index(f)]; }
  const FingerLawState& law_state(Finger f) const { return state_[Index(f)]; }
  const LocalControllerConfig& config() const { return config_; }
  const HandModel& model() const { return model_; }

 private:
  void UpdateContacts(const SensorFrame& frame);
  ForcePlan PlanForces(const SensorFrame& frame,
                       const std::array<FingerAssignment, kNumFingers>& assignment,
                       const Vec3& resultant, std::array<int, kNumFingers>* slot) const;

  const HandModel model_;
  LocalControllerConfig config_;
  PositionPlanner position_planner_;
  ForcePlanner force_planner_;
  CompositeController composite_;
  FingerIk ik_;
  PoseEstimator estimator_;

  JointVector q_des_ = JointVector::Zero();
  JointVector posture_ = JointVector::Zero();
  std::array<FingerLawState, kNumFingers> state_{};
  std::array<PrimitiveKind, kNumFingers> law_{};
  std::array<Vec3, kNumFingers> tip_{}, contact_{}, normal_{}, direction_{};
  std::array<double, kNumFingers> contact_time_{};
  Vec3 resultant_integral_ = Vec3::Zero();
  Vec3 load_ = Vec3::Zero();  // the inferred load L
  double last_t_ = 0.0;
};

}  // namespace inhand
