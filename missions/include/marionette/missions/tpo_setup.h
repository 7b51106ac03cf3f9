#pragma once
// Resolves a TpoConfig (names) against a simulated robot (indices) into TpoParams.

#include "marionette/config/tpo_config.h"
#include "marionette/core/autonomy/vtr_force_shaper.h"
#include "marionette/core/tpo/tpo_controller.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

// Throws std::invalid_argument "FILE:LINE: control point 'X': ..." for unknown sites, links or
// joints.
TpoParams ResolveTpoConfig(const TpoConfig& config, const SimulatedRobot& robot);

// The VTR shaper's parameters from config.vtr (which must be present), and where its base
// share goes (tpo->base_share_*). The height joint is the height control point's joint when it
// has exactly one. Throws std::invalid_argument "FILE:LINE: vtr: ..." on a bad combination.
VtrShaperParams ResolveVtrConfig(const TpoConfig& config, const SimulatedRobot& robot, TpoParams* tpo);

// The world position of a control point's attachment point, read from the simulator.
Eigen::Vector3d ControlPointPosition(const ControlPointParams& cp, const SimulatedRobot& robot);

}  // namespace marionette
