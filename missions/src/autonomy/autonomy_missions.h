#pragma once
// Missions of the autonomy chapter (thesis ch. 6): manipulability-aware shared locomanipulation,
// bimanual transport of unknown masses.
#include <memory>

#include "marionette/missions/mission.h"

namespace marionette {

std::unique_ptr<Mission> MakeVtrThreeButtonsMission();
std::unique_ptr<Mission> MakeMassEstimationMission();
std::unique_ptr<Mission> MakeBimanualBoxTransportMission();
std::unique_ptr<Mission> MakeBlockIntoContainerMission();

}  // namespace marionette
