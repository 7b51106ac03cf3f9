// Action requests of the laser-guided action modules: port text parsing and validation.
#include <gtest/gtest.h>

#include <cmath>

#include "marionette/core/locomanip/action_request.h"

namespace marionette::locomanip {
namespace {

TEST(ActionRequest, ModesParseAsWrittenInTheTreesAndNothingElse) {
  EXPECT_EQ(ParseCommandMode("Track"), CommandMode::kTrack);
  EXPECT_EQ(ParseCommandMode("Reach"), CommandMode::kReach);
  EXPECT_FALSE(ParseCommandMode("track"));
  EXPECT_EQ(ParseAxisMode("Set"), AxisMode::kSet);
  EXPECT_EQ(ParseAxisMode("Keep"), AxisMode::kKeep);
  EXPECT_EQ(ParseAxisMode("None"), AxisMode::kNone);
  EXPECT_FALSE(ParseAxisMode(""));
  EXPECT_STREQ(ToString(AxisMode::kKeep), "Keep");
  EXPECT_STREQ(ToString(Capability::kBaseYaw), "BaseYaw");
}

TEST(ActionRequest, OrientationFromEulerOrQuaternion) {
  const auto yaw = ParseOrientation("0; 0; 1.5707963267948966");
  ASSERT_TRUE(yaw);
  EXPECT_NEAR((*yaw * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  const auto q = ParseOrientation("2,0,0,0");  // normalised
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->w(), 1.0, 1e-12);
  // Roll then pitch then yaw about fixed axes.
  const auto rpy = ParseOrientation("0.3;-0.2;0.1");
  ASSERT_TRUE(rpy);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_NEAR((rpy->toRotationMatrix() - expected).norm(), 0.0, 1e-12);
  for (const char* bad : {"", "1;2", "1;2;3;4;5", "0;0;0;0", "a;b;c", "1;;2", "nan;0;0"})
    EXPECT_FALSE(ParseOrientation(bad)) << bad;
  EXPECT_EQ(ParseVector3("-0.1; 0; 0.25"), Eigen::Vector3d(-0.1, 0, 0.25));
  EXPECT_FALSE(ParseVector3("1;2"));
  ASSERT_TRUE(ParseNumberList("0.3, 0.9"));
  EXPECT_EQ(*ParseNumberList("0.3, 0.9"), (std::vector<double>{0.3, 0.9}));
  for (const char* bad : {"", ";", "1;", "x", "1e999"}) EXPECT_FALSE(ParseNumberList(bad)) << bad;
}

TEST(ActionRequest, ValidationNamesWhatIsWrong) {
  ActionRequest r;
  EXPECT_EQ(Validate(r), "");
  r.angular_mode = AxisMode::kNone;
  r.linear_mode = AxisMode::kNone;
  EXPECT_NE(Validate(r).find("both None"), std::string::npos);
  r.linear_mode = AxisMode::kSet;
  r.goal_frame.clear();
  EXPECT_NE(Validate(r).find("goal_frame"), std::string::npos);
  r.goal_frame = "laser_spot";
  r.final_goal_distance.x() = NAN;
  EXPECT_NE(Validate(r).find("final_goal_distance"), std::string::npos);
  r.final_goal_distance.setZero();
  r.linear_error_norm = 0;
  EXPECT_NE(Validate(r).find("linear_error_norm"), std::string::npos);
  r.linear_error_norm = 0.02;
  r.final_ref_orientation.coeffs() << 0, 0, 0, 2;
  EXPECT_NE(Validate(r).find("final_ref_orientation"), std::string::npos);
  // Keep on both axes holds the current pose: valid without a goal frame.
  ActionRequest keep;
  keep.linear_mode = keep.angular_mode = AxisMode::kKeep;
  keep.goal_frame.clear();
  EXPECT_EQ(Validate(keep), "");
}

}  // namespace
}  // namespace marionette::locomanip
