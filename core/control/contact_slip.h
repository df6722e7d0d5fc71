// ContactSlip: which grip contact slides on the object, from the joint angles and the tactile
// contact points only (`controller.slip.relative`, LocalControllerConfig::slip_relative).
//
// Slip is the relative velocity of the two material points at a contact: the object's and the
// fingertip's. The contact point's own motion over the fingertip is no slip measure: a tip
// rolling on a sphere moves its contact over the pad without sliding (R r_f / (R + r_f) x the
// relative rotation, ~1-2 mm/s in the Fig. 8 task), and on a flat face or along an edge a
// sliding pad's contact stays where it is on the pad (only the object side moves). What the hand
// knows each tick is where the fingertip's material point at last tick's contact went (its
// link frame from the joint angles); where the object's went is the object's motion there.
//
// The object's motion between two ticks is what the sticking contacts say: under rolling
// without slip the fingertip's and the object's material points at a contact move together
// (the pose estimator's rolling model), so the displacements d_j of the fingertips' material
// points fit one rigid motion, d_j = v + ω x (p_j - c) (small motion, c the contacts' mean).
// A sliding contact breaks the fit; fitted on all contacts, the least squares spreads its slide
// over the others (measured on the rounded box: the sliding F 0.5 mm/s, R 0.44). So each
// contact i is compared with the motion the OTHER contacts fit (leave one out; three or more
// others, not on one line):
//     s_i = (I - n_i n_iᵀ) (d_i - v_{-i} - ω_{-i} x (p_i - c))
// the tangential gap between where contact i's fingertip point went and where the object's
// point there went. A contact whose prediction is too sensitive to the others' errors gets no
// estimate: with e_j the others' errors, the gap errs by a_i M⁻¹ Σ a_jᵀ e_j (M the others'
// normal matrix, a_i = [I, -[p_i - c]x]), amplified by sqrt(1 + λmax(a_i M⁻¹ a_iᵀ)); above 5
// (the Fig. 8 thumb below three fingers nearly on one line: 10-14; the fingers 1.3-2.3) it is
// left out. If only i slides, s_i is its whole slide and the others fit one rigid motion
// exactly; a contact that sticks while another slides sees part of that one's slide through
// its fit, and the others it was left out from do not fit (the slider is among them). So the
// hypotheses "only i slides" are ranked by the others' misfit E_i (their residual sum of
// squares), and s_i is kept only where E_i <= 4 min_j E_j + (0.1 µm)²: where two hypotheses
// explain the grasp alike (a grasp symmetric about the plane of two contacts cannot tell
// which of the other two slid along it) both keep theirs. The caller thresholds the speed
// |s_i| / dt. Fewer than four contacts: no estimate (three points fit any rigid motion of
// two others plus one: nothing is left to compare). The whole grasp sliding together (the
// object falling through it) is one rigid motion and shows nowhere: the position feedback and
// the load take-up see that.
//
// inputs: by finger, whether it is a grip contact with a sample, last tick's contact point
// (palm frame), where its fingertip material point is now, the sensed normal. outputs: s_i
// (palm frame, [m] over the tick) and whether it was estimated.
#pragma once

#include <array>

#include "core/common/types.h"

namespace inhand {

struct SlipContacts {
  std::array<bool, kNumFingers> use{};     // a grip contact with last tick's point
  std::array<Vec3, kNumFingers> before{};  // last tick's contact point, palm frame [m]
  std::array<Vec3, kNumFingers> after{};   // where that fingertip material point is now [m]
  std::array<Vec3, kNumFingers> normal{};  // sensed contact normal (unit; zero: unknown)
};

struct SlipEstimate {
  std::array<bool, kNumFingers> valid{};
  std::array<Vec3, kNumFingers> slide{};  // s_i over the tick [m]
};

SlipEstimate ContactSlip(const SlipContacts& contacts);

}  // namespace inhand
