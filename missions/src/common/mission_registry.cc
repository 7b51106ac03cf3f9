#include <stdexcept>

#include "marionette/missions/mission.h"
#include "laser/laser_missions.h"
#include "reach/reach_demo.h"
#include "tpo/tpo_missions.h"

namespace marionette {

const std::vector<std::unique_ptr<Mission>>& AllMissions() {
  static const std::vector<std::unique_ptr<Mission>> missions = [] {
    std::vector<std::unique_ptr<Mission>> all;
    all.push_back(MakeReachDemoMission());
    all.push_back(MakeTpoArmsWorkspaceMission());
    all.push_back(MakeTpoTeachingMission());
    all.push_back(MakeTpoButtonMission());
    all.push_back(MakeTpoLocomotionBoxMission());
    all.push_back(MakeLaserWaypointsMission());
    all.push_back(MakeLaserPathMission());
    all.push_back(MakeLaserPickPlaceMission());
    return all;
  }();
  return missions;
}

Mission& FindMission(const std::string& name) {
  std::string names;
  for (const auto& mission : AllMissions()) {
    if (mission->name() == name) return *mission;
    names += (names.empty() ? "" : ", ") + mission->name();
  }
  throw std::invalid_argument("unknown mission '" + name + "'; missions are: " + names);
}

}  // namespace marionette
