#pragma once
// MissionRecorder: what every mission measures and writes, so each mission only adds its own
// metrics, columns and plots.
//
// After every control cycle, AfterCycle() updates the safety metrics as the simulator measures
// them (joint-limit violation, velocity ratio, self-collision contacts; non-finite commands
// reported by RobotIo), appends a row to the time series every `log_period_s`, and grabs a
// frame from the scene camera when recording video. Summary() turns the mission's checks plus
// the safety checks every mission owes into `success`, `checks` and `failed_checks`; Finish()
// writes summary.json, timeseries.csv, the plots, and report.html.

#include <array>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marionette/missions/mission.h"
#include "marionette/missions/mission_checks.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/report/plot.h"
#include "marionette/report/time_series_log.h"

namespace marionette {

class SceneVideo;
struct OverlayEllipsoid;
class WindowViewer;

// An arrow drawn into videos and the viewer (e.g. a TPO virtual force).
struct SceneArrow {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_W = Eigen::Vector3d::Zero();
  std::array<float, 4> rgba = {1.0f, 1.0f, 0.0f, 1.0f};
};

// An ellipsoid drawn into videos and the viewer (e.g. a manipulability ellipsoid).
struct SceneEllipsoid {
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_W = Eigen::Matrix3d::Identity();  // principal axes (columns)
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Zero();
  std::array<float, 4> rgba = {1.0f, 0.85f, 0.0f, 0.35f};
  std::string label;
};

// Markers drawn into videos and the viewer (e.g. the assistive interface's laser spot, goal,
// planned path and octomap): spheres, boxes, line segments.
struct SceneMarkers {
  struct Sphere {
    Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
    double radius_m = 0.01;
    std::array<float, 4> rgba = {1.0f, 0.1f, 0.1f, 0.8f};
  };
  struct Box {
    Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d half_size_m = Eigen::Vector3d::Constant(0.01);
    std::array<float, 4> rgba = {0.3f, 0.5f, 0.9f, 0.3f};
  };
  struct Segment {
    Eigen::Vector3d from_W = Eigen::Vector3d::Zero(), to_W = Eigen::Vector3d::Zero();
    double width_m = 0.004;
    std::array<float, 4> rgba = {0.1f, 0.4f, 1.0f, 0.9f};
  };
  std::vector<Sphere> spheres;
  std::vector<Box> boxes;
  std::vector<Segment> segments;
};

class MissionRecorder {
 public:
  // Standard columns: t, base_x, base_y, base_yaw, then q_<joint> for the RobotIo joints,
  // then `extra_columns`.
  MissionRecorder(SimulatedRobot* robot, const MissionOptions& options, std::vector<std::string> extra_columns,
                  double log_period_s = 0.01);
  ~MissionRecorder();

  // `extra` holds one value per extra column (only read when a row is due). Returns false
  // when the user closed the viewer window (the mission should stop).
  bool AfterCycle(const std::vector<double>& extra);
  bool RowDue() const;

  TimeSeriesLog& log() { return log_; }
  // Arrows shown in the next video frames and the viewer (replaces the previous set).
  void SetArrows(const std::vector<SceneArrow>& arrows);
  // Whether anything draws the scene (video or viewer): arrows and ellipsoids are only seen then.
  bool drawing() const { return video_ != nullptr || viewer_ != nullptr; }
  // Ellipsoids likewise (replaces the previous set).
  void SetEllipsoids(const std::vector<SceneEllipsoid>& ellipsoids);
  // Markers likewise (replaces the previous set; drawn with the ellipsoids).
  void SetMarkers(SceneMarkers markers);
  // Counts this cycle as one in which the robot touched something the mission forbids (a wall,
  // an obstacle, a passage); reported as forbidden_contact_cycles.
  void CountForbiddenContact() { ++forbidden_contact_cycles_; }
  // The safety checks every mission owes, from what the simulator measured so far:
  // joint_positions_within_limits, joint_speeds_within_limits, no_nan_commands,
  // no_self_collision.
  void AddSafetyChecks(MissionChecks* checks) const;
  // Summary with the common fields filled in; `success` is checks (plus the safety checks) all
  // passed, listed under "checks", the failed ones' names under "failed_checks".
  // Also "mission" and "description" from `mission`.
  nlohmann::json Summary(const Mission& mission, MissionChecks checks) const;
  // Writes everything; `plots` are drawn from timeseries.csv (one PNG each, file name from
  // the key). Returns the summary as written.
  nlohmann::json Finish(nlohmann::json summary, const std::vector<std::pair<std::string, PlotSpec>>& plots);

 private:
  SimulatedRobot* robot_;
  MissionOptions options_;
  double log_period_s_;
  double next_log_time_ = 0.0;
  double next_frame_time_ = 0.0;
  TimeSeriesLog log_;
  std::vector<double> row_;
  double max_violation_ = 0.0;
  double max_velocity_ratio_ = 0.0;
  std::string max_violation_joint_, max_velocity_joint_;
  double max_velocity_time_s_ = 0.0;
  long self_collision_cycles_ = 0;
  long forbidden_contact_cycles_ = 0;
  std::chrono::steady_clock::time_point wall_start_;
  std::unique_ptr<SceneVideo> video_;
  std::unique_ptr<WindowViewer> viewer_;
  void UpdateOverlayCallback();
  std::shared_ptr<const std::vector<OverlayEllipsoid>> ellipsoids_;
  std::shared_ptr<const SceneMarkers> markers_;
};

}  // namespace marionette
