#include "core/model/hand_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace inhand {
namespace {

Pose ToPose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  out.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return out;
}

[[noreturn]] void Fail(const std::string& origin, const std::string& what) {
  throw std::runtime_error(origin + ": " + what);
}

double TipRadius(const urdf::Link& tip) {
  std::vector<urdf::CollisionSharedPtr> all = tip.collision_array;
  if (all.empty() && tip.collision) all.push_back(tip.collision);
  for (const auto& c : all) {
    if (c && c->geometry && c->geometry->type == urdf::Geometry::SPHERE)
      return static_cast<const urdf::Sphere&>(*c->geometry).radius;
  }
  return -1.0;
}

HandModel::Chain ReadChain(const urdf::ModelInterface& model, Finger f, const std::string& origin) {
  const std::string prefix(1, Letter(f));
  const std::string tip_name = prefix + "_tip";
  urdf::LinkConstSharedPtr link = model.getLink(tip_name);
  if (!link) Fail(origin, "no link '" + tip_name + "'");
  const std::string root = model.getRoot()->name;

  // walk tip -> palm, then fold fixed joints into the next revolute joint's origin
  std::vector<urdf::JointConstSharedPtr> path;
  while (link->name != root) {
    urdf::JointConstSharedPtr j = link->parent_joint;
    if (!j) Fail(origin, "link '" + link->name + "' is not connected to '" + root + "'");
    path.push_back(j);
    link = model.getLink(j->parent_link_name);
  }
  HandModel::Chain chain;
  Pose pending = Pose::Identity();
  int next = 0;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& j = **it;
    pending = pending * ToPose(j.parent_to_joint_origin_transform);
    if (j.type == urdf::Joint::FIXED) continue;
    const std::string expected = prefix + "_j" + std::to_string(next);
    if (j.type != urdf::Joint::REVOLUTE || j.name != expected || next >= kJointsPerFinger)
      Fail(origin, "finger " + prefix + ": expected revolute joint '" + expected + "', found '" +
                       j.name + "'");
    HandModel::Joint& out = chain.joints[next++];
    out.name = j.name;
    out.origin = pending;
    out.axis = Vec3(j.axis.x, j.axis.y, j.axis.z);
    if (out.axis.norm() < 1e-12) Fail(origin, "joint '" + j.name + "' has a zero axis");
    out.axis.normalize();
    if (!j.limits) Fail(origin, "joint '" + j.name + "' has no limits");
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
    out.effort = std::max(0.0, j.limits->effort);
    pending = Pose::Identity();
  }
  if (next != kJointsPerFinger)
    Fail(origin, "finger " + prefix + ": " + std::to_string(next) + " revolute joints, need 4");
  chain.tip = pending;
  chain.tip_radius = TipRadius(*model.getLink(tip_name));
  if (chain.tip_radius <= 0) Fail(origin, "link '" + tip_name + "' has no sphere collision");
  return chain;
}

Pose JointMotion(const HandModel::Joint& j, double q) {
  Pose m = j.origin;
  m.linear() = m.linear() * Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  return m;
}

}  // namespace

HandModel HandModel::FromUrdfString(const std::string& xml, const std::string& origin) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) Fail(origin, "not a valid URDF");
  HandModel hand;
  for (Finger f : kAllFingers) hand.chains_[Index(f)] = ReadChain(*model, f, origin);
  return hand;
}

HandModel HandModel::FromUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return FromUrdfString(ss.str(), path);
}

HandModel HandModel::Default() {
  return FromUrdfFile(std::string(INHAND_MODELS_DIR) + "/hand/inhand_hand.urdf");
}

HandModel::LinkFrames HandModel::Frames(Finger f, const FingerJoints& q) const {
  const Chain& c = chains_[Index(f)];
  LinkFrames out;
  Pose x = Pose::Identity();
  for (int j = 0; j < kJointsPerFinger; ++j) {
    x = x * JointMotion(c.joints[j], q[j]);
    out[j] = x;
  }
  out[kJointsPerFinger] = x * c.tip;
  return out;
}

Vec3 HandModel::TipPosition(Finger f, const FingerJoints& q) const {
  return Frames(f, q)[kJointsPerFinger].translation();
}

void HandModel::TipPositionAndJacobian(Finger f, const FingerJoints& q, Vec3* p,
                                       TipJacobian* J) const {
  TipAndDistalJacobians(f, q, p, J, nullptr, nullptr);
}

void HandModel::TipAndDistalJacobians(Finger f, const FingerJoints& q, Vec3* p, TipJacobian* J,
                                      Vec3* d, TipJacobian* Jd) const {
  const Chain& c = chains_[Index(f)];
  std::array<Vec3, kJointsPerFinger> axis, at;
  Pose x = Pose::Identity();
  for (int j = 0; j < kJointsPerFinger; ++j) {
    x = x * JointMotion(c.joints[j], q[j]);
    axis[j] = x.linear() * c.joints[j].axis;
    at[j] = x.translation();
  }
  *p = (x * c.tip).translation();
  for (int j = 0; j < kJointsPerFinger; ++j) J->col(j) = axis[j].cross(*p - at[j]);
  if (d == nullptr) return;
  *d = at[kJointsPerFinger - 1];
  for (int j = 0; j < kJointsPerFinger; ++j) Jd->col(j) = axis[j].cross(*d - at[j]);
}

TipJacobian HandModel::PointJacobian(Finger f, const FingerJoints& q, const Vec3& point) const {
  return PointJacobian(f, Frames(f, q), point);
}

TipJacobian HandModel::PointJacobian(Finger f, const LinkFrames& frames, const Vec3& point) const {
  const Chain& c = chains_[Index(f)];
  TipJacobian J;
  for (int j = 0; j < kJointsPerFinger; ++j)
    J.col(j) = (frames[j].linear() * c.joints[j].axis).cross(point - frames[j].translation());
  return J;
}

TipJacobian HandModel::Jacobian(Finger f, const FingerJoints& q) const {
  Vec3 p;
  TipJacobian J;
  TipPositionAndJacobian(f, q, &p, &J);
  return J;
}

TipJacobian HandModel::Jacobian(Finger f, const LinkFrames& frames) const {
  return PointJacobian(f, frames, frames[kJointsPerFinger].translation());
}

FingerJoints HandModel::Effort(Finger f) const {
  FingerJoints v;
  for (int j = 0; j < kJointsPerFinger; ++j) v[j] = chains_[Index(f)].joints[j].effort;
  return v;
}

FingerJoints HandModel::Lower(Finger f) const {
  FingerJoints v;
  for (int j = 0; j < kJointsPerFinger; ++j) v[j] = chains_[Index(f)].joints[j].lower;
  return v;
}

FingerJoints HandModel::Upper(Finger f) const {
  FingerJoints v;
  for (int j = 0; j < kJointsPerFinger; ++j) v[j] = chains_[Index(f)].joints[j].upper;
  return v;
}

JointVector HandModel::Lower() const {
  JointVector v;
  for (Finger f : kAllFingers) Place(f, Lower(f), &v);
  return v;
}

JointVector HandModel::Upper() const {
  JointVector v;
  for (Finger f : kAllFingers) Place(f, Upper(f), &v);
  return v;
}

const std::string& HandModel::JointName(int index) const {
  if (index < 0 || index >= kNumJoints) throw std::out_of_range("joint index");
  return chains_[index / kJointsPerFinger].joints[index % kJointsPerFinger].name;
}

}  // namespace inhand
