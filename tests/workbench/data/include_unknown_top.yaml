include: ../../../scenarios/paper/hold_sphere.yaml
name: include_unknown_top
zz_key: 1
