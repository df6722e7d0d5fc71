// ResultantReach: anti-windup of the resultant the position PI asks for, by what the grasp's
// contact normals can deliver (`controller.position.resultant_span`).
//
// The resultant R (local_controller.h: the PI on the pose error, its load take-up) is a force
// the grip contacts are to exert on the object. A contact pushes along its normal n_i (into the
// object) and adds friction inside its cone; a direction the normals do not reach can only be
// served by friction, at most μ Σ ν_i (μ the ASSUMED coefficient, ν_i the sensed normal forces:
// what the grip presses now). On flat faces (a box: every normal ±the face normal) or along a
// cylinder's axis that is a direction the normals have no component in. An integral that keeps
// integrating an error along such a direction winds up (measured on the box in the Fig. 8 grasp:
// the release jumps it 4.4 mm along x, the take-up and the integral ask R_x = -2 N of a 50 g
// box, the grip solver squeezes the thumb to its cap to get that friction, and the grasp
// chatters), while on a sphere the same error along x IS served by the normals (they meet at
// its centre from different sides) and is what pushes it back over the thumb.
//
// Law. With the unit normals n_i of the grip contacts in contact, the scatter
//     N = (1/n) Σ n_i n_iᵀ = Σ_k λ_k e_k e_kᵀ     (λ_max the largest, all >= 0)
// says how much of the normals lies along each principal direction e_k. Its reach along e_k is
//     w_k = min(1, λ_k / (κ λ_max))               (κ = resultant_span)
// (1: the normals serve it as well as their main direction, within κ; 0: no normal has a
// component there). A resultant v = Σ c_k e_k is split into the part the normals reach and the
// part only friction can carry, and the second is bounded by the friction the grip presses for
// (one bound for all of it: the cones are round):
//     v' = Σ w_k c_k e_k + clamp_norm(Σ (1 - w_k) c_k e_k, φ μ Σ ν_i)      (φ = span_friction)
// so a resultant across flat faces keeps at most φ of the grip's friction (0: none) and one the
// normals reach is left as it is. The integral is bounded so each tick (it integrates only what
// the contacts can deliver: conditional integration), and so is the resultant handed to the
// force planner. N is frame-free (no gravity axis, no object model): the sensed normals only,
// and v' does not depend on the choice of e_k where λ_k repeat. Fewer than two normals: v' = v.
//
// inputs: unit normals and sensed normal forces of the grip contacts, μ, B, κ, φ.
// outputs: the axes e_k, the reach w_k and the friction bound; Clamp(v) = v'.
#pragma once

#include <vector>

#include "core/common/types.h"

namespace inhand {

struct ResultantReach {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns e_k, orthonormal
  Vec3 reach = Vec3::Ones();                           // w_k
  double friction = 1e300;                             // φ μ Σ ν_i [N]
  // v', the part the normals reach plus the friction part bounded by `friction`
  Vec3 Clamp(const Vec3& v) const;
};

// normals: unit, into the object; forces: the sensed normal force of each [N]; mu: the assumed
// friction coefficient (with its margin); span: κ in (0, 1]; friction_share: φ
ResultantReach NormalReach(const std::vector<Vec3>& normals, const std::vector<double>& forces,
                           double mu, double span, double friction_share);

}  // namespace inhand
