#pragma once
// Loads a robot description file, URDF (<robot> root) or MJCF (<mujoco> root), into a
// KinematicModel. Errors name the file (and line where the parser knows it).

#include <filesystem>
#include <string>
#include <vector>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

struct RobotDescription {
  std::string format;  // "urdf" or "mjcf"
  std::string name;
  KinematicModel model;
  std::vector<std::string> warnings;
};

RobotDescription LoadRobotDescription(const std::filesystem::path& path);

}  // namespace marionette
