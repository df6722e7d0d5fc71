include: ../../../scenarios/common/hand.yaml
name: child
duration: 1.5
object:
  mass: 0.07
