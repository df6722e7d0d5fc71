// CompositeController: the per-finger control laws of the local manipulation controller
// (paper §II.B, Fig. 3) acting on a Cartesian fingertip reference x_ref, which IK turns into
// joint servo targets.
//
//  - composite law (grip, manipulation): P on position, PI on force, superimposed into one
//    contact-position deviation: x_ref += Δp_ff + Δp_fb;  x_cmd = x_ref + u (Kf e + Ki ∫e),
//    e = f_des - f, u the planned force direction. The integral removes static force error.
//  - hybrid law (exploration): position in the contact tangent plane, force along the normal:
//    x_ref moves towards the goal projected on the plane ⟂ n at bounded speed;
//    x_cmd = x_ref + n (Kf e + Ki ∫e).
//  - position law (free motion): x_ref moves towards the goal at bounded speed; x_cmd = x_ref.
//
// inputs: measured fingertip centre, planned contact displacement, direction, desired and
// sensed normal force, dt. outputs: the fingertip command x_cmd (palm frame). State: x_ref and
// the force integral per finger (FingerLawState), reset bumplessly on primitive switches.
#pragma once

#include "core/common/types.h"

namespace inhand {

struct CompositeConfig {
  double force_p = 0.002;          // Kf [m/N]
  double force_i = 0.04;           // Ki [m/(N s)]
  double max_force_offset = 0.02;  // bound on |Kf e + Ki ∫e| (anti-windup) [m]
  double max_lead = 0.008;         // bound on |x_ref - tip| [m]
  double tangent_gain = 3.0;       // hybrid tangent-plane position gain [1/s]
  double max_speed = 0.04;         // reference speed bound, position law [m/s]
  double slide_speed = 0.04;       // reference speed bound, hybrid law (sliding back) [m/s]
  // bound on how fast the force channel backs the tip away from the contact [m/s]; 0: none.
  // A push on the object presses a grip finger far above its set force (7 N against 1.5 N in
  // contingency_push_far): the integral, at force_i per N, backs the finger off at ~0.4 m/s
  // and the grip makes way for the object (the hand then holds it with two fingers, or not
  // at all). Bounded, the finger yields like a stiff spring (the P term and the pad) for the
  // length of an impact and backs off only as fast as a settled over-force asks.
  double max_retract_speed = 0.0;
  // bound on the hybrid reference's tangential acceleration [m/s^2]; 0: none (the reference
  // speed steps). What the servo feedforward (LocalControllerConfig::servo) drives the
  // finger's inertia with: a stepped speed has no finite acceleration to feed forward.
  double slide_accel = 0.0;
  // composite law: the position feedback moves x_ref in the contact tangent plane only
  bool tangential_feedback = true;
  // composite law, direction carry [s]; 0: off (the command's depth offset follows the planned
  // direction u at once). A grip finger presses ~1 cm deep along u; when the plan's direction
  // turns (the set of grip fingers changes at a let-go or re-grip: 10-17 deg in the gait), the
  // command then steps ~2 mm sideways and the sticking contact rolls the object with it. With
  // a carry time the depth offset already pressed stays where it was (the command is
  // continuous) and moves over to the new direction with this time constant, while new depth
  // goes along the new u at once.
  double direction_time = 0.0;
};

struct FingerLawState {
  Vec3 x_ref = Vec3::Zero();  // fingertip reference, palm frame [m]
  double integral = 0.0;      // Ki ∫e [m]
  double f_des = -1.0;        // last tick's desired force (< 0: none yet) [N]
  Vec3 x_cmd = Vec3::Zero();  // last command
  Vec3 v_ref = Vec3::Zero();  // hybrid law: x_ref's tangential velocity [m/s]
  Vec3 a_ref = Vec3::Zero();  // ... and acceleration [m/s^2]
  // composite law with a direction carry: the depth offset's direction and depth last tick,
  // and the part of it still carried in an earlier direction (x_cmd - x_ref - offset) [m]
  Vec3 offset_dir = Vec3::Zero();
  double depth = 0.0;
  Vec3 carry = Vec3::Zero();
};

class CompositeController {
 public:
  explicit CompositeController(const CompositeConfig& config = {}) : config_(config) {}

  // bumpless start of a force-controlled law from the measured tip and the last command:
  // x_ref at the tip, the integral holding the last command's depth along `u`. Where the new
  // set-point is below the sensed force (a grip finger turning explorer), the depth is scaled
  // by f_des / f, as a linear contact would need, instead of integrating the way down.
  // With the servo's own tip stiffness along u known (`stiffness` > 0, [N/m]) the depth comes
  // down by (f - f_des) / stiffness instead, and x_ref keeps the last command's tangential
  // lead: only the contact's share of the command goes, and what holds the finger against its
  // own weight and the K cross terms stays (scaled, the gait thumb under the sphere dropped
  // from 1.9 N to nothing and fell 6 mm off the surface).
  void StartForce(FingerLawState* s, const Vec3& tip, const Vec3& u, double f_des = 0.0,
                  double f = 0.0, double stiffness = 0.0) const;
  // start of the position law: x_ref at the last command
  void StartPosition(FingerLawState* s, const Vec3& tip) const;

  // @pre u is unit (or zero: no force channel)
  // dp_fb: the position channel's P correction (Kp applied by the planner), dp_ff the motion
  // compliance: the finger's compliance along u [m/N] (0: none); the force channel's depth
  // then also moves by compliance x the change of f_des (the feedforward, see ForceChannel).
  // push: the direction the force channel moves the command in, with push·u = 1 (zero: u);
  // through an anisotropic finger stiffness K the depth along K⁻¹u gives a force along u
  Vec3 Composite(FingerLawState* s, const Vec3& tip, const Vec3& dp_ff, const Vec3& dp_fb,
                 const Vec3& u, double f_des, double f, double dt, double compliance = 0.0,
                 const Vec3& push = Vec3::Zero(), double direction_time = -1.0) const;
  // @pre n is unit
  Vec3 Hybrid(FingerLawState* s, const Vec3& tip, const Vec3& goal, const Vec3& n, double f_des,
              double f, double dt) const;
  Vec3 Position(FingerLawState* s, const Vec3& goal, double dt) const;

  const CompositeConfig& config() const { return config_; }

 private:
  Vec3 ForceChannel(FingerLawState* s, const Vec3& u, double f_des, double f, double dt,
                    double compliance = 0.0, const Vec3& push = Vec3::Zero(),
                    double direction_time = 0.0) const;
  void BoundLead(FingerLawState* s, const Vec3& tip) const;
  CompositeConfig config_;
};

}  // namespace inhand
