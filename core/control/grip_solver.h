// GripSolver: the contact forces of a grasp by friction feasibility (an option of the force
// planner's grip law, force_planner.h G1-G2; `controller.grip_solver`).
//
// The force planner chooses directions (through the centroid or along the normals) and then
// magnitudes; the friction the contacts must carry is only bounded afterwards (G1), and the
// bound on a 3-4 contact grasp that holds a weight's MOMENT (the weight acts at the object's
// centre, not at the contacts' centroid) is not a scalar level: it depends on where each
// contact is. This solver plans each contact's full force vector at once.
//
// Law. Given the contact points p_i and the sensed contact normals n_i (palm frame, unit, into
// the object), the resultant R the controller asks for (its position PI: the inferred unknown
// load) and the moment M about the adjustable contacts' centroid c (the caller passes the
// load's moment, (ô - c) x R with ô the object centre estimate: the load acts at the object),
// find forces f_i, i.e. the normal parts ν_i = n_i·f_i, solving
//     min Σ ν_i                                                              (S1)
//     Σ f_i = R - Σ_fixed,   Σ (p_i - c) x f_i = M - Σ_fixed (p_j - c) x f_j  (S2)
//     f_i in the pyramid  { Σ_k λ_ik (n_i + μ t_ik), λ_ik >= 0 }             (S3)
//     min_force <= ν_i <= min(max_force / sqrt(1 + μ²), ν̄_i)  (|f_i| <= max_force) (S4)
//     Σ ν_i >= n g                                                           (S5)
// μ = mu_min / friction_margin is the ASSUMED coefficient (a controller parameter, never the
// object's), the t_ik `edges` unit tangents evenly around n_i: the pyramid is inscribed in
// the cone of μ, so every planned force lies inside it. g is the light-object grip level (the
// planner's grip_force x slip): a light object keeps the grip it has today, and (S1) then only
// chooses where the extra normal force goes. ν̄_i is the finger's own bound where the caller
// gives one (finger_bound.h; a floor above it is lowered to it). Contacts with a set force (an
// exploring finger's 0.1 N) press along their normal with it and enter (S2)'s right-hand side.
//
// (S1)-(S5) is a small LP (3-4 contacts x 4-8 edges, 6 equality rows). It is solved by a dense
// simplex in which the equality rows (the moment rows scaled by 1/L, L the contacts' spread,
// so that both are in newtons) and the lower bounds carry residual variables at the cost W
// per newton (an exact penalty: W exceeds any multiplier of (S1), ~ 1/μ), so the LP is always
// feasible and a grasp that cannot balance R and M inside the cones gets the least-residual
// forces and says so (`feasible` false, the plan's `saturated`) instead of running away.
//
// Contact points known only to σ_i (a noisy tactile point; the caller states it): the moment
// any set of forces makes about c is then known only to ~Σ σ_i |f_i|, and near the edge of
// the cones' feasibility (an opposing pair whose normals miss each other by the friction the
// assumed μ allows: the thumb and M on a capsule's two caps) balancing the moment exactly
// costs newtons of squeeze per 0.1 N mm: (S1)'s minimum swings between the level (the grasp
// just infeasible, a residual left) and 2-3 times it (just feasible) from one tick to the next
// as the points move by their noise, and the finger forces chase the swings. So the caller may
// give a band b:
//     |(Σ (p_i - c) x f_i - M)_k| <= b, k = x, y, z, at no cost                 (S2')
// in place of (S2)'s moment rows (b = 0: (S2) exactly, the same LP as without the band).
//
// inputs: contacts (point, normal, set force), R, M, μ, bounds. outputs: per contact the force
// vector and its normal part; the residual of (S2); feasible.
#pragma once

#include <vector>

#include "core/common/types.h"

namespace inhand {

struct GripSolverConfig {
  double mu = 0.4 / 1.5;    // assumed friction coefficient with its margin [-]
  int edges = 4;            // sides of the friction pyramid (>= 3)
  double min_force = 0.3;   // normal force no adjustable contact goes below [N]
  double max_force = 4.0;   // largest |f_i| [N]
  double penalty = 1000.0;  // W: cost of one newton of residual [-]
  double tolerance = 1e-6;  // residual counted as infeasible [N]
};

struct GripContact {
  Vec3 point = Vec3::Zero();   // palm frame [m]
  Vec3 normal = Vec3::Zero();  // unit, into the object
  double fixed_force = -1.0;   // >= 0: pressed along the normal with this force, not planned
  double min_force = -1.0;     // < 0: the config's min_force [N]
  // >= 0: the most this finger's normal part may be (finger_bound.h: what it can press in its
  // posture); the config's cap of (S4) still applies [N]
  double max_normal = -1.0;
  // (S1)'s cost of one newton of this contact's normal force is 1 - stick: a small stick
  // (~0.01) keeps the force where it was among equally good plans [-]
  double stick = 0.0;
};

struct GripSolution {
  Vec3 centroid = Vec3::Zero();  // of the adjustable contacts
  std::vector<Vec3> force;       // on the object, per contact [N]
  std::vector<double> normal;    // ν_i = n_i·f_i [N]
  double residual_force = 0.0;   // |Σ f - R| [N]
  double residual_moment = 0.0;  // |Σ (p - c) x f - M| [N m]
  bool feasible = false;         // (S2)-(S5) all met (false also with no adjustable contact)
  int pivots = 0;
};

class GripSolver {
 public:
  explicit GripSolver(const GripSolverConfig& config = {}) : config_(config) {}
  // moment about the centroid of the adjustable contacts; level: g of (S5), the mean normal
  // force the adjustable contacts keep at least [N]; moment_band: (S2)'s moment rows hold
  // only to within this, per axis, at no cost (b of (S2'), below) [N m]
  GripSolution Solve(const std::vector<GripContact>& contacts, const Vec3& resultant,
                     const Vec3& moment, double level = 0.0, double moment_band = 0.0) const;
  const GripSolverConfig& config() const { return config_; }
  // the centroid of the adjustable contacts (no set force), about which Solve takes `moment`;
  // zero with none
  static Vec3 Centroid(const std::vector<GripContact>& contacts);

 private:
  GripSolverConfig config_;
};

}  // namespace inhand
