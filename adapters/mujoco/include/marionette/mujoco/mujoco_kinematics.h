#pragma once
// Builds a KinematicModel from a compiled MuJoCo model (MJCF), so the same kinematics and IK
// code runs on our simulated robots and on URDF robots.
//
// The root link is "world" (MuJoCo's world body). With `root_body` given, only that body's
// subtree is included (e.g. the robot in a world full of objects); otherwise all bodies are.
// Links are named after bodies; a body with k > 1 joints gets k − 1 intermediate links named
// "<body>:<joint>". Hinge → revolute (continuous if unlimited), slide → prismatic. MuJoCo's
// anchor (jnt_pos) and reference (qpos0) are folded into the joint transforms, so q here equals
// MuJoCo's qpos for that joint. Free and ball joints are not supported: bodies below them
// are skipped with a warning (objects, not robot parts).
// Inertials: each body's mass, centre of mass and inertia go to its link (intermediate links of
// multi-joint bodies are massless); joint armature to Joint::armature, so RNEA and CRBA on this
// model equal MuJoCo's mj_rne and mj_fullM for the robot's joints.
// Limits: position from jnt_range when limited; effort from an actuator driving the joint
// (ctrlrange × gear, or forcerange); velocity from a custom numeric `vmax_<joint>` if the
// model has one (MJCF has no velocity limits), else unlimited.

#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

struct MujocoKinematics {
  KinematicModel model;
  std::vector<int> mujoco_joint;  // per q index: MuJoCo joint id (qpos address via jnt_qposadr)
  std::vector<std::string> warnings;
};

// Throws std::invalid_argument if `root_body` does not exist.
MujocoKinematics KinematicModelFromMujoco(const mjModel* m, std::string_view root_body = "");

// Copies MuJoCo's qpos of the model's joints into q (size num_q).
void ReadConfiguration(const mjModel* m, const mjData* d, const MujocoKinematics& kinematics,
                       Eigen::Ref<Eigen::VectorXd> q);

}  // namespace marionette
