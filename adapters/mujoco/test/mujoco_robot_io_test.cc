#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "marionette/mujoco/mujoco_robot_io.h"

namespace marionette {
namespace {

constexpr const char* kArmOnBase = R"(
<mujoco>
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.001"/>
  <worldbody>
    <geom type="plane" size="5 5 .1"/>
    <body name="base" pos="0 0 0.1">
      <joint name="bx" type="slide" axis="1 0 0"/>
      <joint name="by" type="slide" axis="0 1 0"/>
      <joint name="byaw" type="hinge" axis="0 0 1"/>
      <geom type="box" size=".2 .2 .05" mass="20" contype="0" conaffinity="0"/>
      <body name="upper" pos="0 0 0.1">
        <joint name="shoulder" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.5"/>
        <geom type="capsule" fromto="0 0 0 0.5 0 0" size=".03" mass="2" contype="0" conaffinity="0"/>
        <body name="jaw" pos="0.5 0 0">
          <joint name="grip" type="hinge" axis="0 0 1" range="0 1"/>
          <geom type="box" size=".05 .01 .01" mass="0.1" contype="0" conaffinity="0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="bx" joint="bx" kv="2000"/>
    <velocity name="by" joint="by" kv="2000"/>
    <velocity name="byaw" joint="byaw" kv="500"/>
    <motor name="shoulder" joint="shoulder" ctrlrange="-40 40"/>
    <position name="grip" joint="grip" kp="20" forcelimited="true" forcerange="-2 2"/>
  </actuator>
</mujoco>)";

class MujocoRobotIoTest : public ::testing::Test {
 protected:
  MujocoRobotIoTest() : sim_(Simulation::LoadString(kArmOnBase, std::filesystem::temp_directory_path())) {
    MujocoRobotIoParams params;
    params.joints = {"shoulder"};
    params.gains = {{200.0, 20.0}};
    params.base_joints = {"bx", "by", "byaw"};
    params.gripper_joint = "grip";
    params.torque_sensor = {0.0, 0.0, 0.0, 1};  // an ideal sensor; TorqueSensorNoiseBiasAndQuantisation below
    params_ = params;
    io_ = std::make_unique<MujocoRobotIo>(&sim_, params);
  }
  void Run(double seconds, const RobotCommand* command) {
    const int steps = static_cast<int>(seconds / sim_.timestep());
    for (int k = 0; k < steps; ++k) {
      if (command) io_->Write(*command);
      io_->ApplyControls();
      sim_.Step();
    }
  }
  Simulation sim_;
  MujocoRobotIoParams params_;
  std::unique_ptr<MujocoRobotIo> io_;
};

TEST_F(MujocoRobotIoTest, TracksJointReferenceAgainstGravity) {
  RobotState state;
  io_->Read(&state);
  RobotCommand command = io_->HoldCommand(state);
  command.q_ref[0] = -0.5;
  Run(2.0, &command);
  io_->Read(&state);
  EXPECT_NEAR(state.q[0], -0.5, 2e-3);
  // Holding the 2 kg, 0.5 m link and the 0.1 kg jaw at its end at -0.5 rad takes
  // (2 · 0.25 + 0.1 · 0.5) g cos(q) ≈ 4.73 N·m; the sensor reads what the joint transmits.
  EXPECT_NEAR(std::abs(state.tau[0]), (2.0 * 0.25 + 0.1 * 0.5) * 9.81 * std::cos(0.5), 0.02);
}

TEST_F(MujocoRobotIoTest, TorqueSensorNoiseBiasAndQuantisation) {
  RobotState state;
  io_->Read(&state);
  RobotCommand command = io_->HoldCommand(state);
  command.q_ref[0] = -0.5;
  Run(2.0, &command);
  io_->Read(&state);
  const double ideal = state.tau[0];
  MujocoRobotIoParams noisy = params_;
  noisy.torque_sensor = {0.05, 0.2, 0.01, 9};
  MujocoRobotIo sensor(&sim_, noisy);
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    sensor.Read(&state);
    const double t = state.tau[0];
    EXPECT_NEAR(t / 0.01, std::round(t / 0.01), 1e-6);  // quantised
    sum += t - ideal;
    sum2 += (t - ideal) * (t - ideal);
  }
  const double bias = sum / n, rms = std::sqrt(sum2 / n - bias * bias);
  EXPECT_LE(std::abs(bias), 0.2 + 0.01);
  EXPECT_NEAR(rms, 0.05, 0.01);
  noisy.torque_sensor.noise_std_nm = -1.0;
  EXPECT_THROW(MujocoRobotIo(&sim_, noisy), std::invalid_argument);
}

TEST_F(MujocoRobotIoTest, DrivesBaseInItsOwnFrame) {
  RobotState state;
  io_->Read(&state);
  RobotCommand command = io_->HoldCommand(state);
  command.base_twist = Eigen::Vector3d(0.0, 0.0, 0.5);
  Run(1.0, &command);  // turn ~0.5 rad
  io_->Read(&state);
  EXPECT_NEAR(state.base_pose.z(), 0.5, 0.05);
  command.base_twist = Eigen::Vector3d(0.2, 0.0, 0.0);  // forward in the base frame
  const Eigen::Vector3d start = state.base_pose;
  Run(1.0, &command);
  io_->Read(&state);
  const Eigen::Vector2d moved = state.base_pose.head<2>() - start.head<2>();
  EXPECT_NEAR(std::atan2(moved.y(), moved.x()), start.z(), 0.05);
  EXPECT_NEAR(state.base_twist.x(), 0.2, 0.01);
}

TEST_F(MujocoRobotIoTest, DropsNonFiniteCommands) {
  RobotState state;
  io_->Read(&state);
  RobotCommand command = io_->HoldCommand(state);
  command.q_ref[0] = std::numeric_limits<double>::quiet_NaN();
  command.base_twist.x() = 1.0;
  Run(0.2, &command);
  io_->Read(&state);
  EXPECT_EQ(io_->statistics().rejected_non_finite, 200);
  EXPECT_TRUE(state.q.allFinite());
  EXPECT_NEAR(state.base_pose.x(), 0.0, 1e-6);
}

TEST_F(MujocoRobotIoTest, StopsBaseWhenCommandsGoStale) {
  RobotState state;
  io_->Read(&state);
  RobotCommand command = io_->HoldCommand(state);
  command.base_twist.x() = 0.5;
  Run(0.5, &command);
  Run(0.3, nullptr);  // no more commands
  io_->Read(&state);
  EXPECT_LT(std::abs(state.base_twist.x()), 0.01);
}

TEST_F(MujocoRobotIoTest, ClampsReferencesIntoLimits) {
  RobotState state;
  io_->Read(&state);
  RobotCommand command = io_->HoldCommand(state);
  command.q_ref[0] = 3.0;  // beyond the 1.5 rad limit
  Run(2.0, &command);
  io_->Read(&state);
  EXPECT_LE(state.q[0], 1.5 + 0.01);
  EXPECT_GT(io_->statistics().clamped, 0);
}

}  // namespace
}  // namespace marionette
