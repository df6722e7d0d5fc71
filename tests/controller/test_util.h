// Shared pieces of the controller tests: the repository hand and a grasp posture on it.
#pragma once

#include "core/common/types.h"
#include "core/model/hand_model.h"

namespace inhand::testing {

inline const HandModel& Hand() {
  static const HandModel model = HandModel::Default();
  return model;
}

// a mildly flexed posture: fingers curled forward, thumb up towards them
inline JointVector GraspPosture() {
  JointVector q;
  for (Finger f : kAllFingers) {
    FingerJoints qf;
    if (f == Finger::kThumb)
      qf << 0.0, 0.45, 0.35, 0.25;
    else
      qf << 0.0, 0.8, 0.6, 0.4;
    HandModel::Place(f, qf, &q);
  }
  return q;
}

// the thumb and the middle finger of GraspPosture() on an object between them (its centre
// midway between their tips; vision sees it there), both pads touching with 1 N where the
// tip sphere meets the line to the centre tilted by `tilt` [m]
inline SensorFrame ThumbMiddleGrasp(const Vec3& tilt = Vec3::Zero()) {
  SensorFrame frame;
  frame.q = GraspPosture();
  const Finger fingers[2] = {Finger::kThumb, Finger::kMiddle};
  Vec3 centre = Vec3::Zero();
  for (Finger f : fingers) centre += 0.5 * Hand().TipPosition(f, HandModel::Slice(frame.q, f));
  for (Finger f : fingers) {
    const Vec3 tip = Hand().TipPosition(f, HandModel::Slice(frame.q, f));
    TactileReading& tac = frame.tactile[Index(f)];
    tac.in_contact = true;
    tac.force = 1.0;
    tac.point = tip + Hand().tip_radius(f) * (centre - tip + tilt).normalized();
  }
  frame.object.valid = true;
  frame.object.pose = Pose::Identity();
  frame.object.pose.translation() = centre;
  return frame;
}

}  // namespace inhand::testing
