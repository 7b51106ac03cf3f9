#pragma once
#include <memory>

#include "marionette/missions/mission.h"

namespace marionette {

std::unique_ptr<Mission> MakeLaserWaypointsMission();
std::unique_ptr<Mission> MakeLaserPathMission();
std::unique_ptr<Mission> MakeLaserPickPlaceMission();

}  // namespace marionette
