#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/mujoco/proximity.h"
#include "marionette/mujoco/simulation.h"

namespace marionette {
namespace {

// A two-link "robot" whose links come close to each other, a wall welded to the world closer
// to the robot than the links are to each other, and a jaw geom without a proximity margin.
constexpr const char* kScene = R"(
<mujoco>
  <worldbody>
    <body name="wall" pos="0.5 0 0.5"><geom name="wall" type="box" size="0.01 0.5 0.5"/></body>
    <body name="robot" pos="0 0 0.5">
      <joint name="slide" type="slide" axis="1 0 0"/>
      <geom name="base" type="sphere" size="0.05" margin="0.15" gap="0.15" contype="2" conaffinity="1"/>
      <body name="mid" pos="0.1 0 0">
        <joint name="hinge" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="0.1" diaginertia="1e-4 1e-4 1e-4"/>
        <body name="link" pos="0.1 0 0">
          <joint name="roll" type="hinge" axis="1 0 0"/>
          <geom name="link" type="sphere" size="0.05" margin="0.15" gap="0.15" contype="4" conaffinity="3"/>
          <body name="jaw" pos="0.15 0.1 0">
            <joint name="jaw" type="slide" axis="0 1 0"/>
            <geom name="jaw" type="sphere" size="0.02" contype="2" conaffinity="1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

TEST(Proximity, SelfThenObstaclePairsKeepTheirOrderAndKind) {
  Simulation sim = Simulation::LoadString(kScene, std::filesystem::temp_directory_path());
  sim.Forward();
  const int root = sim.BodyId("robot"), wall = sim.BodyId("wall");
  std::vector<ProximityPair> pairs;
  CollectSelfProximity(sim.model(), sim.data(), root, 0.15, &pairs);
  ASSERT_EQ(pairs.size(), 1u);  // base - link: 0.1 m between the spheres
  EXPECT_NEAR(pairs[0].distance, 0.1, 1e-9);
  const std::size_t num_self = pairs.size();
  CollectObstacleProximity(sim.model(), sim.data(), root, 0.15, &pairs);
  EXPECT_EQ(pairs.size(), num_self);  // link - wall face: 0.24 m
  // 0.15 m towards the wall: link - wall 0.09 m, closer than the self pair; the jaw (no
  // proximity margin) goes into the wall.
  pairs.clear();
  sim.data()->qpos[sim.model()->jnt_qposadr[sim.JointId("slide")]] = 0.15;
  sim.Forward();
  CollectSelfProximity(sim.model(), sim.data(), root, 0.15, &pairs);
  ASSERT_EQ(pairs.size(), num_self);
  CollectObstacleProximity(sim.model(), sim.data(), root, 0.15, &pairs);
  ASSERT_EQ(pairs.size(), num_self + 1);  // the jaw does not count
  // The self pair stays first although the obstacle pair is closer: callers tell the kinds
  // apart by position.
  EXPECT_NE(pairs[0].body_b, wall);
  EXPECT_NEAR(pairs[0].distance, 0.1, 1e-9);
  EXPECT_EQ(pairs[1].body_a, sim.BodyId("link"));
  EXPECT_EQ(pairs[1].body_b, wall);
  EXPECT_NEAR(pairs[1].distance, 0.09, 1e-9);
  EXPECT_GT(pairs[1].n_ab.x(), 0.99);  // from the robot link towards the wall
}

}  // namespace
}  // namespace marionette
