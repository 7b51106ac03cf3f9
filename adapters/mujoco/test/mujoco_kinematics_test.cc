#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/mujoco/mujoco_kinematics.h"
#include "marionette/mujoco/simulation.h"

namespace marionette {
namespace {

// Bodies with several joints, anchors away from the body origin, a non-zero reference and
// rotated bodies: everything MuJoCo composes differently from URDF.
constexpr const char* kTrickyMjcf = R"(
<mujoco>
  <compiler autolimits="true" angle="radian"/>
  <worldbody>
    <body name="box" pos="3 0 0"><freejoint/><geom type="box" size=".1 .1 .1"/></body>
    <body name="base" pos="0.1 0.2 0.3" quat="0.9 0.1 0.2 0.3">
      <joint name="bx" type="slide" axis="1 0 0"/>
      <joint name="by" type="slide" axis="0 1 0"/>
      <joint name="byaw" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size=".1"/>
      <body name="link1" pos="0 0 0.5" euler="0.2 0.1 -0.3">
        <joint name="j1" type="hinge" axis="0 1 1" pos="0.05 0 0.1" range="-2 2" ref="0.3"/>
        <geom type="capsule" fromto="0 0 0 0.4 0 0" size=".03"/>
        <body name="link2" pos="0.4 0 0">
          <joint name="j2" type="slide" axis="0 0 1" ref="0.1" range="-0.5 0.5"/>
          <joint name="j3" type="hinge" axis="1 0 0" pos="0 0.1 0"/>
          <geom type="box" size=".05 .05 .05"/>
          <body name="tool" pos="0.1 0 0" quat="0 1 0 0"><site name="tip" pos="0.02 0.01 0"/></body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator><motor name="j1" joint="j1" ctrlrange="-30 30" gear="2"/></actuator>
</mujoco>)";

TEST(Simulation, PlaceBodyMovesABodyInItsParentsFrameAndNamesAnUnknownOne) {
  Simulation sim = Simulation::LoadString(kTrickyMjcf, std::filesystem::temp_directory_path());
  sim.PlaceBody("link2", 0.7, -0.1, 0.05);
  sim.Reset();
  sim.Forward();
  const int link1 = sim.BodyId("link1"), link2 = sim.BodyId("link2");
  const mjData* d = sim.data();
  // link2's origin, back in link1's frame: xmat is row-major world-from-body.
  double rel[3];
  for (int i = 0; i < 3; ++i) {
    rel[i] = 0.0;
    for (int k = 0; k < 3; ++k) rel[i] += d->xmat[9 * link1 + 3 * k + i] * (d->xpos[3 * link2 + k] - d->xpos[3 * link1 + k]);
  }
  // j1 turns about an axis through (0.05, 0, 0.1) at q = 0 (ref 0.3 is only the zero offset):
  // link2 sits where body_pos says.
  EXPECT_NEAR(rel[0], 0.7, 1e-9);
  EXPECT_NEAR(rel[1], -0.1, 1e-9);
  EXPECT_NEAR(rel[2], 0.05, 1e-9);
  try {
    sim.PlaceBody("no_such_body", 0, 0, 0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_body"), std::string::npos) << e.what();
  }
}

TEST(KinematicModelFromMujoco, MatchesMujocoForwardKinematics) {
  Simulation sim = Simulation::LoadString(kTrickyMjcf, std::filesystem::temp_directory_path());
  const MujocoKinematics k = KinematicModelFromMujoco(sim.model());
  ASSERT_EQ(k.model.num_q(), 6);
  EXPECT_EQ(k.model.joint(k.model.movable_joints()[0]).name, "bx");
  EXPECT_EQ(k.model.joint(k.model.JointIndex("j1")).limits.effort, 60.0);
  EXPECT_EQ(k.warnings.size(), 1u);  // the free-floating box
  KinematicData data(k.model);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = u(rng);
    d->qpos[3] = 1.0;  // keep the box quaternion valid
    d->qpos[4] = d->qpos[5] = d->qpos[6] = 0.0;
    mj_kinematics(m, d);
    Eigen::VectorXd q(k.model.num_q());
    ReadConfiguration(m, d, k, q);
    ForwardKinematics(k.model, q, &data);
    for (const char* body : {"base", "link1", "link2", "tool"}) {
      const int b = sim.BodyId(body);
      const RigidTransform& X = data.X_RL[k.model.LinkIndex(body)];
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
      const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * b);
      EXPECT_LT((X.translation - p).norm(), 1e-9) << body;
      EXPECT_LT((X.rotation - R).norm(), 1e-9) << body;
    }
  }
}

TEST(KinematicModelFromMujoco, SubtreeRootAndUnknownBody) {
  Simulation sim = Simulation::LoadString(kTrickyMjcf, std::filesystem::temp_directory_path());
  const MujocoKinematics k = KinematicModelFromMujoco(sim.model(), "link1");
  EXPECT_EQ(k.model.num_q(), 3);
  EXPECT_LT(k.model.FindLink("base"), 0);
  EXPECT_THROW(KinematicModelFromMujoco(sim.model(), "nope"), std::invalid_argument);
}

TEST(Simulation, LoadErrorNamesFileAndLine) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "marionette_bad_world.xml";
  {
    std::ofstream out(path);
    out << "<mujoco>\n<worldbody>\n<body><geom type='sphere'/></body>\n<bogus/>\n</worldbody></mujoco>";
  }
  try {
    Simulation::LoadFile(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("line"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  std::filesystem::remove(path);
  EXPECT_THROW(Simulation::LoadFile("/nonexistent/world.xml"), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
