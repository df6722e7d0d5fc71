# Finger gait about any axis (issue 10): the sphere of Fig. 8 (r 2.5 cm, 50 g) turned 2 pi about
# a commanded palm axis at a commanded mean rate, with 0.5 cm vision noise. The task is given in
# the user's terms, {type: rotate, axis, angle, rate}; the controller derives the step, the
# order in which the fingers explore and each finger's comfortable contact from the axis
# (core/task/gait_plan.h), on the one gait grasp of gait_controller.yaml. Other axes:
#   ./inhand run scenarios/paper/gait_sphere.yaml --set 'controller.tasks[1].axis=[0,-1,0]'
# Acceptance (ground truth): >= 2 pi about the commanded axis, no drop, off-axis drift <= 0.1 rad.
include: gait_object.yaml
name: gait_sphere
description: the sphere turned 2 pi about a commanded axis by the derived finger gait
object:
  shape: sphere
  radius: 0.025
