# The hand, the physics and the sensors shared by the paper scenarios. Scenarios include this
# file and override what they change.
# A fragment, not a scenario: it has no controller block, so `inhand run` and `inhand validate`
# refuse it alone ("controller.type: missing ... is not a scenario by itself"); every key here
# is checked when a scenario that includes it loads (tests/workbench/scenario_test.cc).
duration: 5.0
control_rate: 500          # Hz; the local controller's cycle
physics:
  timestep: 0.001          # s
  integrator: implicit
  # Friction cones. The paper's simulator used four-sided pyramids; here they are elliptic
  # (true Coulomb cones). With pyramidal cones MuJoCo carries the normal force on the pyramid's
  # edge constraints, whose stiffness then depends on friction and on impratio: the fingertip
  # contacts bounced (lost for one 2 ms tick, then a spike, every ~8 ms) whenever the object
  # moved, and that chatter dominated every force-tracking error (Fig. 8 cylinder, worst finger
  # 0.17 of the desired force, Fig. 9 explore RMS 0.036 N on pyramids; 0.125 and 0.029 N on
  # elliptic cones).
  cone: elliptic
  # MuJoCo's soft friction creeps under a sustained tangential load: with impratio 1 a held
  # 50 g sphere slides out of a 1 N fingertip grasp within 3 s. impratio makes friction stiffer
  # than the normal constraint and the no-slip post-pass removes the rest of the creep (60 s
  # hold: 3.8 mm, no drop). 30 rather than 10: elliptic friction is softer than the pyramids'
  # and at 10 the contacts slip during rotations (robustness sweep, scenarios/sweeps/
  # local_object_matrix.yaml: orientation RMS 0.023 -> 0.005 rad for a 20 g sphere, 0.023 -> 0.005 at
  # friction 0.8).
  impratio: 30
  noslip_iterations: 5
  iterations: 50
  njmax: 600               # constraint rows MuJoCo allocates
  nconmax: 120             # contacts MuJoCo allocates
hand:
  urdf: hand/inhand_hand.urdf
  kp: 2.0                  # joint position servo gain, N m / rad
  damping: 0.05
  friction: 1.0            # fingertip pads, sliding
  link_friction: 1.0       # finger links and palm, sliding
  link_timeconst: 0.004    # contact time constant of the links and the palm [s]
  # fingertip pads a little softer than the links (solref time constant [s]): at the 0.1 N of
  # an exploring finger a stiffer pad barely penetrates and the contact is lost whenever the
  # object moves a tenth of a millimetre (Fig. 9 explore RMS with impratio 10: 0.029 N at
  # 0.004, 0.025 at 0.006; softer still costs orientation tracking in the robustness sweep)
  pad_timeconst: 0.006
  pad_solimp: [0.9, 0.95, 0.001]  # MuJoCo solimp of the pads: dmin, dmax, width [m]
  # Torsional friction of the pads (pad_condim 4) per unit of their contact's sliding µ [m]:
  # the scene gives the pads MuJoCo's torsional coefficient pad_torsional * µ, a length: the
  # torque about the contact normal is at most that times the normal force N. µ is the contact's
  # sliding coefficient, which MuJoCo takes as the larger of the pad's (friction above) and the
  # object's; it takes the larger torsion too, and the objects' torsional friction is 0 (rigid:
  # no contact patch of their own), so this sets every pad contact's.
  # What a real pad gives: pressed on the object it makes a Hertz contact, patch radius
  # a = (3 N R* / (4 E*))^(1/3), R* = 8 mm (the 12 mm pad on a 25 mm sphere: 1/(1/12 + 1/25)),
  # E* ~ 1.3 MPa (rubber, E 1 MPa, Poisson 0.5, on a rigid object): a = 1.3 mm at 0.5 N, 1.7 mm
  # at 1 N, 2.4 mm at 3 N. Under the Hertz pressure p0 sqrt(1 - r^2/a^2) the friction torque is
  # at most (3 pi / 16) mu a N = 0.59 mu a N, i.e. pad_torsional = (3 pi / 16) a: 0.0012 for a
  # 2 mm patch (0.0008-0.0015 over 0.5-3 N), about a quarter of the 0.005 here.
  # The default stays at 0.005 (the value before this parameter) because the controllers still
  # lean on it (docs/status.md, "Torsional friction ..."): with 0.0012 the object
  # matrix also holds 150 g, but the gait drops 150 g, the ellipsoid and the 9 cm cylinder
  # (seeds 1, 4) of its object matrix and one axis-matrix run, and the cylinder's gait slows to
  # 0.27 rad/s: in S5 (T away) the off-centre weight's moment about the F-R axis (~12 N mm) is
  # carried by F's and R's torsion, which 0.005 x 3.2 N each holds and 0.0012 does not.
  #   --set hand.pad_torsional=0.0011780972450961724    the 2 mm contact patch, (3 pi / 16) a
  pad_torsional: 0.005
  tactile_threshold: 0.02  # N
  # fingers open around the place the human holds the object
  initial_q:
    T: [0.0, -0.062, 0.617, 0.730]
    F: [0.062, 0.623, 0.119, 0.187]
    M: [0.0, 0.616, 0.0, 0.0]
    R: [-0.062, 0.623, 0.119, 0.187]
object:
  timeconst: 0.004         # contact time constant of the object's surface [s]
  human: {weld_timeconst: 0.02}  # the human's hold on the object: weld time constant [s]
noise:
  vision: {position_sigma: 0.0, orientation_sigma: 0.0, rate: 30}
  tactile: {point_sigma: 0.0, force_sigma: 0.0}
  joints: {sigma: 0.0}
cameras:
  - {name: front, position: [0.205, 0.105, 0.125], lookat: [0.085, 0.0, 0.053], fovy: 37}
  - {name: side, position: [0.09, -0.32, 0.06], lookat: [0.07, 0.0, 0.03], fovy: 45}
  - {name: top, position: [0.12, 0.0, 0.35], lookat: [0.07, 0.0, 0.03], fovy: 45}
outputs:
  video: false
  width: 640
  height: 480
  fps: 30
  camera: front
  figures: true
