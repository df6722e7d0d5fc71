// ServoForce: the force a grip finger's joint servo presses on the object, from sensed
// quantities only, and the tangential force loop that closes each contact's planned friction
// on it (`controller.tangential_gain`, LocalControllerConfig).
//
// Estimate. The hand's servo drives each joint with tau = kp (q_s - q): q_s the target the
// controller sent last tick (its own output), q the sensed joint angles, kp the hand's stated
// gain. Quasi-static, and neglecting the finger's own weight and damping, those torques balance
// the force f the tip presses on the object at the sensed contact point p:
//     tau = J_cᵀ f,   J_c = ∂p/∂q   (p fixed to the tip link, HandModel::PointJacobian)
// four joints, three components: the least-squares  f̂ = (J_c J_cᵀ)⁻¹ J_c tau.
// Measured in the Fig. 8 grasp against the pads' true contact forces: within 0.1-0.4 N (the
// thumb's +0.4 N along z is its links' weight). It is what the servo pushes with, not ground
// truth: the tactile sensor gives the normal part only, and this gives the rest.
//
// Loop. The composite law's force channel closes the normal part ν_i = n_i·f_i of a planned
// force f_i on the tactile reading (along the sensed normal n_i). Its tangential part, the
// friction the plan gives that contact (the grip solver: the weight's share inside the assumed
// cone), is otherwise never commanded: it is whatever the position channel's lead presses
// through the finger's stiffness, and the resultant integral that asks for the weight winds up
// until that lead happens to carry it. Here it is closed on the estimate:
//     e_t = (I - n nᵀ)(f_i - f̂)                                   (tangential force error)
//     δ  <- P_t(δ + k_t dt (J Jᵀ / kp) e_t),  |δ| <= max_offset     (P_t = I - n nᵀ)
//     x_cmd <- x_cmd + δ
// J Jᵀ / kp is the tip's compliance through the IK's least-norm joint step (local_controller.h,
// servo_kp): a sticking tip moved by (J Jᵀ / kp) e pushes e more, so δ settles with the time
// constant 1/k_t where that model holds, and the integral removes what it misses. A sliding
// contact cannot deliver more than its true cone: δ then runs to its bound, the plan's cone
// (mu_min / friction_margin) keeps the target inside the assumed one.
//
// What is closed. The tangential errors e_t,i of the contacts together are a resultant, a
// moment about the object centre estimate ô and an internal (squeeze) part; `part` says which
// the loop closes (TangentialPart). The rest is removed from the errors as the least-norm set of
// tangential vectors that makes it, w_i = P_i (b + a x r_i) (r_i = p_i - ô): with G the
// tangential grasp map (rows Σ w_i and Σ r_i x w_i, those of the parts left out),
//     e' = e - Gᵀ (G Gᵀ)⁺ G e
// (a wrench the contacts cannot make, fewer than two or all on one line, stays in e).
//  - the moment is the position channel's by default: the plan's moment is only the load's
//    (zero about ô), and the moment that turns the object against what resists it (the pads'
//    torsion, the tips' twist) is pressed through the fingers' stiffness as the paper's
//    composite law does; an integral on it takes that stiffness away (measured: the Fig. 8
//    sphere tracks at 0.16 rad RMS with it closed at k_t 20, 0.0034 left out).
//  - `internal` leaves the resultant to the stiffness too: the loop then only removes the
//    squeeze nobody planned (the pre-release stress, the x wind-up's internal part).

// inputs: the hand model, sensed q, last servo targets q_s, kp, sensed contact point and
// normal, the planned force. outputs: f̂; the new offset δ.
#pragma once

#include <array>

#include "core/common/types.h"
#include "core/model/hand_model.h"

namespace inhand {

// f̂ of the law above, palm frame [N] (on the object); zero where J_c J_cᵀ is singular
Vec3 ServoContactForce(const HandModel& model, Finger f, const FingerJoints& q,
                       const FingerJoints& q_servo, double kp, const Vec3& point);

// the tangential error (I - n nᵀ)(planned - estimate) [N]; @pre n unit
Vec3 TangentialError(const Vec3& planned, const Vec3& estimate, const Vec3& n);

// what the loop closes of the contacts' tangential errors (above)
enum class TangentialPart {
  kAll,       // every tangential error
  kForce,     // the resultant and the squeeze; the moment about ô left to the stiffness
  kInternal,  // the squeeze only
};

// removes from the active contacts' errors the parts `part` does not close (above)
void RemoveTangentialWrench(TangentialPart part, const Vec3& centre,
                            const std::array<Vec3, kNumFingers>& point,
                            const std::array<Vec3, kNumFingers>& normal,
                            const std::array<bool, kNumFingers>& active,
                            std::array<Vec3, kNumFingers>* error);

// one tick of the tangential loop on the error e_t: the offset δ after this tick [m]
// @pre n unit, kp > 0; J the tip Jacobian at the sensed q
Vec3 TangentialForceStep(const Vec3& offset, const Vec3& error, const Vec3& n, const TipJacobian& J,
                         double kp, double gain, double dt, double max_offset);

}  // namespace inhand
