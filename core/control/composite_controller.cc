#include "core/control/composite_controller.h"

#include <algorithm>

namespace inhand {
namespace {

Vec3 Bounded(const Vec3& v, double bound) {
  const double n = v.norm();
  return n > bound ? Vec3(v * (bound / n)) : v;
}

}  // namespace

void CompositeController::StartForce(FingerLawState* s, const Vec3& tip, const Vec3& u,
                                     double f_des, double f, double stiffness) const {
  double depth = u.dot(s->x_cmd - tip);
  s->x_ref = tip;
  if (f_des > 0.0 && f > f_des) {
    if (stiffness > 0) {
      s->x_ref = s->x_cmd - u * depth;  // the command's tangential lead, on the tip's plane
      depth -= (f - f_des) / stiffness;
    } else {
      depth *= f_des / f;
    }
  }
  s->integral = std::clamp(depth, 0.0, config_.max_force_offset);
  s->f_des = f_des;
  s->v_ref = s->a_ref = Vec3::Zero();
  s->offset_dir = s->carry = Vec3::Zero();
  s->depth = 0.0;
}

void CompositeController::StartPosition(FingerLawState* s, const Vec3& tip) const {
  s->x_ref = s->x_cmd.isZero() ? tip : s->x_cmd;
  s->integral = 0.0;
  s->v_ref = s->a_ref = Vec3::Zero();
  s->offset_dir = s->carry = Vec3::Zero();
  s->depth = 0.0;
}

Vec3 CompositeController::ForceChannel(FingerLawState* s, const Vec3& u, double f_des, double f,
                                       double dt, double compliance, const Vec3& push,
                                       double direction_time) const {
  if (u.isZero()) return Vec3::Zero();
  const double e = f_des - f;
  const double bound = config_.max_force_offset;
  // feedforward: a contact pressed through a finger of compliance c needs its depth changed by
  // c Δf_des for a change Δf_des of the set-point; the integral then only removes the model's
  // error instead of integrating the whole step (Ki against the finger's stiffness: ~60 ms)
  const double step = s->f_des >= 0 ? f_des - s->f_des : 0.0;
  s->f_des = f_des;
  // the integral backs the tip off at most max_retract_speed
  double integration = config_.force_i * e * dt;
  if (config_.max_retract_speed > 0)
    integration = std::max(integration, -config_.max_retract_speed * dt);
  s->integral = std::clamp(s->integral + integration + compliance * step, -bound, bound);
  const Vec3 dir = push.isZero() ? u : push;
  const double depth = std::clamp(config_.force_p * e + s->integral, -bound, bound);
  if (direction_time > 0) {
    // the depth already pressed along last tick's direction stays there (carry), and moves
    // over to the new one with direction_time
    if (!s->offset_dir.isZero()) s->carry += (s->offset_dir - dir) * s->depth;
    s->carry *= std::max(0.0, 1.0 - dt / direction_time);
    s->offset_dir = dir;
    s->depth = depth;
    return dir * depth + s->carry;
  }
  return dir * depth;
}

void CompositeController::BoundLead(FingerLawState* s, const Vec3& tip) const {
  s->x_ref = tip + Bounded(s->x_ref - tip, config_.max_lead);
}

Vec3 CompositeController::Composite(FingerLawState* s, const Vec3& tip, const Vec3& dp_ff,
                                    const Vec3& dp_fb, const Vec3& u, double f_des, double f,
                                    double dt, double compliance, const Vec3& push,
                                    double direction_time) const {
  // the position error's correction acts in the contact tangent plane only: along u the force
  // channel is in charge, and an integrated normal correction would wind up against its PI
  Vec3 fb = dp_fb;
  if (config_.tangential_feedback && !u.isZero()) fb -= u * u.dot(fb);
  s->x_ref += dp_ff + fb;
  BoundLead(s, tip);
  s->x_cmd = s->x_ref + ForceChannel(s, u, f_des, f, dt, compliance, push,
                                     direction_time >= 0 ? direction_time : config_.direction_time);
  return s->x_cmd;
}

Vec3 CompositeController::Hybrid(FingerLawState* s, const Vec3& tip, const Vec3& goal,
                                 const Vec3& n, double f_des, double f, double dt) const {
  const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Vec3 step =
      Bounded(tangent * (config_.tangent_gain * dt * (goal - s->x_ref)), config_.slide_speed * dt);
  if (config_.slide_accel > 0 && dt > 0) {
    const Vec3 v_last = tangent * s->v_ref;
    const Vec3 v = v_last + Bounded(step / dt - v_last, config_.slide_accel * dt);
    s->a_ref = (v - v_last) / dt;
    s->v_ref = v;
    s->x_ref += v * dt;
  } else {
    s->v_ref = dt > 0 ? Vec3(step / dt) : Vec3::Zero();
    s->a_ref = Vec3::Zero();
    s->x_ref += step;
  }
  // the normal part of x_ref stays on the surface the tip is at; the force channel does depth
  s->x_ref -= n * n.dot(s->x_ref - tip);
  BoundLead(s, tip);
  s->x_cmd = s->x_ref + ForceChannel(s, n, f_des, f, dt);
  return s->x_cmd;
}

Vec3 CompositeController::Position(FingerLawState* s, const Vec3& goal, double dt) const {
  s->x_ref += Bounded(goal - s->x_ref, config_.max_speed * dt);
  s->x_cmd = s->x_ref;
  return s->x_cmd;
}

}  // namespace inhand
