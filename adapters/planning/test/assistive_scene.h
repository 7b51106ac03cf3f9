#pragma once
// The assistive arm of data/worlds/assistive_table.xml as the planning tests see it: kinematics
// and capsules from the MJCF, the six arm joints, restricted boxes around the table and the user.
#include <filesystem>
#include <string>
#include <vector>

#include "marionette/mujoco/body_capsules.h"
#include "marionette/mujoco/mujoco_kinematics.h"
#include "marionette/mujoco/simulation.h"
#include "marionette/planning/collision_scene.h"

namespace marionette::planning::testing {

inline const std::filesystem::path kWorld = std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/assistive_table.xml";

struct AssistiveScene {
  Simulation sim = Simulation::LoadFile(kWorld);
  MujocoKinematics kinematics = KinematicModelFromMujoco(sim.model(), "arm_base");
  const KinematicModel& model = kinematics.model;
  std::vector<BodyCapsule> capsules = BodyCapsules(sim.model(), model, sim.BodyId("arm_base"));
  std::vector<int> arm_q;
  int tip_link = -1;
  RigidTransform X_LT;  // right_tip on its link

  AssistiveScene() {
    for (const char* j : {"shoulder_yaw", "shoulder_pitch", "elbow", "wrist_1", "wrist_2", "wrist_3"})
      arm_q.push_back(model.QIndex(j));
    tip_link = model.LinkIndex("dagana_base");
    const mjModel* m = sim.model();
    const int site = mj_name2id(m, mjOBJ_SITE, "right_tip");
    X_LT.translation = Eigen::Vector3d(m->site_pos[3 * site], m->site_pos[3 * site + 1], m->site_pos[3 * site + 2]);
  }
  // Home posture of robot.yaml (tool down, 0.2 m above the table), jaw closed.
  Eigen::VectorXd Home() const {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_q());
    const double home[6] = {0.0, 0.200227, 1.867457, 0.0, 1.073909, 0.0};
    for (int k = 0; k < 6; ++k) q[arm_q[k]] = home[k];
    return q;
  }
  static std::vector<RestrictedBox> Boxes() {
    // The table up to 2 cm above its top (z = 0.75): the layer of cells the camera sees on it.
    RestrictedBox table{"table", Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.6, 0.4, 0.385)};
    table.X_WB.translation() = Eigen::Vector3d(0, 0, 0.385);
    RestrictedBox user{"user", Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.35, 0.39, 0.75)};
    user.X_WB.translation() = Eigen::Vector3d(0.05, -0.72, 0.75);
    return {table, user};
  }
  CollisionSceneParams Params(bool fast = true) const {
    CollisionSceneParams p;
    p.boxes = Boxes();
    p.fast = fast;
    p.reference_configurations = {Eigen::VectorXd::Zero(model.num_q()), Home()};
    return p;
  }
};

}  // namespace marionette::planning::testing
