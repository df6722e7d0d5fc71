// Moment-balanced grip directions: where the grip forces are planned along the sensed contact
// normals (force_direction: normal), the normals of a sphere meet at its centre and the grip has
// no moment about it; on flat faces, edges and cylinders they do not meet. Two opposing
// contacts on parallel faces, offset along the face (the thumb under a box 2 cm further from the
// palm than the middle finger above it), are a couple: at the release the object turns until the
// normals line up (a box or a capsule lying along x turned 0.3 rad about y) and the position
// feedback fights that couple for the rest of the task (orientation RMS 0.026-0.037 rad, the
// thumb 28 % under its desired force).
//
// Law. Let o be the estimated object centre (vision fused with the contacts: the moment
// reference where the unknown weight acts), p_i the contact points, n_i the unit normal
// estimates (the force on the object along them) and a_i the normal force each contact is
// planned to press with. The normal forces leave the moment
//     M = Σ (p_i - o) × a_i n_i
// about o. Each contact gets a tangential component t_i ⟂ n_i, the least-norm set that cancels
// M without changing the resultant:
//     min Σ |t_i|²   s.t.   Σ t_i = 0,   Σ (p_i - o) × t_i = -M,
// solved in the tangent bases B_i (t_i = B_i s_i): s = Aᵀ (A Aᵀ + εI)⁻¹ b with the moment rows
// divided by the mean lever (so both row kinds are forces), ε a small damping for contact sets
// that cannot balance every axis (two contacts: not about the line through them). The friction
// the tangential part needs must exist at a coefficient the controller does not know, so each
// |t_i| is capped at max_tangent a_i (mu_min / friction_margin: inside the ASSUMED cone with its
// margin); where the cap binds, the balance is partial and the position feedback carries the
// rest. The direction is u_i = (a_i n_i + t_i) / |a_i n_i + t_i|. With normals that meet at o
// (a sphere) M = 0 and u_i = n_i.
//
// Load rows (`load`, LocalControllerConfig::balance_load). The same tangential parts can also
// carry the friction load of the force planner's grip law (force_planner.h, G1): the part r of
// the resultant R the position feedback asks for that the normal forces do not deliver,
// r = R - Σ a_i n_i. With Σ t_i = r (instead of 0) friction is planned where it is needed
// rather than left to the fingertips' uncontrolled tangential stiffness. Why: in the Fig. 8
// grasp (the thumb under the sphere, its normal tilted 19° by its 8 mm offset, F, M, R above)
// no set of positive normal forces lifts the object or even cancels the thumb's sideways push
// (the thumb's x component can only be balanced by fingers that also press down), so every
// gram is carried by friction: measured before the release, the thumb's friction is at its cone
// (1.7 of 1.85 N, pushing +x against -0.4..-0.9 N on F, M, R: stress the human's hold carries and
// the release lets go). Same cap (the assumed cone), same least norm; where the cap binds, the
// load is carried in part and the position feedback carries the rest.
//
// inputs: contact points, normal estimates and planned normal forces, the object centre estimate,
// the cap, the load. outputs: unit force directions. No object geometry, mass or friction.
#pragma once

#include <vector>

#include "core/common/types.h"

namespace inhand {

struct BalanceContact {
  Vec3 point = Vec3::Zero();   // palm frame [m]
  Vec3 normal = Vec3::Zero();  // unit, the force on the object along it
  double force = 0.0;          // the normal force it presses with [N]
  bool adjustable = true;      // false: its force is set (an explorer); it only adds moment
};

// one unit direction per contact (the normal where it is not adjustable or has no force)
// `load`: the net tangential force the set is to carry (Σ t_i = load; zero: none, the
// resultant unchanged)
std::vector<Vec3> BalanceMoments(const std::vector<BalanceContact>& contacts, const Vec3& centre,
                                 double max_tangent, const Vec3& load = Vec3::Zero());

}  // namespace inhand
