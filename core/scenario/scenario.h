// A scenario file, resolved and validated: a plain struct the simulation and the app read.
// Loading merges `include:` files (the including file wins), applies `--set key=value`
// overrides, fills defaults, and checks every key, type, range and file, failing with
// "file:line: key.path: what is wrong". Each struct's fields are read, checked and written back
// (the resolved scenario) by one visitor (core/scenario/archive.h) in scenario.cc; a field's
// initialiser here is its only default.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/types.h"
#include "core/scenario/controller_yaml.h"
#include "core/scenario/reader.h"

namespace inhand::scenario {

struct PhysicsSpec {
  double timestep = 0.001;  // [s]
  std::string integrator = "implicit";
  std::string cone = "pyramidal";  // the paper's four-sided friction pyramids
  double impratio = 1.0;
  int iterations = 50;
  int noslip_iterations = 0;
  Vec3 gravity{0, 0, -9.81};
  int njmax = 600;    // constraint rows MuJoCo allocates (more: the simulation stops)
  int nconmax = 120;  // contacts MuJoCo allocates
};

struct HandSpec {
  std::string urdf = "hand/inhand_hand.urdf";  // once loaded: absolute, checked to exist
  JointVector q_initial = JointVector::Zero();
  double kp = 2.0;             // position servo gain [N m / rad]
  double damping = 0.05;       // joint damping [N m s / rad]
  double armature = 0.0005;    // [kg m^2]
  double friction = 1.0;       // fingertip pad sliding friction coefficient
  double link_friction = 1.0;  // sliding friction of the finger links and the palm
  // contact model at the fingertip pads: 3 point contact with friction, 4 adds torsional
  // friction (a soft pad), 6 adds rolling friction
  int pad_condim = 4;
  // torsional friction of the pads (condim >= 4) per unit of the contact's sliding coefficient
  // [m]: the torque about the contact normal is at most pad_torsional * mu * N. A Hertz contact
  // patch of radius a resists a twist with at most (3 pi / 16) mu a N, so a pad with patch
  // radius a has pad_torsional = (3 pi / 16) a (scenarios/common/hand.yaml: ~1.2 mm for a 2 mm
  // patch). The scene gives the pads that coefficient at the µ of their contact with the object
  // (Scenario::PadTorsionalFriction)
  double pad_torsional = 0.005;
  // stiffness of the fingertip pads: MuJoCo contact time constant [s] (>= 2 physics steps)
  double pad_timeconst = 0.004;
  // MuJoCo solimp of the pads (dmin, dmax, width [m]): how the pad's impedance grows with depth
  Vec3 pad_solimp{0.9, 0.95, 0.001};
  double link_timeconst = 0.004;    // contact time constant of the links and the palm [s]
  double tactile_threshold = 0.02;  // smallest force a pad reports as contact [N]
};

// the "human" that holds the object until the hand has it (paper Fig. 5)
struct HumanSpec {
  bool holds = true;
  double release_time = -1.0;      // release at this time [s] (< 0: not by time)
  bool release_on_request = true;  // release when the controller reports a stable grasp
  double release_delay = 0.2;      // wait after the request before letting go [s]
  double weld_timeconst = 0.02;    // stiffness of the human's hold: weld time constant [s]
};

struct DisturbanceSpec {
  double time = 0.0;           // [s]
  double duration = 0.01;      // [s]
  Vec3 force = Vec3::Zero();   // on the object's centre, world frame [N]
  Vec3 torque = Vec3::Zero();  // [N m]
};

struct ObjectSpec {
  std::string shape = "sphere";  // sphere, cylinder, ellipsoid, capsule, box, rounded_box
  // the dimensions of the shape (each shape reads only its own)
  double radius = 0.025;               // sphere, cylinder, capsule [m]
  double height = 0.09;                // cylinder, capsule: full length [m]
  Vec3 semi_axes{0.03, 0.025, 0.022};  // ellipsoid [m]
  Vec3 box_size{0.04, 0.04, 0.04};     // box, rounded_box: full edge lengths [m] (key `size`)
  double edge_radius = 0.006;          // rounded_box: radius of its edges and corners [m]
  double mass = 0.05;                  // [kg]
  // sliding, torsional [m], rolling [m]. MuJoCo takes the larger of the two geoms' values, and a
  // rigid object has no contact patch of its own: torsional 0 leaves it to the pad's
  // (HandSpec::pad_torsional)
  Vec3 friction{1.0, 0.0, 0.0001};
  double timeconst = 0.004;          // contact time constant of the object's surface [s]
  Vec3 position{0.085, 0.0, 0.055};  // initial, palm frame [m]
  Vec3 rpy = Vec3::Zero();           // initial orientation, roll-pitch-yaw [rad]
  HumanSpec human;
  std::vector<DisturbanceSpec> disturbances;

  // MuJoCo's size triple: sphere (r), cylinder/capsule (r, half length), ellipsoid
  // (semi-axes), box and rounded_box (half extents)
  Vec3 size() const;
};

struct NoiseSpec {
  // per palm axis (a scalar in the file: the same on every axis); the orientation noise is a
  // rotation vector with these sigmas
  Vec3 vision_position_sigma = Vec3::Zero();     // [m]
  Vec3 vision_orientation_sigma = Vec3::Zero();  // [rad]
  double vision_rate = 30.0;                     // [Hz]
  double tactile_point_sigma = 0.0;              // [m]
  double tactile_force_sigma = 0.0;              // [N]
  double joint_sigma = 0.0;                      // [rad]
};

struct CameraSpec {
  std::string name;
  Vec3 position{0.32, 0.22, 0.16};
  Vec3 lookat{0.07, 0.0, 0.03};
  double fovy = 45.0;  // [deg]
};

struct OutputSpec {
  bool video = false;
  int width = 640, height = 480;
  double fps = 30.0;
  std::string camera = "front";
  bool frames_png = false;
  bool figures = true;
  bool overlays = true;
  double force_scale = 0.02;        // force arrow length per newton in the video [m/N]
  double min_arrow_length = 0.012;  // shortest arrow for a non-zero force [m]
  bool desired_forces = false;      // ghost arrows of the desired normal forces in the video
  bool storyboard = true;           // figures/storyboard.png with a video: a frame per state change
  int trace_decimation = 1;         // write every n-th control tick
};

struct Scenario {
  std::string file;  // the scenario file as given
  std::string name;
  std::string description;
  uint64_t seed = 1;
  double duration = 5.0;        // [s]
  double control_rate = 500.0;  // [Hz]
  PhysicsSpec physics;
  HandSpec hand;
  ObjectSpec object;
  NoiseSpec noise;
  // a scenario's `cameras:` replaces these
  std::vector<CameraSpec> cameras = {CameraSpec{"front"}, CameraSpec{"side", {0.10, -0.35, 0.10}}};
  OutputSpec outputs;
  ControllerSpec controller;  // built by BuildController (core/scenario/controller_yaml.h)

  int steps_per_control() const;
  // MuJoCo's torsional coefficient of the fingertip pads [m]: hand.pad_torsional times the
  // sliding µ of a pad's contact with the object, which MuJoCo takes as the larger of the two
  // geoms' (the object's own torsional friction is 0 unless the scenario gives it more)
  double PadTorsionalFriction() const;
  // the resolved scenario as YAML text: every field, written by the visitors
  std::string ResolvedYaml() const;
};

// one `--set key.path=value` override; the value is parsed as YAML
struct Override {
  std::string key;
  std::string value;
};
Override ParseOverride(const std::string& text);  // throws std::invalid_argument

// a name that becomes a folder, a file name or an MJCF attribute (a run's, a camera's, a
// sweep's): 1-100 of A-Za-z0-9_.- starting with a letter, digit or '_', so that it can neither
// leave its folder nor end an attribute. SafeNameRule() says so, for a message.
bool IsSafeName(const std::string& name);
std::string SafeNameRule();

// loads, merges includes and overrides, validates; throws ScenarioError
Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides = {});

}  // namespace inhand::scenario
