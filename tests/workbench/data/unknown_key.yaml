name: unknown_key
object:
  shape: sphere
  masss: 0.05
