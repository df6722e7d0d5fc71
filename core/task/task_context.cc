#include "core/task/task_context.h"

#include <algorithm>

namespace inhand {

Vec3 TaskContext::Tip(const SensorFrame& frame, Finger f) const {
  return model->TipPosition(f, HandModel::Slice(frame.q, f));
}

std::unique_ptr<FingerPrimitive> TaskContext::Grip(bool manipulating) const {
  return std::make_unique<FingerCompositeControl>(-1.0, manipulating, convergence);
}

void TaskContext::StartMotion(const std::vector<MotionWaypoint>& motion,
                              Interpolation interpolation, const std::set<Finger>& fingers,
                              double t) {
  object = std::make_unique<ObjectCompositeManipulation>(ObjectMotionProfile(motion, interpolation),
                                                         fingers);
  object->Start(reference, t);
}

void TaskContext::FinishMotion() {
  if (!object) return;
  reference = object->last_target();
  Vec3 r, p;
  object->Desired(&r, &p);
  motion_base_rotation += r;
  motion_base_translation += p;
  object.reset();
}

bool TaskContext::Replanning() const {
  return std::any_of(finger.begin(), finger.end(),
                     [](const FingerState& s) { return s.replanning; });
}

}  // namespace inhand
