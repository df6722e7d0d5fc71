name: café
object: {mass: 0.05}
controller: {type: joint_grasp}
