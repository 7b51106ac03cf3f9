#pragma once
// Wearable haptics for TPO (thesis ch. 5): the study's mission.

#include <memory>

#include "marionette/missions/mission.h"

namespace marionette {

std::unique_ptr<Mission> MakeHapticBottleMission();

}  // namespace marionette
