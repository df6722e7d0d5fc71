// The simulated world: the composed MuJoCo scene, stepped; the only owner of mjModel/mjData.
// It turns MuJoCo state into two things that never mix: a SensorFrame (what the controller may
// see: joint angles, fingertip tactile readings, a noisy vision pose) and GroundTruth (what the
// trace and the metrics see).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace inhand::sim {

// a MuJoCo error, a compile failure or a diverging simulation
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// installs handlers so MuJoCo never prompts or writes MUJOCO_LOG.TXT: errors throw SimError,
// warnings are counted per mjData (checked after each step). Idempotent.
void InstallMujocoHandlers();
// the MuJoCo warnings of this thread so far, and the latest one's text (the tests' guard)
int MujocoWarningCount();
const std::string& LastMujocoWarning();

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// compiles MJCF text through a VFS; throws SimError with MuJoCo's message
ModelPtr CompileXml(const std::string& xml, const std::string& name = "scene.xml");

struct PadTruth {
  int contacts = 0;              // pad-object contacts
  double force = 0.0;            // sum of their normal forces [N]
  Vec3 friction = Vec3::Zero();  // sum of their friction forces on the object, palm frame [N]
  Vec3 point = Vec3::Zero();     // force-weighted contact point, palm frame [m]
};

// one contact of the object: where, and the force on the object (normal and friction)
struct ContactTruth {
  Vec3 point = Vec3::Zero();  // palm (world) frame [m]
  Vec3 force = Vec3::Zero();  // on the object, palm (world) frame [N]
};

// read once per control tick (World::Truth); the trace, the metrics and the video overlay
// take their true values from here
struct GroundTruth {
  double t = 0.0;
  Pose object = Pose::Identity();
  Vec3 linear_velocity = Vec3::Zero();   // world [m/s]
  Vec3 angular_velocity = Vec3::Zero();  // world [rad/s]
  std::array<PadTruth, kNumFingers> pads{};
  // per finger, the object against its links other than the pad (the link skin's reading)
  std::array<LinkTactileReading, kNumFingers> links{};
  int other_contacts = 0;              // object against hand geoms that are not fingertip pads
  std::vector<ContactTruth> contacts;  // every contact of the object (the pads' ones too)
  JointVector q = JointVector::Zero();
  bool human_holding = false;
};

class World {
 public:
  // builds the scene from the scenario; throws SimError / std::runtime_error
  explicit World(const scenario::Scenario& s);
  World(const scenario::Scenario& s, const std::string& xml);

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  double time() const { return data_->time; }

  void SetJointTargets(const JointVector& q_desired);
  // n physics steps, applying disturbances; throws SimError on a warning or non-finite state
  void Step(int n);
  void ReleaseObject();
  bool human_holding() const;

  // puts the hand and the object in a recorded state (replay); no physics step
  void SetState(const JointVector& q, const Pose& object);

  GroundTruth Truth() const;
  // the controller's view, with the scenario's seeded noise; advances the noise streams
  SensorFrame Sense(const GroundTruth& truth);

 private:
  void Init();
  void CheckHealth() const;

  scenario::Scenario scenario_;
  ModelPtr model_;
  DataPtr data_;
  int object_body_ = -1, object_geom_ = -1, object_qpos_ = -1, object_qvel_ = -1, weld_ = -1;
  std::array<int, kNumFingers> pad_geom_{};
  // per body: the finger it is a link of and which link (0 nearest the palm); -1 elsewhere
  std::vector<int> finger_of_body_, link_of_body_;
  std::array<int, kNumJoints> joint_qpos_{}, actuator_{};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  PoseEstimate vision_;
  double next_vision_ = 0.0;
};

}  // namespace inhand::sim
