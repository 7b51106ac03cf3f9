// CollisionScene on the assistive arm: the home posture is free, reaching into the table or the
// user is not (and says which), the arm folded onto itself is a self-collision, occupied cells
// block, and the fast configuration answers exactly as plain FCL on random configurations.
#include "marionette/planning/collision_scene.h"
#include "marionette/planning/shape_distance.h"

#include <random>

#include <gtest/gtest.h>

#include "assistive_scene.h"

namespace marionette::planning {
namespace {

using testing::AssistiveScene;

Eigen::VectorXd WithArm(const AssistiveScene& s, std::initializer_list<double> arm) {
  Eigen::VectorXd q = s.Home();
  int k = 0;
  for (double v : arm) q[s.arm_q[k++]] = v;
  return q;
}

TEST(CollisionScene, HomeIsFreeTableAndUserAreNot) {
  AssistiveScene s;
  ASSERT_FALSE(s.capsules.empty());
  const CollisionScene scene(s.model, s.capsules, s.Params());
  EXPECT_TRUE(scene.IsValid(s.Home())) << scene.Explain(s.Home());
  EXPECT_EQ(scene.Explain(s.Home()), "");
  EXPECT_GT(scene.enabled_self_pairs(), 0);
  // Turned along the table (+x) and pitched 109 degrees down, elbow straight: through the table.
  const Eigen::VectorXd into_table = WithArm(s, {1.5708, 1.9, 0.0, 0.0, 0.0, 0.0});
  EXPECT_FALSE(scene.IsValid(into_table));
  EXPECT_NE(scene.Explain(into_table).find("restricted box 'table'"), std::string::npos) << scene.Explain(into_table);
  // Stretched out towards the user's chest.
  const Eigen::VectorXd at_user = WithArm(s, {0.4, 1.35, 0.0, 0.0, 0.0, 0.0});
  EXPECT_FALSE(scene.IsValid(at_user));
  EXPECT_NE(scene.Explain(at_user).find("'user'"), std::string::npos) << scene.Explain(at_user);
  Eigen::VectorXd beyond = s.Home();
  beyond[s.arm_q[2]] = 3.0;  // elbow range is +-2.6
  EXPECT_FALSE(scene.IsValid(beyond));
  EXPECT_NE(scene.Explain(beyond).find("elbow"), std::string::npos);
}

TEST(CollisionScene, FoldedArmIsASelfCollision) {
  AssistiveScene s;
  CollisionSceneParams p = s.Params();
  p.boxes.clear();  // only the arm itself
  const CollisionScene scene(s.model, s.capsules, p);
  EXPECT_TRUE(scene.IsValid(Eigen::VectorXd::Zero(s.model.num_q())));
  // Elbow fully bent and the wrist folded back: the gripper comes down onto the upper arm.
  const Eigen::VectorXd folded = WithArm(s, {0.0, 0.0, 2.6, 0.0, 2.2, 0.0});
  EXPECT_FALSE(scene.IsValid(folded));
  EXPECT_NE(scene.Explain(folded).find("self-collision"), std::string::npos) << scene.Explain(folded);
}

TEST(CollisionScene, OccupiedCellsBlockAndFastAgreesWithPlainFcl) {
  AssistiveScene s;
  OccupancyMap map;
  // The table top as the camera sees it (inside the table box), and a 10 cm block on the table
  // 0.35 m in front of the arm (outside every box).
  // Cell centres are odd multiples of 1 cm.
  for (int i = -30; i < 30; ++i)
    for (int j = -20; j < 20; ++j) map.MarkOccupied({0.01 + 0.02 * i, 0.01 + 0.02 * j, 0.75});
  for (int i = -3; i < 3; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) map.MarkOccupied({0.01 + 0.02 * i, 0.01 + 0.02 * j, 0.77 + 0.02 * k});
  CollisionScene fast(s.model, s.capsules, s.Params(true), &map), plain(s.model, s.capsules, s.Params(false), &map);
  EXPECT_GT(plain.octree_cells(), 2000);
  EXPECT_LT(fast.octree_cells(), 200) << "cells inside the table box are dropped";
  EXPECT_GT(fast.octree_cells(), 0);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd lower = s.model.LowerLimits(), upper = s.model.UpperLimits();
  int disagreements = 0, valid = 0, in_cells = 0;
  for (int n = 0; n < 3000; ++n) {
    Eigen::VectorXd q = s.Home();
    for (int j : s.arm_q) q[j] = std::uniform_real_distribution<double>(lower[j], upper[j])(rng);
    const bool a = fast.IsValid(q), b = plain.IsValid(q);
    disagreements += a != b;
    valid += a;
    in_cells += !a && plain.Explain(q).find("occupied cell") != std::string::npos;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(valid, 100);
  EXPECT_GT(in_cells, 0);
  // Moving the map: the scene refreshes once per revision.
  EXPECT_FALSE(fast.Refresh());
  map.MarkOccupied({0.3, 0.3, 1.2});
  EXPECT_TRUE(fast.Refresh());
}

TEST(CollisionScene, BadInputIsRefused) {
  AssistiveScene s;
  std::vector<BodyCapsule> capsules = s.capsules;
  capsules[0].link = 999;
  EXPECT_THROW(CollisionScene(s.model, capsules, s.Params()), std::invalid_argument);
  CollisionSceneParams p = s.Params();
  p.boxes[0].half_size.x() = 0;
  try {
    CollisionScene(s.model, s.capsules, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'table'"), std::string::npos) << e.what();
  }
  p = s.Params();
  p.reference_configurations = {Eigen::VectorXd::Zero(2)};
  EXPECT_THROW(CollisionScene(s.model, s.capsules, p), std::invalid_argument);
}

}  // namespace
}  // namespace marionette::planning

namespace marionette::planning {
namespace {

TEST(ShapeDistance, MatchesClosedForms) {
  const ShapeDistance d({{Shape::Type::kSphere, {0.1, 0, 0}}, {Shape::Type::kCapsule, {0.05, 0.2, 0}}},
                        {{Shape::Type::kBox, {0.5, 0.5, 0.1}}});
  Eigen::Isometry3d sphere = Eigen::Isometry3d::Identity(), capsule = Eigen::Isometry3d::Identity(),
                    box = Eigen::Isometry3d::Identity();
  sphere.translation() = Eigen::Vector3d(0, 0, 0.5);    // 0.5 - 0.1 (box top) - 0.1 = 0.3
  capsule.translation() = Eigen::Vector3d(2, 0, 0.0);  // beside the box: 2 - 0.5 - 0.05 = 1.45
  EXPECT_NEAR(d.Min({sphere, capsule}, {box}), 0.3, 1e-4);  // FCL's GJK tolerance
  capsule.translation() = Eigen::Vector3d(0.3, 0, 0.4);  // along z: bottom at 0.4 - 0.2 - 0.05 = 0.15 above the box top 0.1
  EXPECT_NEAR(d.Min({sphere, capsule}, {box}), 0.05, 1e-4);
  EXPECT_THROW(ShapeDistance({{Shape::Type::kBox, {0.1, 0, 0.1}}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace marionette::planning
