# truncated: the controller block is gone
name: no_controller
object:
  shape: sphere
  mass: 0.05
