#include <cmath>
#include <sstream>
#include <stdexcept>

#include "marionette/missions/mission.h"
#include "assistive/assistive_missions.h"
#include "autonomy/autonomy_missions.h"
#include "haptics/haptics_missions.h"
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
    all.push_back(MakeHapticBottleMission());
    all.push_back(MakeVtrThreeButtonsMission());
    all.push_back(MakeMassEstimationMission());
    all.push_back(MakeBimanualBoxTransportMission());
    all.push_back(MakeBlockIntoContainerMission());
    all.push_back(MakeLaserWaypointsMission());
    all.push_back(MakeLaserPathMission());
    all.push_back(MakeLaserPickPlaceMission());
    all.push_back(MakeAssistBreadMission());
    all.push_back(MakeAssistBlockMission());
    all.push_back(MakeAssistBallMission());
    all.push_back(MakeAssistBottleMission());
    return all;
  }();
  return missions;
}

double FlagNumber(const MissionOptions& options, const std::string& flag, double fallback, double lo, double hi,
                  const std::string& unit) {
  const auto it = options.flags.find(flag);
  if (it == options.flags.end()) return fallback;
  std::istringstream in(it->second);
  double v = 0.0;
  in >> v;
  const bool parsed = !it->second.empty() && in && (in >> std::ws).eof();
  if (!parsed || !std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    throw std::invalid_argument(flag + " " + it->second + ": expected a number in " + range.str() +
                                (unit.empty() ? "" : " (" + unit + ")"));
  }
  return v;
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
