#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/urdf/urdf_reader.h"

namespace marionette {
namespace {

constexpr const char* kBranchingUrdf = R"(<?xml version="1.0"?>
<robot name="tree">
  <link name="base"/>
  <link name="upper"/>
  <link name="tool"/>
  <link name="slider"/>
  <link name="wheel"/>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/>
    <parent link="base"/> <child link="upper"/>
    <limit lower="-1" upper="2" velocity="3" effort="40"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <origin xyz="0.5 0 0"/>
    <parent link="upper"/> <child link="tool"/>
  </joint>
  <joint name="rail" type="prismatic">
    <axis xyz="0 0 2"/>
    <parent link="base"/> <child link="slider"/>
    <limit lower="0" upper="0.3" velocity="0.5" effort="100"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="slider"/> <child link="wheel"/>
  </joint>
</robot>)";

std::string ErrorOf(const std::string& xml) {
  try {
    ReadUrdfString(xml, "robot.urdf");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfReader, ReadsBranchingTreeInFileOrder) {
  const UrdfReadResult r = ReadUrdfString(kBranchingUrdf);
  EXPECT_EQ(r.robot_name, "tree");
  const KinematicModel& m = r.model;
  ASSERT_EQ(m.num_q(), 3);
  EXPECT_EQ(m.joint(m.movable_joints()[0]).name, "shoulder");
  EXPECT_EQ(m.joint(m.movable_joints()[1]).name, "rail");
  EXPECT_EQ(m.joint(m.movable_joints()[2]).name, "spin");
  EXPECT_EQ(m.link(m.root_link()).name, "base");
  const Joint& rail = m.joint(m.JointIndex("rail"));
  EXPECT_TRUE(rail.axis_J.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(rail.limits.velocity, 0.5);
  EXPECT_TRUE(std::isinf(m.joint(m.JointIndex("spin")).limits.upper));
}

TEST(UrdfReader, ForwardKinematicsOfFixedToolLink) {
  const UrdfReadResult r = ReadUrdfString(kBranchingUrdf);
  KinematicData data(r.model);
  ForwardKinematics(r.model, Eigen::Vector3d(0, 0, 0), &data);
  // Yaw of 90 degrees turns the 0.5 m x offset into +y.
  EXPECT_TRUE(data.X_RL[r.model.LinkIndex("tool")].translation.isApprox(Eigen::Vector3d(0, 0.5, 1), 1e-12));
}

TEST(UrdfReader, ErrorsNameFileLineAndProblem) {
  EXPECT_EQ(ErrorOf("<robot><link name='a'/>\n<joint name='j' type='revolute'><parent link='a'/>"
                    "<child link='b'/><limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>"),
            "robot.urdf:2: joint 'j': unknown child link 'b'");
  EXPECT_NE(ErrorOf("<robot><link name='a'/><link name='b'/>\n<joint name='j' type='revolute'><parent link='a'/>"
                    "<child link='b'/></joint></robot>")
                .find("robot.urdf:2: joint 'j' of type 'revolute' has no <limit>"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<robot><link name='a'/><link name='b'/><joint name='j' type='fixed'>\n<origin xyz='1 x 2'/>"
                    "<parent link='a'/><child link='b'/></joint></robot>")
                .find("robot.urdf:2: <origin> attribute xyz=\"x\": expected a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<robot><link name='a'/><joint name='j' type='hinge'/></robot>").find("expected revolute"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<robot><link name='a'></robot>").find("robot.urdf:1: malformed XML"), std::string::npos);
  EXPECT_NE(ErrorOf("<robot><link name='a'/><link name='b'/></robot>").find("exactly one root"),
            std::string::npos);
}

TEST(UrdfReader, MissingFileIsAClearError) {
  try {
    ReadUrdfFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.urdf: cannot open file");
  }
}

TEST(UrdfReader, ReadsTheSharedCentauroDescription) {
  const std::filesystem::path path =
      std::filesystem::path(MARIONETTE_TEST_SHARED_DIR) / "robots/centauro/centauro_capsule.urdf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared CENTAURO URDF not present at " << path;
  const UrdfReadResult r = ReadUrdfFile(path);
  const KinematicModel& m = r.model;
  EXPECT_GE(m.num_q(), 30);
  EXPECT_GE(m.FindLink("arm1_8"), 0);
  EXPECT_EQ(m.joint(m.JointIndex("j_arm1_1")).limits.effort, 147.0);
}

}  // namespace
}  // namespace marionette
