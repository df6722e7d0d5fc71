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
};

struct PlannedContact {
  Vec3 point = Vec3::Zero();  // palm frame [m]
  double fixed_force = -1.0;  // >= 0: this contact's force is set, not planned [N]
  // non-zero: push along this unit direction (e.g. the contact normal estimate) instead of
  // towards the centroid; the magnitudes then come from the least squares alone
  Vec3 direction = Vec3::Zero();
};

struct ForcePlan {
  Vec3 centroid = Vec3::Zero();
  std::vector<Vec3> direction;    // unit, force on the object
  std::vector<double> magnitude;  // [N]
  Vec3 resultant_force = Vec3::Zero();
  Vec3 resultant_moment = Vec3::Zero();  // about the centroid
  bool valid = false;                    // false with fewer than two balancing contacts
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
