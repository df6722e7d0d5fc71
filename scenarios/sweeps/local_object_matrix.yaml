# Robustness of the local manipulation controller with its gains untouched: the Fig. 8 sphere
# task (rotate 0 -> 0.2 -> 0 rad about x) over the sphere's radius, mass and friction, one
# factor at a time around the paper's sphere (r 2.5 cm, 50 g, friction 1.0), and over vision
# noise x seeds. The README's robustness table is this sweep's summary.md:
#   ./inhand sweep scenarios/sweeps/local_object_matrix.yaml
# Friction: MuJoCo takes the larger of the two geoms' coefficients, so the object's friction
# alone can only raise the contact's above the pads' 1.0; the friction axis sets the pads'
# friction (hand.friction) to the same value, which makes the pair's coefficient that value.
# The object's centre stays where the human holds it; the fingers find the surface.
scenario: ../paper/fig8_sphere_rotate_x.yaml
name: local_object_matrix
set: {outputs.video: false}
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - object.radius: [0.02, 0.025, 0.03, 0.035]
  - object.mass: [0.02, 0.05, 0.1, 0.2]
  - friction:
      hand.friction: [0.5, 0.8, 1.0, 1.2]
      object.friction[0]: [0.5, 0.8, 1.0, 1.2]
  - noise.vision.position_sigma: [0.0025, 0.005, 0.01]
    seed: [1, 2, 3]
