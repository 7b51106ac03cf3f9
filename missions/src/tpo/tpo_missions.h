#pragma once
#include <memory>

#include "marionette/missions/mission.h"

namespace marionette {

std::unique_ptr<Mission> MakeTpoArmsWorkspaceMission();
std::unique_ptr<Mission> MakeTpoTeachingMission();
std::unique_ptr<Mission> MakeTpoButtonMission();
std::unique_ptr<Mission> MakeTpoLocomotionBoxMission();

}  // namespace marionette
