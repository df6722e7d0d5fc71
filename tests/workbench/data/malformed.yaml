name: malformed
object:
  shape: sphere
  mass: [0.05
