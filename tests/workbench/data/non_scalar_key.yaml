name: non_scalar_key
object:
  [mass, radius]: 0.05
