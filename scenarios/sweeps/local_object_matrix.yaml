# The object matrix of the local manipulation controller (issue 9): the Fig. 8 task (rotate
# 0 -> 0.2 -> 0 rad about x, scenarios/paper/fig8_object.yaml) with ONE controller file
# (scenarios/paper/local_controller.yaml), only the object block (and the sensors' noise)
# changing: one factor at a time around the paper's sphere (r 2.5 cm, 50 g, friction 1.0),
# other shapes, vision noise x seeds 1-5, and a combination. The table in docs/robustness.md is this
# sweep's summary.md; `ctest --preset long -R object_matrix` runs it and asserts every row:
# outcome ok, orientation RMS <= 0.02 rad noise-free / <= 0.03 rad with noise, final error
# <= 0.01 rad noise-free, worst finger's grip-force RMS error <= 20 % of desired.
#   ./inhand sweep scenarios/sweeps/local_object_matrix.yaml
# Friction: MuJoCo takes the larger of the two geoms' coefficients, so the friction axis sets
# the pads' (hand.friction), the finger links' (hand.link_friction) and the object's to the same
# value: every contact the object can make has that coefficient.
# Shapes keep about the sphere's extent along the grasp (the fingers find the surface): the
# object's centre stays where the human holds it.
scenario: ../paper/fig8_object.yaml
name: local_object_matrix
set: {outputs.video: false}
metrics:
  - orientation.rms_error_rad
  - orientation.final_error_rad
  - max_displacement_after_release_m
  - fingers.worst.grip_force_rms_error_rel
grids:
  - object.radius: [0.02, 0.025, 0.03, 0.035]
  - object.mass: [0.02, 0.05, 0.1, 0.15, 0.2, 0.25]
  - friction:
      hand.friction: [0.5, 0.7, 1.0, 1.2]
      hand.link_friction: [0.5, 0.7, 1.0, 1.2]
      object.friction[0]: [0.5, 0.7, 1.0, 1.2]
  - shape:
      label: [ellipsoid]
      object.shape: [ellipsoid]
      object.semi_axes: [[0.025, 0.03, 0.022]]
  - shape:
      label: [capsule_x, capsule_y, capsule_z]
      object.shape: [capsule, capsule, capsule]
      object.radius: [0.022, 0.022, 0.022]
      object.height: [0.04, 0.04, 0.04]
      object.rpy: [[0, 1.5707963267948966, 0], [1.5707963267948966, 0, 0], [0, 0, 0]]
  - shape:
      label: [rounded_box]
      object.shape: [rounded_box]
      object.size: [[0.048, 0.05, 0.046]]
      object.edge_radius: [0.008]
  - shape:
      label: [box]
      object.shape: [box]
      object.size: [[0.048, 0.05, 0.046]]
  - noise:
      label: [p5mm, p5mm_o50mrad]
      noise.vision.position_sigma: [0.005, 0.005]
      noise.vision.orientation_sigma: [0.0, 0.05]
    seed: [1, 2, 3, 4, 5]
  - combination:
      label: [r3cm_100g_mu0.7]
      object.radius: [0.03]
      object.mass: [0.1]
      hand.friction: [0.7]
      hand.link_friction: [0.7]
      object.friction[0]: [0.7]
