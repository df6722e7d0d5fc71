name: duplicate_key
object:
  mass: 0.05
  radius: 0.02
  mass: 5
