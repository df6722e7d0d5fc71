# a feather-light object and a huge twist after the human lets go: accelerations beyond what
# MuJoCo accepts, so the simulation must stop with a clear message
include: ../../../scenarios/paper/hold_sphere.yaml
name: diverge
duration: 4.0
object:
  mass: 1.0e-6
  disturbances:
    - {time: 2.5, duration: 1.0, torque: [100, 0, 0], force: [0, 0, 1000]}
