#include "marionette/operator_input/scripted_pose_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace marionette {
namespace {

ScriptedPoseSourceParams Script() {
  ScriptedPoseSourceParams params;
  // Right wrist: 0.1 m along x over 1 s, then 0.1 m along y over 0.5 s, turning 90° about z.
  params.keyframes[Index(InputSide::kRight)] = {
      {0.0, Eigen::Vector3d(0, 0, 0), Eigen::Quaterniond::Identity()},
      {1.0, Eigen::Vector3d(0.1, 0, 0), Eigen::Quaterniond::Identity()},
      {1.5, Eigen::Vector3d(0.1, 0.1, 0), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))},
  };
  params.events = {{0.0, InputSide::kRight, OperatorEventType::kActivate, "", false},
                   {1.5, InputSide::kRight, OperatorEventType::kDeactivate, "", false}};
  return params;
}

TEST(ScriptedPoseSource, InterpolatesKeyframesLinearlyAtTheSampleRate) {
  ScriptedPoseSource source(Script());
  EXPECT_EQ(source.num_samples(InputSide::kRight), 151u);  // 0, 0.01, ..., 1.5
  EXPECT_EQ(source.num_samples(InputSide::kLeft), 0u);

  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_TRUE(source.Poll(0.5, &samples, &events));
  ASSERT_EQ(samples.size(), 51u);
  EXPECT_EQ(events.size(), 1u);
  for (std::size_t n = 0; n < samples.size(); ++n) {
    EXPECT_NEAR(samples[n].t, 0.01 * n, 1e-12);
    EXPECT_EQ(samples[n].side, InputSide::kRight);
    // Halfway between the first two keyframes the wrist is halfway along x.
    EXPECT_NEAR(samples[n].X_OI.translation.x(), 0.1 * samples[n].t, 1e-12);
    EXPECT_TRUE(samples[n].X_OI.rotation.isIdentity(1e-12));
  }

  EXPECT_FALSE(source.Poll(2.0, &samples, &events));
  ASSERT_EQ(samples.size(), 151u);
  EXPECT_EQ(events.size(), 2u);
  // In the second segment: position and orientation, at 1.25 s halfway.
  const WristPoseSample& mid = samples[125];
  EXPECT_NEAR(mid.t, 1.25, 1e-12);
  EXPECT_TRUE(mid.X_OI.translation.isApprox(Eigen::Vector3d(0.1, 0.05, 0), 1e-12));
  EXPECT_TRUE(mid.X_OI.rotation.isApprox(
      Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_DOUBLE_EQ(samples.back().t, 1.5);
  EXPECT_TRUE(samples.back().X_OI.translation.isApprox(Eigen::Vector3d(0.1, 0.1, 0)));
  EXPECT_DOUBLE_EQ(source.end_time(), 1.5);
}

TEST(ScriptedPoseSource, EndsOnTheLastKeyframeWhenTheGridMissesIt) {
  ScriptedPoseSourceParams params;
  params.keyframes[Index(InputSide::kLeft)] = {{0.0, Eigen::Vector3d::Zero()}, {0.25, Eigen::Vector3d::UnitZ()}};
  params.sample_rate_hz = 10.0;
  ScriptedPoseSource source(params);
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_FALSE(source.Poll(1.0, &samples, &events));
  ASSERT_EQ(samples.size(), 4u);  // 0, 0.1, 0.2, 0.25
  EXPECT_DOUBLE_EQ(samples[3].t, 0.25);
  EXPECT_DOUBLE_EQ(samples[3].X_OI.translation.z(), 1.0);
  EXPECT_NEAR(samples[1].X_OI.translation.z(), 0.4, 1e-12);
  EXPECT_EQ(source.rejected_samples(), 0);
}

TEST(ScriptedPoseSource, RejectsAnInvalidScriptAtConstruction) {
  ScriptedPoseSourceParams params = Script();
  params.keyframes[Index(InputSide::kRight)][2].t = 1.0;
  try {
    ScriptedPoseSource source(params);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes.right[2].t = 1"), std::string::npos) << e.what();
  }
  params = Script();
  std::swap(params.events[0], params.events[1]);
  EXPECT_THROW(ScriptedPoseSource{params}, std::invalid_argument);
  params = Script();
  params.sample_rate_hz = 0.0;
  EXPECT_THROW(ScriptedPoseSource{params}, std::invalid_argument);
  params = Script();
  params.keyframes[0] = {{0.0, Eigen::Vector3d(NAN, 0, 0)}};
  EXPECT_THROW(ScriptedPoseSource{params}, std::invalid_argument);
}

}  // namespace
}  // namespace marionette
