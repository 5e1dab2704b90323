// Every shipped scene compiles; the E4 simple crane compiles to the model of its paper.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "engine/compile/compiler.h"
#include "planner/output/summary.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";

std::vector<std::string> ShippedScenes() {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScene, CompilesWithoutErrors) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(kScenes + "/" + GetParam(), {}, diag);
  ASSERT_TRUE(m) << diag.Format();
  EXPECT_FALSE(diag.HasErrors());
  EXPECT_FALSE(m->plan.empty()) << "a shipped scene has a plan";
  EXPECT_FALSE(m->name.empty());
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::ValuesIn(ShippedScenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(0, info.param.size() - 5);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(Scenes, TheDefaultDemoAndTheE4CraneShip) {
  const std::vector<std::string> scenes = ShippedScenes();
  EXPECT_NE(std::find(scenes.begin(), scenes.end(), "e4_simple_crane.yaml"), scenes.end());
  EXPECT_NE(std::find(scenes.begin(), scenes.end(), "sheer_leg_platform.yaml"), scenes.end());
}

class E4Scene : public ::testing::Test {
 protected:
  void SetUp() override {
    Diagnostics diag;
    std::optional<SceneModel> m = CompileScene(kScenes + "/e4_simple_crane.yaml", {}, diag);
    ASSERT_TRUE(m) << diag.Format();
    model_ = *m;
  }
  const Body& B(const std::string& name) {
    const int i = model_.FindBody(name);
    EXPECT_GE(i, 0) << name;
    return model_.bodies.at(std::max(i, 0));
  }
  SceneModel model_;
};

TEST_F(E4Scene, SummaryCounts) {
  const SceneCounts c = CountScene(model_);
  EXPECT_EQ(c.cranes, 1);
  EXPECT_EQ(c.bodies, 5);
  EXPECT_EQ(c.crane_parts, 3);
  EXPECT_EQ(c.hooks, 1);
  EXPECT_EQ(c.loads, 1);
  EXPECT_EQ(c.primary_couplings, 5);
  EXPECT_EQ(c.extra_couplings, 0);
  // Column fixed (6), house fixed but slew (5 + 1), jib fixed but luff (5 + 1),
  // hook free (6), payload pinned (3 fixed, 3 free).
  EXPECT_EQ(c.dof_fixed, 19);
  EXPECT_EQ(c.dof_actuated, 2);
  EXPECT_EQ(c.dof_free, 9);
  EXPECT_EQ(c.NetFreeDof(), 9);
  EXPECT_EQ(c.ropes, 1);
  EXPECT_EQ(c.actuators, 3);
  EXPECT_EQ(c.controllers, 3);
  EXPECT_EQ(c.plan_steps, 1);
}

TEST_F(E4Scene, AnnexAData) {
  EXPECT_DOUBLE_EQ(B("crane.column").mass, 50e3);
  EXPECT_DOUBLE_EQ(B("crane.column").cog_B.z(), 5.0);
  EXPECT_DOUBLE_EQ(B("crane.house").mass, 150e3);
  EXPECT_DOUBLE_EQ(B("crane.house").cog_B.z(), 10.0);
  EXPECT_DOUBLE_EQ(B("crane.jib").mass, 75e3);
  EXPECT_DOUBLE_EQ(B("crane.jib").cog_B.x(), 10.0);
  EXPECT_DOUBLE_EQ(B("crane.jib").vertices[0].p_B.x(), 20.0);
  EXPECT_DOUBLE_EQ(B("crane.main_hook").mass, 5e3);
  EXPECT_DOUBLE_EQ(B("payload").mass, 160e3);
  EXPECT_DOUBLE_EQ(B("crane.jib").sheaves.at(0).diameter, 0.5);
  EXPECT_NEAR(model_.vessel.heel, 5.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(model_.vessel.trim, 5.0 * kPi / 180.0, 1e-15);
  // The names that statics results are keyed by.
  EXPECT_GE(model_.FindRope("crane.hoist"), 0);
  EXPECT_GE(model_.FindController("crane.slew"), 0);
  EXPECT_GE(model_.FindController("crane.luff"), 0);
  const Controller& luff = model_.controllers[model_.FindController("crane.luff")];
  EXPECT_EQ(luff.kind, Controller::Kind::kLuffAngle);
  ASSERT_EQ(model_.plan.size(), 1u);
  EXPECT_EQ(model_.plan[0].set.size(), 3u);
}

TEST_F(E4Scene, InertiaFromShapeIsMovedToTheCog) {
  // Column: solid cylinder r 1.5 m, 10 m long about z, COG at its centre.
  const Eigen::Matrix3d I = B("crane.column").inertia_B;
  const double m = 50e3;
  EXPECT_NEAR(I(2, 2), 0.5 * m * 1.5 * 1.5, 1e-6);
  EXPECT_NEAR(I(0, 0), m / 12.0 * (3.0 * 1.5 * 1.5 + 100.0), 1e-6);
  // Hook box 1 x 1 x 1.5 m, COG at the origin = shape centre.
  const Eigen::Matrix3d H = B("crane.main_hook").inertia_B;
  EXPECT_NEAR(H(2, 2), 5e3 / 12.0 * 2.0, 1e-9);
}

}  // namespace
}  // namespace liftplan
