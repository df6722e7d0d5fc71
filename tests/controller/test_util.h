// Shared pieces of the controller tests: the repository hand and a grasp posture on it.
#pragma once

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

}  // namespace inhand::testing
