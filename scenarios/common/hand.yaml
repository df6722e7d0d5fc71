# The hand, the physics and the sensors shared by the paper scenarios. Scenarios include this
# file and override what they change.
duration: 5.0
control_rate: 500          # Hz; the local controller's cycle
physics:
  timestep: 0.001          # s
  integrator: implicit
  cone: pyramidal          # the paper: Coulomb friction cones as four-sided pyramids
  # MuJoCo's soft friction creeps under a sustained tangential load: with impratio 1 a held
  # 50 g sphere slides out of a 1 N fingertip grasp within 3 s; impratio 10 (friction stiffer
  # than the normal constraint) slows that to ~30 s, and the no-slip post-pass removes it
  # (60 s hold: 3.8 mm displacement, no drop)
  impratio: 10
  noslip_iterations: 5
  iterations: 50
hand:
  urdf: hand/inhand_hand.urdf
  kp: 2.0                  # joint position servo gain, N m / rad
  damping: 0.05
  friction: 1.0
  tactile_threshold: 0.02  # N
  # fingers open around the place the human holds the object
  initial_q:
    T: [0.0, -0.062, 0.617, 0.730]
    F: [0.062, 0.623, 0.119, 0.187]
    M: [0.0, 0.616, 0.0, 0.0]
    R: [-0.062, 0.623, 0.119, 0.187]
noise:
  vision: {position_sigma: 0.0, orientation_sigma: 0.0, rate: 30}
  tactile: {point_sigma: 0.0, force_sigma: 0.0}
  joints: {sigma: 0.0}
cameras:
  - {name: front, position: [0.30, 0.20, 0.15], lookat: [0.07, 0.0, 0.03], fovy: 45}
  - {name: side, position: [0.09, -0.32, 0.06], lookat: [0.07, 0.0, 0.03], fovy: 45}
  - {name: top, position: [0.12, 0.0, 0.35], lookat: [0.07, 0.0, 0.03], fovy: 45}
outputs:
  video: false
  width: 640
  height: 480
  fps: 30
  camera: front
  figures: true
