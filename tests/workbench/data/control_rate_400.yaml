include: ../../../scenarios/paper/hold_sphere.yaml
name: control_rate_400
control_rate: 400
