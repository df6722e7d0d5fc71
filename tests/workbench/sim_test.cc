// The simulated world: every object shape is a free body under gravity once the human lets go,
// and the sensors the controller sees have the scenario's noise and rates.
#include <cmath>
#include <string>

#include "core/sim/scene_builder.h"
#include "core/sim/world.h"
#include "core/trace/trace_table.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

class ShapeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShapeTest, IsAFreeBodyThatFallsOnceReleased) {
  // far from the fingers, so only gravity acts on it
  auto s = testing::LoadWith(testing::Data("free_object.yaml"),
                             {"object.shape=" + GetParam(), "object.human.holds=false"});
  sim::World world(s);
  const double z0 = world.Truth().object.translation().z();
  world.Step(100);  // 0.1 s
  const double fall = z0 - world.Truth().object.translation().z();
  EXPECT_NEAR(fall, 0.5 * 9.81 * 0.1 * 0.1, 2e-3) << GetParam();
  EXPECT_EQ(world.Truth().pads[0].contacts, 0);
}

TEST_P(ShapeTest, StaysPutWhileTheHumanHoldsIt) {
  auto s = testing::LoadWith(testing::Data("free_object.yaml"), {"object.shape=" + GetParam()});
  sim::World world(s);
  const Vec3 p0 = world.Truth().object.translation();
  world.Step(300);
  EXPECT_LT((world.Truth().object.translation() - p0).norm(), 1e-3);
  world.ReleaseObject();
  world.Step(100);
  EXPECT_GT((world.Truth().object.translation() - p0).norm(), 0.03);
}

INSTANTIATE_TEST_SUITE_P(Objects, ShapeTest,
                         ::testing::Values("sphere", "cylinder", "ellipsoid", "capsule", "box"));

TEST(Sensing, VisionHasTheScenarioSigmaAndRateAndIsHeldBetweenImages) {
  auto s = testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"),
                             {"noise.vision.position_sigma=0.005", "noise.vision.rate=50"});
  sim::World world(s);  // held by the human: the true pose does not move
  const Vec3 truth = world.Truth().object.translation();
  Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
  int images = 0;
  double last_stamp = -1;
  for (int tick = 0; tick < 5000; ++tick) {  // 10 s at 500 Hz
    const SensorFrame f = world.Sense(world.Truth());
    ASSERT_TRUE(f.object.valid);
    if (f.object.stamp != last_stamp) {
      const Vec3 e = f.object.pose.translation() - truth;
      sum += e;
      sq += e.cwiseProduct(e);
      ++images;
      last_stamp = f.object.stamp;
    }
    world.Step(2);
  }
  EXPECT_NEAR(images, 500, 2);  // 50 Hz for 10 s
  const Vec3 sigma = (sq / images - (sum / images).cwiseProduct(sum / images)).cwiseSqrt();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sigma[k], 0.005, 0.0006) << "axis " << k;
}

TEST(Sensing, NoiseFreeTactileMatchesGroundTruthAndReportsNoDirection) {
  const auto s =
      testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"), {"duration=2"});
  const std::string dir = testing::FreshDir("run");
  ASSERT_TRUE(testing::RunQuiet(s, dir).ok);
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  size_t touching = 0;
  for (Finger f : kAllFingers) {
    const std::string p = std::string("finger/") + Letter(f) + "/";
    for (size_t i = 0; i < t.rows(); ++i) {
      const double sensed = t.Column(p + "force")[i], truth = t.Column(p + "force_true")[i];
      if (t.Column(p + "contact")[i] > 0.5) {
        ++touching;
        EXPECT_DOUBLE_EQ(sensed, truth);
        EXPECT_DOUBLE_EQ(t.Column(p + "point/x")[i], t.Column(p + "point_true/x")[i]);
      } else {
        EXPECT_EQ(sensed, 0.0);
        EXPECT_LE(truth, s.hand.tactile_threshold);
      }
    }
  }
  EXPECT_GT(touching, 1000u);
}

// the contact constants of the scene come from the scenario (scenarios/common/hand.yaml): the
// links' and the pads' friction, the contact softness, the human's weld, MuJoCo's buffers
TEST(Scene, ContactConstantsComeFromTheScenario) {
  const auto s = testing::LoadWith(
      testing::Source("scenarios/paper/hold_sphere.yaml"),
      {"hand.link_friction=0.4", "hand.friction=0.7", "hand.link_timeconst=0.005",
       "hand.pad_torsional=0.002", "object.friction=[0.5, 0, 0.0001]", "object.timeconst=0.003",
       "object.human.weld_timeconst=0.03", "physics.njmax=700"});
  const sim::World world(s);
  const mjModel* m = world.model();
  int links = 0, pads = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string name = m->names + m->name_geomadr[g];
    if (m->geom_bodyid[g] == 0 || name == sim::SceneNames::kObjectGeom) continue;  // floor, object
    const bool pad = name.size() > 4 && name.compare(name.size() - 4, 4, "_pad") == 0;
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * g], pad ? 0.7 : 0.4) << name;
    // the pads' torsional coefficient scales with their contact's sliding µ (a contact patch):
    // the larger of the pad's 0.7 and the object's 0.5
    if (pad) {
      EXPECT_DOUBLE_EQ(m->geom_friction[3 * g + 1], 0.002 * 0.7) << name;
    } else {
      EXPECT_DOUBLE_EQ(m->geom_solref[mjNREF * g], 0.005) << name;
    }
    ++(pad ? pads : links);
  }
  EXPECT_EQ(pads, kNumFingers);
  EXPECT_GT(links, kNumFingers);
  const int object = mj_name2id(m, mjOBJ_GEOM, sim::SceneNames::kObjectGeom);
  EXPECT_DOUBLE_EQ(m->geom_solref[mjNREF * object], 0.003);
  EXPECT_DOUBLE_EQ(m->eq_solref[0], 0.03);
  EXPECT_EQ(m->njmax, 700);
}

// a pad's contact with the object twists against the pad's torsional friction at the contact's
// sliding µ (MuJoCo takes the larger of the two geoms' µ: here the object's 1.2 over the pad's
// 1.0); the rigid object's own torsion is 0 and MuJoCo takes the larger of the two; an object
// given more overrides it
TEST(Scene, PadContactTorsionIsThePadsUnlessTheObjectHasMore) {
  const std::string file = testing::Source("scenarios/paper/hold_sphere.yaml");
  // the sphere's surface 1 mm inside the thumb's pad (12 mm), the pad's centre level with it
  const sim::World open(testing::LoadWith(file, {}));
  const int tip =
      mj_name2id(open.model(), mjOBJ_GEOM, sim::SceneNames::TipPad(Finger::kThumb).c_str());
  ASSERT_GE(tip, 0);
  const Vec3 pad(open.data()->geom_xpos[3 * tip], open.data()->geom_xpos[3 * tip + 1],
                 open.data()->geom_xpos[3 * tip + 2]);
  const Vec3 centre = pad + Vec3(0, 0, 0.012 + 0.025 - 0.001);
  const std::string at = "object.position=[" + std::to_string(centre.x()) + "," +
                         std::to_string(centre.y()) + "," + std::to_string(centre.z()) + "]";
  for (const auto& [object_torsion, expected] :
       {std::pair{0.0, 0.0012 * 1.2}, std::pair{0.003, 0.003}}) {
    sim::World world(testing::LoadWith(
        file, {at, "hand.pad_torsional=0.0012",
               "object.friction=[1.2, " + std::to_string(object_torsion) + ", 0.0001]"}));
    world.Step(1);
    const mjData* d = world.data();
    int found = 0;
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].geom1 != tip && d->contact[c].geom2 != tip) continue;
      ++found;
      EXPECT_EQ(d->contact[c].dim, 4);
      EXPECT_DOUBLE_EQ(d->contact[c].friction[0], 1.2);
      EXPECT_DOUBLE_EQ(d->contact[c].friction[2], expected) << "object " << object_torsion;
    }
    EXPECT_EQ(found, 1) << "object " << object_torsion;
  }
}

}  // namespace
}  // namespace inhand
