#pragma once
// Resolves a TpoConfig (names) against a simulated robot (indices) into TpoParams.

#include "marionette/config/tpo_config.h"
#include "marionette/core/tpo/tpo_controller.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

// Throws std::invalid_argument "FILE:LINE: control point 'X': ..." for unknown sites, links or
// joints.
TpoParams ResolveTpoConfig(const TpoConfig& config, const SimulatedRobot& robot);

// The world position of a control point's attachment point, read from the simulator.
Eigen::Vector3d ControlPointPosition(const ControlPointParams& cp, const SimulatedRobot& robot);

}  // namespace marionette
