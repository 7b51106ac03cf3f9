#pragma once
// Capsules (spheres, segments) covering a robot's collision geoms, on the KinematicModel links
// named after their MuJoCo bodies: the robot's own body for RobotBodyFilter (laser spots and
// depth points on the robot) and the planner's collision model. Capsules and spheres are exact,
// a cylinder gets the capsule of its radius along its axis (its flat ends inside the caps), a
// box the capsule along its longest axis that contains it, meshes and ellipsoids their bounding
// sphere. Geoms that collide with nothing (contype = conaffinity = 0: visuals) are left out.

#include <vector>

#include <mujoco/mujoco.h>

#include "marionette/core/kinematics/kinematic_model.h"
#include "marionette/core/laser/robot_body_filter.h"

namespace marionette {

// Geoms of the bodies in `root_body`'s subtree (root included) whose body is a model link.
std::vector<BodyCapsule> BodyCapsules(const mjModel* m, const KinematicModel& model, int root_body);

}  // namespace marionette
