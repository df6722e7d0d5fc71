// HandModel: the hand's kinematics read from its URDF, one serial chain per finger from the
// palm (the URDF's root link) to the fingertip frame `X_tip` (X = T, F, M, R) at the centre of
// the tactile sphere. Every origin, rpy and axis comes from the URDF; the only convention
// assumed is the naming: revolute joints `X_j0`..`X_j3` in proximal-to-distal order, any
// number of fixed joints between them, and a sphere collision on `X_tip` giving the tip radius.
//
// inputs: a finger's four joint angles. outputs: palm-frame link frames, fingertip position
// and its 3x4 positional Jacobian. Pure Eigen after loading; no allocation per call.
#pragma once

#include <array>
#include <string>

#include "core/common/types.h"

namespace inhand {

using TipJacobian = Eigen::Matrix<double, 3, kJointsPerFinger>;

class HandModel {
 public:
  // one revolute joint: child frame = parent frame * origin * Rot(axis, q)
  struct Joint {
    std::string name;
    Pose origin = Pose::Identity();   // fixed transforms before this joint folded in
    Vec3 axis = Vec3::UnitX();        // unit, in the joint frame
    double lower = 0.0, upper = 0.0;  // [rad]
    // the servo's torque limit (the URDF's `effort`, the hand's spec) [N m]; 0: not stated
    double effort = 0.0;
  };
  struct Chain {
    std::array<Joint, kJointsPerFinger> joints;
    Pose tip = Pose::Identity();  // last joint's child frame -> X_tip
    double tip_radius = 0.0;      // [m]
  };
  // frames of the four joints' child links and the tip, palm frame
  using LinkFrames = std::array<Pose, kJointsPerFinger + 1>;

  // throws std::runtime_error naming the file and what is missing
  static HandModel FromUrdfFile(const std::string& path);
  static HandModel FromUrdfString(const std::string& xml, const std::string& origin = "urdf");
  // the repository's hand (models/hand/inhand_hand.urdf)
  static HandModel Default();

  const Chain& chain(Finger f) const { return chains_[Index(f)]; }
  LinkFrames Frames(Finger f, const FingerJoints& q) const;
  Vec3 TipPosition(Finger f, const FingerJoints& q) const;
  // d TipPosition / dq, palm frame
  TipJacobian Jacobian(Finger f, const FingerJoints& q) const;
  // the same from the frames Frames(f, q) gave (no second pass over the chain)
  TipJacobian Jacobian(Finger f, const LinkFrames& frames) const;
  // both in one pass
  void TipPositionAndJacobian(Finger f, const FingerJoints& q, Vec3* p, TipJacobian* J) const;
  // the same, and the distal joint d (the last link's origin, Frames(f, q)[kJointsPerFinger - 1])
  // with its Jacobian d d / dq, in the same pass: bit for bit what Frames, Jacobian(frames) and
  // PointJacobian(frames, d) give (d and Jd may both be null: TipPositionAndJacobian)
  void TipAndDistalJacobians(Finger f, const FingerJoints& q, Vec3* p, TipJacobian* J, Vec3* d,
                             TipJacobian* Jd) const;
  // d point / dq of a point fixed to the tip link, given where it is at q (palm frame): a
  // contact point on the fingertip
  TipJacobian PointJacobian(Finger f, const FingerJoints& q, const Vec3& point) const;
  // the same from the frames Frames(f, q) gave
  TipJacobian PointJacobian(Finger f, const LinkFrames& frames, const Vec3& point) const;

  double tip_radius(Finger f) const { return chains_[Index(f)].tip_radius; }
  // the joints' torque limits [N m] (0 where the URDF states none)
  FingerJoints Effort(Finger f) const;
  FingerJoints Lower(Finger f) const;
  FingerJoints Upper(Finger f) const;
  JointVector Lower() const;
  JointVector Upper() const;
  // canonical name of joint 4*finger + j ("T_j0".."R_j3")
  const std::string& JointName(int index) const;

  static FingerJoints Slice(const JointVector& q, Finger f) {
    return q.segment<kJointsPerFinger>(Index(f) * kJointsPerFinger);
  }
  static void Place(Finger f, const FingerJoints& qf, JointVector* q) {
    q->segment<kJointsPerFinger>(Index(f) * kJointsPerFinger) = qf;
  }

 private:
  std::array<Chain, kNumFingers> chains_;
};

}  // namespace inhand
