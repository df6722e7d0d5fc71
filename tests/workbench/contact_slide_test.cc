// What MuJoCo's contact does with a lightly pressed fingertip that slides (issue 10 item 2, the
// explorers' contact/no-contact limit cycle), with no controller in the loop: a 12 mm tip sphere
// on three slide joints, held by position servos of a gait finger's order (800 N/m, 20 N s/m,
// 0.2 kg: kp 2 N m/rad, damping 0.05 N m s/rad and armature 0.0005 kg m^2 at a ~5 cm lever),
// commanded 0.1 N / kp inside a fixed 2.5 cm sphere and moved around it at a set speed. The
// physics options and the pads' and object's contact constants are the gait scenario's.
//
// MuJoCo's contact model is convex: it drops strict complementarity, and "the only way to
// initiate slip is to generate some motion in the normal direction" (MuJoCo 2.2.2
// doc/computation.rst, soft contact model). At 0.1 N the servo presses the tip ~0.1 mm into
// its command, and that normal motion lifts the sliding tip off the surface: the contact then
// alternates between one-tick impacts and gaps of 10-50 um, as the gait's explorers do. Without
// friction the same servo keeps the contact at the set force. In the gait the explorer must slip
// 4 steps x 10 deg x 25 mm = 17 mm on the object per exploration (~0.37 s): ~47 mm/s.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/sim/world.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

struct Slide {
  double contact = 0.0;  // share of the sliding samples with a normal force > 1 mN
  double rms = 0.0;      // RMS of the normal force about the 0.1 N it is pressed with [N]
};

// the tip slides `speed` [m/s] along a great circle of the sphere for 0.5 s after a 0.5 s rest
Slide SlideOnSphere(const scenario::Scenario& s, double mu, double speed) {
  constexpr double kR = 0.025, kTip = 0.012, kKp = 800, kDamping = 20, kMass = 0.2, kForce = 0.1;
  const auto v = [](double x, double y, double z) {
    std::ostringstream o;
    o << x << " " << y << " " << z;
    return o.str();
  };
  const int condim = mu > 0 ? s.hand.pad_condim : 1;
  std::ostringstream x;
  x << "<mujoco><option timestep='" << s.physics.timestep << "' integrator='"
    << s.physics.integrator << "' cone='" << s.physics.cone << "' impratio='" << s.physics.impratio
    << "' noslip_iterations='" << s.physics.noslip_iterations << "' iterations='"
    << s.physics.iterations << "' gravity='0 0 0'/><worldbody>"
    << "<geom type='sphere' size='" << kR << "' condim='" << condim << "' friction='"
    << v(mu, 0, 0.0001) << "' solref='" << s.object.timeconst << " 1'/>"
    << "<body name='tip'>";
  const char* const axes[3][2] = {{"x", "1 0 0"}, {"y", "0 1 0"}, {"z", "0 0 1"}};
  for (const auto& a : axes)
    x << "<joint name='" << a[0] << "' type='slide' axis='" << a[1] << "' damping='" << kDamping
      << "'/>";
  x << "<geom type='sphere' size='" << kTip << "' mass='" << kMass << "' condim='" << condim
    << "' friction='" << v(mu, s.hand.pad_torsional * mu, 0.0001) << "' solref='"
    << s.hand.pad_timeconst << " 1' solimp='"
    << v(s.hand.pad_solimp.x(), s.hand.pad_solimp.y(), s.hand.pad_solimp.z()) << "'/>"
    << "</body></worldbody><actuator>";
  for (const auto& a : axes) x << "<position joint='" << a[0] << "' kp='" << kKp << "'/>";
  x << "</actuator></mujoco>";
  const sim::ModelPtr m = sim::CompileXml(x.str(), "slide.xml");
  mjData* d = mj_makeData(m.get());
  const double path = kR + kTip, depth = kForce / kKp;
  d->qpos[2] = path;
  double angle = 0.0, se = 0.0;
  int n = 0, touch = 0;
  const int ticks = static_cast<int>(std::lround(1.0 / s.physics.timestep));
  for (int k = 0; k < ticks; ++k) {
    const double t = k * s.physics.timestep;
    if (t >= 0.5) angle += speed / path * s.physics.timestep;
    d->ctrl[0] = (path - depth) * std::sin(angle);
    d->ctrl[2] = (path - depth) * std::cos(angle);
    mj_step(m.get(), d);
    if (t < 0.6) continue;  // at rest, then the start of the slide
    double normal = 0.0;
    for (int c = 0; c < d->ncon; ++c) {
      mjtNum f[6];
      mj_contactForce(m.get(), d, c, f);
      normal += f[0];
    }
    ++n;
    touch += normal > 1e-3;
    se += (normal - kForce) * (normal - kForce);
  }
  mj_deleteData(d);
  return {static_cast<double>(touch) / n, std::sqrt(se / n)};
}

TEST(ContactSlide, FrictionLiftsALightlyPressedSlidingTipOffTheSurface) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/gait_sphere.yaml"), {});
  ASSERT_GT(s.hand.friction, 0.5);
  // without friction the servo slides the tip on the surface at its 0.1 N
  const Slide frictionless = SlideOnSphere(s, 0.0, 0.03);
  EXPECT_GE(frictionless.contact, 0.99);
  EXPECT_LE(frictionless.rms, 0.01);
  // with the scenario's friction the same slide loses the contact most of the time (measured
  // 0.73 at 1 mm/s, 0.18 at 10, 0.07 at 30, 0 at 80 mm/s): the gait's explorers cannot keep
  // 95 % of their contact while they slip at tens of mm/s, whatever their force law does
  const Slide slow = SlideOnSphere(s, s.hand.friction, 0.001);
  const Slide fast = SlideOnSphere(s, s.hand.friction, 0.03);
  EXPECT_LT(fast.contact, 0.5) << "MuJoCo's sliding contact no longer separates: re-measure "
                                  "the explorers' contact (issue 10 item 2)";
  EXPECT_GT(fast.rms, 0.1);
  EXPECT_GT(slow.contact, fast.contact);
}

}  // namespace
}  // namespace inhand
