// FingerBound: the largest normal force a grip finger can press on the object in its present
// posture (`controller.finger_bound`, LocalControllerConfig), from the hand's own spec and the
// sensed joint angles and contact point only (no object property).
//
// A fixed max_force bounds every finger alike, but what a finger delivers depends on its
// posture: measured in the Fig. 8 grasp of a 6 x 5 x 4.4 cm ellipsoid, the planner asked the
// thumb 3.5 N and it delivered 2.34 N for the whole task (grip error 0.335), while the position
// PI kept asking a resultant the thumb could not press. Two limits, each along the sensed
// contact normal n at the sensed contact point p:
//
// (E) effort. The joint servos' torques are clipped at the hand's effort limit τ_j (the URDF's
//     `effort`, 0.7 N m per joint here; the simulation applies the same one). Quasi-static, a
//     force f on the object at p needs τ = J_cᵀ f, J_c = ∂p/∂q (HandModel::PointJacobian). A
//     grip force is its normal part ν plus friction t (|t| <= μ ν inside the assumed cone, the
//     planners keep it there), so with a_j = J_c's column j
//         |a_j·f| <= ν (|a_j·n| + μ |a_j - (a_j·n) n|)   and   ν_E = min_j τ_j / (|a_j·n| + μ |P_t
//         a_j|)
//     is the largest normal force every joint can hold whatever friction the cone allows.
// (O) offset. The composite law's force channel presses the command at most max_offset
//     (`composite.max_force_offset`) deep, and the servo (gain kp, the hand's) turns a depth d
//     into a force through the finger's compliance along n, c = nᵀ J Jᵀ n / kp (J the tip's
//     Jacobian, the IK's least-norm joint step; the compliance the force feedforward uses,
//     `servo_kp`):
//         ν_O = max_offset / c = max_offset kp / (nᵀ J Jᵀ n)
//     The pads' own compliance comes on top: it is an upper bound. Measured on that thumb
//     (depth at its 2 cm bound): ν_O 2.41 N, delivered 2.34 N. The stiffness model's normal part
//     kp nᵀ (J Jᵀ)⁻¹ n d (a tip held in all three directions) predicts 25 N there: the thumb's
//     tip is held along the normal only, so the compliance along n is what counts.
//
// The bound is share x min(ν_E, ν_O) (share < 1: the IK's damping and posture pull, the links'
// own weight, the model's error); a limit whose data is missing (no effort stated, kp 0) is
// left out.
//
// inputs: hand model, the finger's sensed q, the sensed contact point and normal estimate, μ,
// kp, max_offset. outputs: ν_E, ν_O [N] (+inf where unknown).
#pragma once

#include "core/common/types.h"
#include "core/model/hand_model.h"

namespace inhand {

struct FingerBound {
  double effort = 0.0;  // ν_E [N]
  double offset = 0.0;  // ν_O [N]
  double Value(double share) const;
};

// @pre n unit
FingerBound FingerForceBound(const HandModel& model, Finger f, const FingerJoints& q,
                             const Vec3& point, const Vec3& n, double mu, double kp,
                             double max_offset);

}  // namespace inhand
