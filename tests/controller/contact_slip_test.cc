// ContactSlip (core/control/contact_slip.h): a contact's slide against the rigid motion the
// other grip contacts fit
#include "core/control/contact_slip.h"

#include <gtest/gtest.h>

namespace inhand {
namespace {

// four contacts around a 2.5 cm object centred at o (the Fig. 8 grasp's layout: the thumb
// below, three fingers above), normals into the object; the object turns by `angle` about x
// and moves by `shift`, each fingertip's material point with it
SlipContacts Grasp(double angle, const Vec3& shift) {
  const Vec3 o(0.085, 0.0, 0.055);
  const Vec3 offsets[kNumFingers] = {Vec3(0.010, 0.0, -0.023), Vec3(-0.004, 0.015, 0.019),
                                     Vec3(-0.008, 0.0, 0.024), Vec3(-0.004, -0.015, 0.019)};
  const Eigen::AngleAxisd turn(angle, Vec3::UnitX());
  SlipContacts c;
  for (int i = 0; i < kNumFingers; ++i) {
    c.use[i] = true;
    c.before[i] = o + offsets[i];
    c.after[i] = o + shift + turn * offsets[i];
    c.normal[i] = -offsets[i].normalized();
  }
  return c;
}

TEST(ContactSlip, ContactsMovingWithTheObjectDoNotSlide) {
  const SlipEstimate s = ContactSlip(Grasp(0.0004, Vec3(1e-5, -2e-5, 3e-5)));  // one 2 ms tick
  for (int i = 1; i < kNumFingers; ++i) {
    ASSERT_TRUE(s.valid[i]) << i;
    EXPECT_LT(s.slide[i].norm(), 1e-9) << i;  // small-motion model: second order only
  }
}

TEST(ContactSlip, ASlidingFingerShowsItsWholeSlideTheOthersNone) {
  SlipContacts c = Grasp(0.0004, Vec3::Zero());
  const int F = Index(Finger::kFore), M = Index(Finger::kMiddle);
  // F slides 4 µm along x (tangential) and presses 3 µm deeper (normal: no slide)
  c.after[F] += Vec3(4e-6, 0, 0) + 3e-6 * c.normal[F];
  const SlipEstimate s = ContactSlip(c);
  ASSERT_TRUE(s.valid[F]);
  EXPECT_NEAR(s.slide[F].dot(Vec3::UnitX()), 4e-6 * (1 - std::pow(c.normal[F].x(), 2)), 2e-8);
  EXPECT_NEAR(s.slide[F].dot(c.normal[F]), 0.0, 1e-12);
  // the others' fit without the middle finger holds the slider: its hypothesis loses
  ASSERT_TRUE(s.valid[M]);
  EXPECT_EQ(s.slide[M].norm(), 0.0);
}

TEST(ContactSlip, NoEstimateWithoutFourContactsOrFromOthersOnALine) {
  SlipContacts c = Grasp(0.0004, Vec3::Zero());
  c.use[Index(Finger::kRing)] = false;
  for (bool v : ContactSlip(c).valid) EXPECT_FALSE(v);
  // the thumb's prediction from three fingers on the line y (x, z equal): open about it
  c = Grasp(0.0004, Vec3::Zero());
  for (int i = 1; i < kNumFingers; ++i) c.before[i].x() = c.before[1].x();
  for (int i = 1; i < kNumFingers; ++i) c.before[i].z() = c.before[1].z();
  const SlipEstimate s = ContactSlip(c);
  EXPECT_FALSE(s.valid[Index(Finger::kThumb)]);
}

}  // namespace
}  // namespace inhand
