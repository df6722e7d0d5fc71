include: ../../../scenarios/paper/hold_sphere.yaml
name: long_run
duration: 3600
physics:
  timestep: 1.0e-4
