name: include_dir
include: .
object: {mass: 0.05}
