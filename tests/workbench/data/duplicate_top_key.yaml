name: duplicate_top_key
duration: 2
object: {mass: 0.05}
duration: 3
