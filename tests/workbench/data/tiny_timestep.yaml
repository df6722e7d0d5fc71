include: ../../../scenarios/paper/hold_sphere.yaml
name: tiny_timestep
physics:
  timestep: 1.0e-9
