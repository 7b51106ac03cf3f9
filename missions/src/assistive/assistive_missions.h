#pragma once
// The assistive laser interface's missions (thesis §8.3).
#include <memory>

#include "marionette/missions/mission.h"

namespace marionette {

std::unique_ptr<Mission> MakeAssistBreadMission();
std::unique_ptr<Mission> MakeAssistBlockMission();
std::unique_ptr<Mission> MakeAssistBallMission();
std::unique_ptr<Mission> MakeAssistBottleMission();

}  // namespace marionette
