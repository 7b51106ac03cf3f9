#pragma once
// The haptic-bottle scene as the simulator holds it (data/worlds/haptic_bottle.xml): the seed's
// placement, the robot's start, what the simulator measures every cycle (failures, the
// stopwatch) and the verdict. The operator's script (bottle_operator.h) reads the same scene
// as a person sees it.

#include <array>
#include <random>

#include <nlohmann/json.hpp>

#include "marionette/core/tpo/tpo_controller.h"
#include "marionette/missions/mission_checks.h"
#include "marionette/missions/mission_recorder.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

struct BottleGeometry {
  static constexpr double kBottleRadius = 0.022;      // m
  static constexpr double kBottleHalfHeight = 0.11;   // m
  static constexpr double kBoxInnerHalf = 0.12;       // m
  static constexpr double kBoxFloorTop = 0.005;       // m above the drawer top
  static constexpr double kPressedTravel = 0.007;     // m of cap travel that counts as pressed
};

class BottleScene {
 public:
  // Places the scene from `rng` within the world's documented ranges, opens the jaws and sets
  // the robot's start posture (the right arm ready to grasp). Before the rig starts.
  BottleScene(SimulatedRobot* robot, std::mt19937_64* rng);

  // Every cycle, after physics: failures (each robot contact with the crate, the table, a drawer
  // unit or the box; the bottle touching the crate or a drawer; the bottle falling) and the
  // stopwatch (first activation -> button press).
  void Track(double now, const TpoController& tpo, MissionRecorder* recorder);

  Eigen::Vector3d bottle() const;
  bool bottle_touches(int body) const;
  bool bottle_on_box_floor() const;  // standing on the box's floor, not leaning on a wall
  bool bottle_fell() const { return bottle_down_; }
  double button_travel() const;
  bool button_pressed() const { return button_travel() >= BottleGeometry::kPressedTravel; }
  const Eigen::Vector3d& box_centre() const { return box_centre_; }
  const Eigen::Vector3d& cap_top() const { return cap_top_; }  // the button cap's top, at rest
  int failures() const { return collisions_ + drops_; }

  // The checks bottle_in_box, button_pressed, no_failures, and the summary's fields.
  void Judge(MissionChecks* checks) const;
  void AddSummary(nlohmann::json* summary) const;

 private:
  SimulatedRobot* robot_;
  const mjModel* m_;
  const mjData* d_;
  int table_, obstacle_, box_drawer_, button_drawer_, box_, button_, bottle_body_, bottle_joint_, bottle_qpos_,
      press_qpos_;
  Eigen::Vector3d box_centre_, cap_top_;
  std::array<int, 6> forbidden_{};         // robot contacts that fail a task
  std::array<int, 3> bottle_forbidden_{};  // bottle contacts that fail a task
  std::array<double, 9> last_touch_{};
  int collisions_ = 0, drops_ = 0;
  bool bottle_down_ = false;
  double first_active_s_ = -1.0, pressed_s_ = -1.0, max_travel_ = 0.0;
  nlohmann::json failure_log_ = nlohmann::json::array();
};

}  // namespace marionette
