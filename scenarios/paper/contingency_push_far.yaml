# Contingency, harder: as contingency_knock_finger.yaml with a longer push (12 N for 30 ms).
# It takes F (and often M) off the sphere; the grip fingers resist it (they back off at most
# gait_controller.yaml's composite.max_retract_speed), so it carries the sphere ~1.6 cm; F's
# re-approach, aimed at the last contact moved with the estimated object displacement (and
# again from the newest estimate after replan_retry if it has not touched), re-grips, and the
# regrasp period afterwards completes. With the compliant grasp of before (the force integral
# backing R and T off at ~0.4 m/s) the push carried it 3 cm and the recovery held by chance.
# Acceptance (ground truth): no drop, F back in the grasp, the state sequence of one period.
include: contingency_knock_finger.yaml
name: contingency_push_far
description: a longer push carries the sphere away; F's re-approach retries until it touches
object:
  disturbances:
    - {time: 2.5, duration: 0.03, force: [0.0, -12.0, 0.0]}
