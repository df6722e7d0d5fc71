name: wrong_type
duration: 2.0
object:
  mass: heavy
