// The URDF is the single source of truth: the controller's kinematic model (urdfdom) and the
// MuJoCo scene composed from the same URDF must put every fingertip in the same place.
#include <random>

#include "core/model/hand_model.h"
#include "core/sim/scene_builder.h"
#include "core/sim/world.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

TEST(UrdfMujocoAgreement, FingertipsAgreeFor100RandomConfigurations) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"));
  const HandModel model = HandModel::FromUrdfFile(s.hand.urdf);
  sim::World world(s);
  std::mt19937_64 rng(42);
  const JointVector lo = model.Lower(), hi = model.Upper();
  double worst = 0;
  for (int trial = 0; trial < 100; ++trial) {
    JointVector q;
    for (int k = 0; k < kNumJoints; ++k)
      q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
    world.SetState(q, world.Truth().object);
    for (Finger f : kAllFingers) {
      const int body = mj_name2id(world.model(), mjOBJ_BODY, sim::SceneNames::TipBody(f).c_str());
      ASSERT_GE(body, 0);
      const mjtNum* x = world.data()->xpos + 3 * body;
      const Vec3 mj(x[0], x[1], x[2]);
      const Vec3 ours = model.TipPosition(f, HandModel::Slice(q, f));
      worst = std::max(worst, (mj - ours).norm());
      ASSERT_LT((mj - ours).norm(), 1e-6) << "finger " << Letter(f) << " trial " << trial;
    }
  }
  RecordProperty("worst_error_m", std::to_string(worst));
}

TEST(UrdfMujocoAgreement, JointLimitsAgree) {
  const auto s = testing::LoadWith(testing::Source("scenarios/paper/hold_sphere.yaml"));
  const HandModel model = HandModel::FromUrdfFile(s.hand.urdf);
  sim::World world(s);
  for (int k = 0; k < kNumJoints; ++k) {
    const int j = mj_name2id(world.model(), mjOBJ_JOINT, model.JointName(k).c_str());
    ASSERT_GE(j, 0) << model.JointName(k);
    EXPECT_DOUBLE_EQ(world.model()->jnt_range[2 * j], model.Lower()[k]);
    EXPECT_DOUBLE_EQ(world.model()->jnt_range[2 * j + 1], model.Upper()[k]);
  }
}

}  // namespace
}  // namespace inhand
