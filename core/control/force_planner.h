// ForcePlanner: the contact-force half of the local manipulation controller (paper §II.B,
// Fig. 2). Only force magnitudes are sensed, so the planner chooses the force directions, all
// through the centroid p̄ of the balancing contacts (zero resultant moment about p̄), and the
// magnitudes along them so the resultant force is ~zero.
//
// For the balancing set B, f_i = α |p̄ - p_i| is an exact zero-resultant distribution
// (Σ (p̄ - p_i) = 0), so it is the reference; α is the smallest scale that gives a mean of
// `grip_force` and a minimum of `min_force`. Contacts with a fixed desired force (an
// exploration finger's 0.1 N) push towards p̄ too; the balancing contacts absorb that force in
// the regularised least-squares sense: f = f_ref + argmin |U δ + b|² + λ|δ|².
//
// The object's weight is unknown, so the resultant the planner aims at is a parameter: zero in
// the paper; the local controller passes the resultant its object-position feedback asks for
// (a PI on the vision position error), which the same least squares distributes.
//
// Grip law (the grip level follows the load; no object mass or friction is known). Let R be the
// resultant asked for (the inferred load: the unknown weight and disturbances), f the planned
// normal magnitudes along u_i, and r = R - Σ f_i u_i the part of R the normal forces do not
// deliver. The object is in equilibrium only if friction carries r; with the tangential load
// shared in proportion to the normal forces (each contact's share of the friction capacity),
// contact i carries t_i = r f_i / Σf, and it stays inside a friction cone of the ASSUMED
// coefficient mu_min with a margin m_f iff |t_i| <= mu_min f_i / m_f, i.e. for every contact
//     Σ f >= m_f |r| / mu_min.                                                         (G1)
// The grip level (the mean force) is therefore
//     g = max(grip_force * s, m_f |r| / (mu_min n)),                                   (G2)
// where grip_force is the light-object level (a light object, whose R is small, keeps it) and
// s >= 1 the slip factor the caller raises where tactile data show a contact slipping (the
// cone of the true µ was left: a contact the assumed µ does not describe). The level is a
// LOWER bound on the mean (the resultant rows may ask for more: a heavy object resting on the
// thumb needs the thumb's force above the level, not a compromise with it), each contact's
// force lies in [min_force * s_i, max_force_i] (max_force_i: what finger i can press, the
// config's max_force or lower where the caller states the finger's own bound), and where (G1)
// cannot be met below the bounds the plan says so (saturated). A finger at its bound leaves the
// rest of the resultant to the others (the bounded least squares), or to friction.
//
// inputs: contact points (palm frame), optional fixed forces, desired resultant. outputs: per
// contact a unit direction (the force the finger applies to the object) and a magnitude.
#pragma once

#include <vector>

#include "core/common/types.h"

namespace inhand {

struct ForcePlannerConfig {
  double grip_force = 1.0;       // mean force over the balancing contacts [N]
  double min_force = 0.3;        // no balancing contact gets less [N]
  double regularization = 0.05;  // λ: how far the balance may bend the reference [-]
  // grip law (G1-G2): the friction coefficient the controller assumes (not the object's), the
  // margin on the friction cone and the largest normal force a finger may be asked for
  double mu_min = 0.4;           // [-]
  double friction_margin = 1.5;  // [-]
  double max_force = 4.0;        // [N]
};

struct PlannedContact {
  Vec3 point = Vec3::Zero();  // palm frame [m]
  double fixed_force = -1.0;  // >= 0: this contact's force is set, not planned [N]
  // non-zero: push along this unit direction (e.g. the contact normal estimate) instead of
  // towards the centroid; the magnitudes then come from the least squares alone
  Vec3 direction = Vec3::Zero();
  double slip = 1.0;  // s_i >= 1: this contact slips, its minimum force and the level rise
  // >= 0: what this finger can press in its posture (finger_bound.h), below max_force [N]
  double max_force = -1.0;
  double point_sigma = 0.0;  // how well `point` is known (the grip solver's moment band) [m]
  double stick = 0.0;        // the grip solver's GripContact::stick [-]
};

struct ForcePlan {
  Vec3 centroid = Vec3::Zero();
  std::vector<Vec3> direction;    // unit, force on the object
  std::vector<double> magnitude;  // [N]
  Vec3 resultant_force = Vec3::Zero();
  Vec3 resultant_moment = Vec3::Zero();  // about the centroid
  double grip_level = 0.0;               // g of (G2), the mean the plan was held to [N]
  Vec3 friction_load = Vec3::Zero();     // r: the resultant friction must carry [N]
  // the part of the resultant the plan cannot deliver: the friction load beyond what the
  // assumed cone carries at the planned forces (the grip solver: R - Σ f_i) [N]
  Vec3 undelivered = Vec3::Zero();
  bool saturated = false;  // (G1) or a minimum needs more than max_force
  bool valid = false;      // false with fewer than two balancing contacts
};

class ForcePlanner {
 public:
  explicit ForcePlanner(const ForcePlannerConfig& config = {}) : config_(config) {}
  ForcePlan Plan(const std::vector<PlannedContact>& contacts,
                 const Vec3& resultant = Vec3::Zero()) const;
  const ForcePlannerConfig& config() const { return config_; }

 private:
  ForcePlannerConfig config_;
};

}  // namespace inhand
