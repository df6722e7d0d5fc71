#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "core/sim/scene_builder.h"

namespace inhand::sim {
namespace {

thread_local std::string g_last_warning;
thread_local int g_warnings = 0;
constexpr double kMaxObjectDistance = 100.0;  // [m]
constexpr double kMaxObjectSpeed = 100.0;     // [m/s]

void OnMujocoError(const char* msg) { throw SimError(std::string("MuJoCo error: ") + msg); }
void OnMujocoWarning(const char* msg) {
  g_last_warning = msg;
  ++g_warnings;
}

int Id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw SimError("scene has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
  return id;
}

Pose PoseFrom(const mjtNum* pos, const mjtNum* quat) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(pos[0], pos[1], pos[2]);
  p.linear() = Quat(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return p;
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnMujocoError;
    mju_user_warning = OnMujocoWarning;
  });
}

int MujocoWarningCount() { return g_warnings; }
const std::string& LastMujocoWarning() { return g_last_warning; }

ModelPtr CompileXml(const std::string& xml, const std::string& name) {
  InstallMujocoHandlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw SimError("cannot create the in-memory scene file");
  const int idx = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw SimError(std::string("scene does not compile: ") + err);
  return ModelPtr(m);
}

World::World(const scenario::Scenario& s) : World(s, BuildSceneXml(s)) {}

World::World(const scenario::Scenario& s, const std::string& xml)
    : scenario_(s), model_(CompileXml(xml)), rng_(s.seed) {
  data_.reset(mj_makeData(model_.get()));
  Init();
}

void World::Init() {
  const mjModel* m = model_.get();
  object_body_ = Id(m, mjOBJ_BODY, SceneNames::kObjectBody);
  object_geom_ = Id(m, mjOBJ_GEOM, SceneNames::kObjectGeom);
  weld_ = Id(m, mjOBJ_EQUALITY, SceneNames::kHumanWeld);
  const int free_joint = m->body_jntadr[object_body_];
  object_qpos_ = m->jnt_qposadr[free_joint];
  object_qvel_ = m->jnt_dofadr[free_joint];
  finger_of_body_.assign(m->nbody, -1);
  link_of_body_.assign(m->nbody, -1);
  const int palm = Id(m, mjOBJ_BODY, SceneNames::kPalmBody);
  for (Finger f : kAllFingers) {
    pad_geom_[Index(f)] = Id(m, mjOBJ_GEOM, SceneNames::TipPad(f));
    // the finger's bodies: from its tip up to the palm
    std::vector<int> chain;
    for (int b = Id(m, mjOBJ_BODY, SceneNames::TipBody(f)); b > 0 && b != palm;
         b = m->body_parentid[b])
      chain.push_back(b);
    for (size_t k = 0; k < chain.size(); ++k) {
      const int b = chain[chain.size() - 1 - k];
      finger_of_body_[b] = Index(f);
      link_of_body_[b] = std::min(static_cast<int>(k), kJointsPerFinger - 1);
    }
    for (int j = 0; j < kJointsPerFinger; ++j) {
      const int k = Index(f) * kJointsPerFinger + j;
      joint_qpos_[k] = m->jnt_qposadr[Id(m, mjOBJ_JOINT, SceneNames::Joint(f, j))];
      actuator_[k] = Id(m, mjOBJ_ACTUATOR, SceneNames::Joint(f, j));
    }
  }
  // the hand starts in its initial posture, servos holding it there
  for (int k = 0; k < kNumJoints; ++k) {
    data_->qpos[joint_qpos_[k]] = scenario_.hand.q_initial[k];
    data_->ctrl[actuator_[k]] = scenario_.hand.q_initial[k];
  }
  model_->eq_active[weld_] = scenario_.object.human.holds ? 1 : 0;
  mj_forward(model_.get(), data_.get());
  next_vision_ = 0.0;
}

void World::SetJointTargets(const JointVector& q) {
  for (int k = 0; k < kNumJoints; ++k) {
    if (!std::isfinite(q[k]))
      throw SimError("controller asked for a non-finite target on joint " +
                     SceneNames::Joint(kAllFingers[k / 4], k % 4));
    data_->ctrl[actuator_[k]] = q[k];
  }
}

void World::Step(int n) {
  for (int i = 0; i < n; ++i) {
    // disturbances: a wrench on the object's centre while active
    mjtNum* xfrc = data_->xfrc_applied + 6 * object_body_;
    std::fill(xfrc, xfrc + 6, 0.0);
    for (const auto& d : scenario_.object.disturbances) {
      if (data_->time >= d.time && data_->time < d.time + d.duration) {
        for (int k = 0; k < 3; ++k) {
          xfrc[k] += d.force[k];
          xfrc[3 + k] += d.torque[k];
        }
      }
    }
    mj_step(model_.get(), data_.get());
    CheckHealth();
  }
}

void World::CheckHealth() const {
  const mjData* d = data_.get();
  for (int w :
       {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL}) {
    if (d->warning[w].number > 0) {
      throw SimError("simulation diverged at t=" + std::to_string(d->time) +
                     " s: MuJoCo warning: " +
                     (g_last_warning.empty() ? std::string("(no message)") : g_last_warning) +
                     " (try a smaller physics.timestep or softer contacts)");
    }
  }
  for (int i = 0; i < model_->nq; ++i) {
    if (!std::isfinite(d->qpos[i]))
      throw SimError("simulation diverged at t=" + std::to_string(d->time) +
                     " s: non-finite qpos[" + std::to_string(i) + "]");
  }
  // MuJoCo only flags values beyond 1e10; a hand-sized scene has blown up long before that
  const mjtNum* p = d->qpos + object_qpos_;
  const mjtNum* v = d->qvel + object_qvel_;
  const double dist = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (dist > kMaxObjectDistance || speed > kMaxObjectSpeed) {
    throw SimError("simulation diverged at t=" + std::to_string(d->time) + " s: the object is " +
                   std::to_string(dist) + " m from the palm moving at " + std::to_string(speed) +
                   " m/s (limits " + std::to_string(kMaxObjectDistance) + " m, " +
                   std::to_string(kMaxObjectSpeed) +
                   " m/s; try a smaller physics.timestep or smaller disturbances)");
  }
}

void World::SetState(const JointVector& q, const Pose& object) {
  for (int k = 0; k < kNumJoints; ++k) data_->qpos[joint_qpos_[k]] = q[k];
  const Quat r(object.linear());
  for (int k = 0; k < 3; ++k) data_->qpos[object_qpos_ + k] = object.translation()[k];
  data_->qpos[object_qpos_ + 3] = r.w();
  data_->qpos[object_qpos_ + 4] = r.x();
  data_->qpos[object_qpos_ + 5] = r.y();
  data_->qpos[object_qpos_ + 6] = r.z();
  mj_forward(model_.get(), data_.get());
}

void World::ReleaseObject() { model_->eq_active[weld_] = 0; }
bool World::human_holding() const { return model_->eq_active[weld_] != 0; }

GroundTruth World::Truth() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  GroundTruth g;
  g.t = d->time;
  g.object = PoseFrom(d->qpos + object_qpos_, d->qpos + object_qpos_ + 3);
  g.linear_velocity =
      Vec3(d->qvel[object_qvel_], d->qvel[object_qvel_ + 1], d->qvel[object_qvel_ + 2]);
  const Vec3 w_local(d->qvel[object_qvel_ + 3], d->qvel[object_qvel_ + 4],
                     d->qvel[object_qvel_ + 5]);
  g.angular_velocity = g.object.linear() * w_local;
  for (int k = 0; k < kNumJoints; ++k) g.q[k] = d->qpos[joint_qpos_[k]];
  g.human_holding = human_holding();
  // contacts of the object: each one's force, and per pad the normal force and the
  // force-weighted point
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int other = -1;
    if (c.geom1 == object_geom_) other = c.geom2;
    if (c.geom2 == object_geom_) other = c.geom1;
    if (other < 0) continue;
    mjtNum f[6], world[3];
    mj_contactForce(m, d, i, f);
    mju_rotVecMatT(world, f, c.frame);                         // contact frame -> world
    const double sign = c.geom2 == object_geom_ ? 1.0 : -1.0;  // f is geom1's on geom2
    g.contacts.push_back(
        {Vec3(c.pos[0], c.pos[1], c.pos[2]), sign * Vec3(world[0], world[1], world[2])});
    // the friction part: the contact-frame force without its normal row
    const mjtNum tangential[3] = {0.0, f[1], f[2]};
    mjtNum friction[3];
    mju_rotVecMatT(friction, tangential, c.frame);
    const double fn = std::max(0.0, static_cast<double>(f[0]));
    bool pad = false;
    for (int p = 0; p < kNumFingers; ++p) {
      if (other != pad_geom_[p]) continue;
      pad = true;
      PadTruth& t = g.pads[p];
      t.contacts++;
      t.point += fn * Vec3(c.pos[0], c.pos[1], c.pos[2]);
      t.force += fn;
      t.friction += sign * Vec3(friction[0], friction[1], friction[2]);
    }
    if (pad || m->geom_bodyid[other] == 0) continue;
    g.other_contacts++;
    const int b = m->geom_bodyid[other];
    if (finger_of_body_[b] < 0) continue;
    LinkTactileReading& l = g.links[finger_of_body_[b]];
    l.in_contact = true;
    l.force += fn;
    l.link = l.link < 0 ? link_of_body_[b] : std::min(l.link, link_of_body_[b]);
  }
  for (PadTruth& t : g.pads) {
    if (t.force > 1e-12) t.point /= t.force;
  }
  return g;
}

SensorFrame World::Sense(const GroundTruth& g) {
  const auto& n = scenario_.noise;
  SensorFrame s;
  s.t = g.t;
  for (int k = 0; k < kNumJoints; ++k) s.q[k] = g.q[k] + n.joint_sigma * normal_(rng_);
  // the link skin: noise-free (no draw, so the other readings' noise is unchanged), the pads'
  // threshold
  for (int p = 0; p < kNumFingers; ++p) {
    if (g.links[p].force > scenario_.hand.tactile_threshold) s.link_tactile[p] = g.links[p];
  }
  for (int p = 0; p < kNumFingers; ++p) {
    const PadTruth& t = g.pads[p];
    TactileReading& r = s.tactile[p];
    r.point_sigma = n.tactile_point_sigma;
    r.force = std::max(0.0, t.force + (t.contacts ? n.tactile_force_sigma * normal_(rng_) : 0.0));
    r.in_contact = t.contacts > 0 && r.force > scenario_.hand.tactile_threshold;
    if (r.in_contact) {
      r.point = t.point + n.tactile_point_sigma * Vec3(normal_(rng_), normal_(rng_), normal_(rng_));
    } else {
      r.force = 0.0;
    }
  }
  // vision: a fresh noisy estimate at the vision rate, held in between
  if (g.t + 1e-12 >= next_vision_) {
    vision_.valid = true;
    vision_.stamp = g.t;
    vision_.pose = g.object;
    vision_.pose.translation() +=
        n.vision_position_sigma.cwiseProduct(Vec3(normal_(rng_), normal_(rng_), normal_(rng_)));
    const Vec3 rv =
        n.vision_orientation_sigma.cwiseProduct(Vec3(normal_(rng_), normal_(rng_), normal_(rng_)));
    // the vision system states its accuracy (a calibrated sensor's covariance)
    vision_.position_sigma = n.vision_position_sigma;
    vision_.orientation_sigma = n.vision_orientation_sigma;
    if (rv.norm() > 0)
      vision_.pose.linear() =
          Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix() * g.object.linear();
    next_vision_ += 1.0 / n.vision_rate;
    if (next_vision_ <= g.t) next_vision_ = g.t + 1.0 / n.vision_rate;
  }
  s.object = vision_;
  return s;
}

}  // namespace inhand::sim
