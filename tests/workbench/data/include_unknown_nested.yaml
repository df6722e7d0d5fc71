include: ../../../scenarios/paper/hold_sphere.yaml
name: include_unknown_nested
object:
  radius: 0.02
  colour: red
