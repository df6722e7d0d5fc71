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
// moment about the object centre estimate ô and an internal (squeeze) part. The moment part is
// left out (unless `tangential_moment`): the plan's moment is only the load's (zero about ô),
// and the moment that turns the object against what resists it (the pads' torsion, the tips'
// twist) is the position channel's, pressed through the fingers' stiffness as the paper's
// composite law does; an integral on it takes that stiffness away (measured: the Fig. 8 sphere
// tracks at 0.16 rad RMS with it closed at k_t 20, 0.003 without the loop). The least-norm
// set of tangential vectors w_i = P_i (a x r_i) (r_i = p_i - ô) with the errors' moment
// m = Σ r_i x e_t,i is removed, A a = m with A = Σ [r_i]ₓᵀ P_i [r_i]ₓ:
//     e'_t,i = e_t,i - P_i (a x r_i)
// so the loop closes the resultant and the squeeze, the weight's share and the wind-up.
//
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

// removes the errors' moment about `centre` (above) from the active contacts' errors
void RemoveTangentialMoment(const Vec3& centre, const std::array<Vec3, kNumFingers>& point,
                            const std::array<Vec3, kNumFingers>& normal,
                            const std::array<bool, kNumFingers>& active,
                            std::array<Vec3, kNumFingers>* error);

// one tick of the tangential loop on the error e_t: the offset δ after this tick [m]
// @pre n unit, kp > 0; J the tip Jacobian at the sensed q
Vec3 TangentialForceStep(const Vec3& offset, const Vec3& error, const Vec3& n, const TipJacobian& J,
                         double kp, double gain, double dt, double max_offset);

}  // namespace inhand
