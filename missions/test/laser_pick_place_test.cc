// Mission laser-pick-place end to end with the shipped SpotNet in the loop and the complete tree
// (data/trees/laser/pick_place.xml): the block is grasped on request, carried and released in
// the container; checked from the simulator by the mission and re-checked here.
#include <gtest/gtest.h>

#include <string>

#include "laser_mission_checks.h"

namespace marionette {
namespace {

// Seed 6012 (issue 34): on the way to the block the robot's right arm passes through the beam,
// the spot lands on the gripper and the tracker loses it; the robot holds. The person used to go
// on aiming at the block for ever; now they notice the dot is not where they aim and step aside.
TEST(LaserPickPlace, GraspsTheBlockOnRequestAndReleasesItInsideTheContainer) {
  const nlohmann::json s = testing::RunMission("laser-pick-place", 6012);
  ASSERT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_GE(s["person_steps_aside"].get<int>(), 1);
  EXPECT_GE(s["spot_lost_events"].get<int>(), 1);
  EXPECT_GT(s["max_block_lift_m"].get<double>(), 0.03);
  EXPECT_TRUE(s["block_inside_container"].get<bool>());
  EXPECT_TRUE(s["block_resting"].get<bool>());
  // Every capability of the Tracking subtree and both gripper subtrees took part.
  for (const char* node : {"BaseYawTracking", "BasePlanarTracking", "SquatTracking", "RightArmTracking", "ArmForward",
                           "CloseGripper", "ArmBackward", "OpenGripper"})
    EXPECT_GT(s["action_active_s"].value(node, 0.0), 0.0) << node;
  // The robot held while the laser was off (the person walking over to the container).
  EXPECT_LT(s["lost_spot_max_tip_speed_m_s"].get<double>(), 0.01);
  testing::ExpectLaserSummary(s);
}

// Seed 7023 (issue 34): over the container the gripper hides the dot from the head camera; the
// tracker loses it and the robot holds 5 cm short. The person now nudges the dot aside and back
// when the robot stands still short of the goal. (It also found PointingOperator::FollowPath
// starting from a stale point.)
TEST(LaserPickPlace, PersonNudgesTheDotWhenTheGripperHidesItFromTheCamera) {
  const nlohmann::json s = testing::RunMission("laser-pick-place", 7023);
  ASSERT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_GE(s["person_nudges"].get<int>(), 1);
}

}  // namespace
}  // namespace marionette
