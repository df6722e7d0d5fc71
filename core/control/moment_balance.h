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
// inputs: contact points, normal estimates and planned normal forces, the object centre estimate,
// the cap. outputs: unit force directions. No object geometry, mass or friction.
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
std::vector<Vec3> BalanceMoments(const std::vector<BalanceContact>& contacts, const Vec3& centre,
                                 double max_tangent);

}  // namespace inhand
