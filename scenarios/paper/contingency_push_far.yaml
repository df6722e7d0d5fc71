# Contingency, harder: as contingency_knock_finger.yaml with a longer push (12 N for 30 ms)
# that carries the sphere about 3 cm before the hand catches it. F loses its contact; its first
# re-approach, aimed at the last contact moved with the estimated object displacement, does
# not touch, so after replan_retry it looks again from the newest estimate, one overshoot
# further, and re-grips; the regrasp period afterwards completes.
# Acceptance (ground truth): no drop, F back in the grasp, the state sequence of one period.
include: contingency_knock_finger.yaml
name: contingency_push_far
description: a longer push carries the sphere away; F's re-approach retries until it touches
object:
  disturbances:
    - {time: 2.5, duration: 0.03, force: [0.0, -12.0, 0.0]}
