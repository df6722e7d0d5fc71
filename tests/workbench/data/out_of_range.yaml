name: out_of_range
object:
  shape: sphere
  radius: 0.025
  mass: -0.1
