name: bad_shape
object:
  shape: torus
