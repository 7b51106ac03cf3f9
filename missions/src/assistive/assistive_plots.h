#pragma once
// The thesis's plot layout for the assistive missions (§8.3.1): laser position; end-effector
// position (the goal dashed) and orientation (quaternion); its linear and angular velocity; the
// gripper's opening and effort — each with the intervals in which the user commanded something
// (environment mode or a keyboard button) shaded, the gripper rows with the gripper commands.
#include <string>
#include <utility>
#include <vector>

#include "assistive_rig.h"

namespace marionette {

inline std::vector<std::pair<std::string, PlotSpec>> AssistivePlots(const AssistiveRig& rig, const std::string& object) {
  const std::vector<ShadedInterval> all = rig.Shading();
  std::vector<ShadedInterval> motion, gripper, environment;
  for (const ShadedInterval& s : all) {
    (s.label == "open" || s.label == "close" ? gripper : motion).push_back(s);
    if (s.label == "environment") environment.push_back(s);
  }
  std::vector<std::pair<std::string, PlotSpec>> plots;
  PlotSpec laser = TimePlot("Laser spot (world frame), all commands shaded", "position [m]");
  laser.series = {{"spot_x", "x"}, {"spot_y", "y"}, {"spot_z", "z"}};
  laser.intervals = all;
  plots.emplace_back("laser_position.png", laser);
  PlotSpec position = TimePlot("End-effector position (solid) and environment-mode goal (dashed)", "position [m]");
  position.series = {{"tip_x", "x", false, "#d62728"}, {"tip_y", "y", false, "#2ca02c"}, {"tip_z", "z", false, "#1f77b4"},
                     {"goal_x", "goal x", true, "#d62728"}, {"goal_y", "goal y", true, "#2ca02c"}, {"goal_z", "goal z", true, "#1f77b4"},
                     {object + "_x", object + " x", true, "#ff9896"}, {object + "_y", object + " y", true, "#98df8a"}};
  position.intervals = motion;
  plots.emplace_back("ee_position.png", position);
  PlotSpec orientation = TimePlot("End-effector orientation (quaternion)", "[-]");
  orientation.series = {{"tip_qw", "w"}, {"tip_qx", "x"}, {"tip_qy", "y"}, {"tip_qz", "z"}};
  orientation.intervals = motion;
  plots.emplace_back("ee_orientation.png", orientation);
  PlotSpec linear = TimePlot("End-effector linear velocity (from the measured joints)", "[m/s]");
  linear.series = {{"tip_vx", "vx"}, {"tip_vy", "vy"}, {"tip_vz", "vz"}};
  linear.intervals = motion;
  plots.emplace_back("ee_linear_velocity.png", linear);
  PlotSpec angular = TimePlot("End-effector angular velocity about the vertical", "[rad/s]");
  angular.series = {{"tip_wz", "wz"}};
  angular.intervals = motion;
  plots.emplace_back("ee_angular_velocity.png", angular);
  PlotSpec grip = TimePlot("Gripper opening (0 closed) and effort, gripper commands shaded", "[rad], [N m]");
  grip.series = {{"gripper_q", "opening"}, {"gripper_target", "command", true}, {"gripper_effort", "effort"}};
  grip.intervals = gripper;
  plots.emplace_back("gripper.png", grip);
  return plots;
}

}  // namespace marionette
