#pragma once
#include <memory>

#include "marionette/missions/mission.h"

namespace marionette {

// `reach-demo`: the CENTAURO-like robot drives to a table (placed from the seed) and touches
// four marked points with the right gripper tip through the whole-body IK.
std::unique_ptr<Mission> MakeReachDemoMission();

}  // namespace marionette
