#pragma once
// Reads the kinematic part of a URDF robot description into a KinematicModel.
//
// Supported: links, joints of type revolute, continuous, prismatic and fixed (origin xyz/rpy,
// axis, limit lower/upper/velocity/effort), link inertials (origin, mass, inertia; a link
// without <inertial> has none: KinematicModel::CheckDynamics tells whether the model can carry
// dynamics). `floating` and `planar` joints are read as fixed,
// as KDL does, and reported in UrdfReadResult::warnings. Movable joints keep file order.
// Throws std::invalid_argument "FILE:LINE: message" for malformed input (XML errors, missing
// required attributes, non-numeric values, unknown links, more than one root, loops).

#include <filesystem>
#include <string>
#include <vector>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

struct UrdfReadResult {
  std::string robot_name;
  KinematicModel model;
  std::vector<std::string> warnings;
};

UrdfReadResult ReadUrdfFile(const std::filesystem::path& path);

// `source_name` names the text in error messages (a path or "<string>").
UrdfReadResult ReadUrdfString(const std::string& xml, const std::string& source_name = "<string>");

}  // namespace marionette
