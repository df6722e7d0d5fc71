# an object away from the hand, sizes left at their defaults (set object.shape with --set)
include: ../../../scenarios/common/hand.yaml
name: free_object
object:
  mass: 0.1
  position: [0.3, 0.3, 0.1]
