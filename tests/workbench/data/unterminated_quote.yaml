name: "unterminated_quote
object:
  mass: -5
controller:
  type: joint_grasp
