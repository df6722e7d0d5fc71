name: include_empty
include: empty.yaml
object: {mass: 0.05}
