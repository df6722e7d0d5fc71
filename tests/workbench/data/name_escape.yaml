include: ../../../scenarios/paper/hold_sphere.yaml
name: ../victim
