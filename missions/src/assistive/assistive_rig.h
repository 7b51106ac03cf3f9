#pragma once
// AssistiveRig: the assistive laser interface closed in simulation (thesis ch. 8):
//
//   head-worn laser (PointingOperator held at the user's head) -> spot drawn into the workspace
//   camera's rendered image, D435-like depth noise -> SpotNet -> SpotPipeline (depth -> world
//   with the camera's calibration, spots on the arm dropped, tracker) -> LaserModes:
//     environment: a 3 s dwell -> goal above the spot -> PoseIk + OMPL/FCL over the octomap ->
//                  timed trajectory, executed through the whole-body controller and monitored
//                  against every octomap update; pointing away cancels;
//     keyboard:    a 1 s press -> tool velocity in the table frame / yaw about the tool axis /
//                  gripper open or close.
//   The octomap is fed from the same depth images at `octomap.rate_hz`.
// The robot side sees only the detector's output on rendered images and the noisy depth.
// Judging (clearance to the user, object poses) reads the simulator in the missions.

#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "marionette/core/assistive/laser_modes.h"
#include "marionette/core/laser/spot_pipeline.h"
#include "marionette/missions/assistive_planning.h"
#include "marionette/missions/mission.h"
#include "marionette/missions/mission_recorder.h"
#include "marionette/missions/pointing_operator.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/planning/shape_distance.h"

namespace marionette {

class OffscreenRenderer;
class SpotDetector;

struct AssistiveRigParams {
  int camera_width = 1280;
  int camera_height = 720;
  double camera_rate_hz = 15.0;
  double perception_latency_s = 0.05;
  // The seated user: the beam starts inside its head (not hit by it); bodies named "<user_body>_*"
  // (a moving hand) are the user's too, for the clearance.
  std::string user_body = "user";
  Eigen::Vector3d laser_on_head = Eigen::Vector3d(0.0, 0.06, 0.10);  // from the head centre (glasses)
  PointingOperatorParams pointer;        // head tremor and sweep speed (hand_W is set to the head)
  // Between the open jaws, from the tip (tool frame: x towards the moving jaw, z out of the
  // gripper): 4.5 cm off the fixed jaw's inner face, 3 cm up from the tips.
  Eigen::Vector3d gap_T = Eigen::Vector3d(0.045, 0.0, -0.03);
  double tracking_gain = 8.0;            // 1/s, reference correction while following a plan
  double arrival_tolerance_rad = 0.01;   // a plan is done when every joint is this close
  double gripper_rate = 1.0;             // opening per second the gripper command ramps at (DAGANA: ~1 s)
  // Closing on something: once the jaws stall (opening still for `grip_stall_s` above 0.05) the
  // command stays `grip_squeeze` under the measured opening: a squeeze that does not fade as a
  // soft object gives (0.16 rad x kp 50 = the servo's 8 N m; at half of it a block pivoted in the
  // jaws during planned carries).
  double grip_stall_s = 0.2;
  double grip_squeeze = 0.16;
  // The keyboard's yaw turns about the axis midway between the jaws, this far above the tips
  // (the middle of what they hold); the moving jaw's hinge is jaw_hinge_from_tip_m above them.
  double yaw_pivot_above_tip_m = 0.01;
  double jaw_hinge_from_tip_m = 0.12;
  // A keyboard motion stops (until the next button) once it has brought an arm joint this close
  // to a position limit: the arm does not contort to go on with its other joints (the user sees it
  // stop, as at the wrist's end when unscrewing, and regrasps).
  double keyboard_limit_guard_rad = 0.05;
  // While the jaws hold something the tool keeps its height: reference gain (1/s), integral gain
  // of the measured height's error (1/s) and the most the integral moves the reference (m: more
  // stores a push that, when a cap comes off its thread, drops the jaws and the cap slides out).
  double height_hold_gain = 5.0;
  double height_hold_ki = 2.0;
  double height_hold_max_m = 0.005;
};

// One interval during which the user commanded something (the thesis's coloured areas).
struct CommandInterval {
  std::string what;  // "environment", "+x", "open", ...
  double begin_s = 0.0, end_s = -1.0;
};

class AssistiveRig {
 public:
  AssistiveRig(const MissionOptions& options, const std::filesystem::path& world, AssistiveRigParams params = {});
  ~AssistiveRig();

  SimulatedRobot& robot() { return *robot_; }
  PointingOperator& laser() { return *laser_; }
  AssistivePlanning& planning() { return *planning_; }
  MissionRecorder& recorder() { return *recorder_; }
  const AssistiveConfig& config() const { return config_; }
  double time() const;

  // Call once the scene is placed: the recorder, the first octomap frames.
  void Start(std::vector<std::string> extra_columns = {});
  // One 1 ms control cycle; false when the viewer window was closed.
  bool Cycle(const std::vector<double>& extra = {});
  bool RunUntil(double seconds, const std::function<bool()>& done, const std::vector<double>* extra = nullptr);
  void SetCycleHook(std::function<void()> hook) { cycle_hook_ = std::move(hook); }
  // The values of the extra columns (given to Start), asked whenever a row is recorded.
  void SetExtraColumns(std::function<std::vector<double>()> values) { extra_values_ = std::move(values); }

  // Robot-side state.
  bool executing() const { return executing_; }
  LaserMode mode() const { return last_.mode; }
  const std::vector<CommandInterval>& commands() const { return commands_; }
  // What a person sees (simulator): the laser dot, the gripper tip, its yaw, its opening.
  std::optional<Eigen::Vector3d> LaserDot() const;
  Eigen::Vector3d TipPosition() const;
  // The middle of the gap between the open jaws (`gap_T` in the tool frame): what a user lines up
  // over an object to grasp it.
  Eigen::Vector3d GapCentre() const;
  Eigen::Vector3d ToolPoint(const Eigen::Vector3d& p_T) const;  // a point in the tool frame, in the world
  double TipYaw() const;
  double GripperOpening() const;
  // Smallest distance from the arm's collision geoms to the user's body so far (simulator).
  double min_user_clearance() const { return min_user_clearance_; }

  // Summary fields: dwell_goals, keyboard_presses, plans, plan_time_ms_median, plan_failures,
  // path_stops, min_user_clearance_m, perception counts.
  void AddAssistiveSummary(nlohmann::json* summary) const;
  // The last workspace-camera image as the detector saw it (PNG).
  void SaveCameraImage(const std::filesystem::path& png) const;
  // Spans of the command intervals for plots.
  std::vector<ShadedInterval> Shading(const std::string& prefix = "") const;

 private:
  void Perceive();
  void Deliver();
  void Act();
  void StartPlan(const Eigen::Vector3d& goal_W);
  void Stop();
  void MeasureClearance();
  void DrawMarkers();
  // This press's motion has reached a joint limit (keyboard_limit_guard_rad): it stops.
  bool KeyboardAtLimit(const std::vector<int>& arm_q);
  // The tool's task outside plans: the keyboard's motion (k; null: none) and, while the jaws
  // hold something, the height hold.
  void ToolTask(const KeyboardCommand* k);
  bool IsUserBody(const mjModel* m, int body) const;
  void OpenInterval(const std::string& what);
  void CloseInterval(const std::string& what);
  std::vector<double> Row();

  MissionOptions options_;
  AssistiveRigParams params_;
  AssistiveConfig config_;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<PointingOperator> laser_;
  std::unique_ptr<AssistivePlanning> planning_;
  std::unique_ptr<MissionRecorder> recorder_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<SpotDetector> detector_;
  std::unique_ptr<RobotBodyFilter> body_filter_;
  std::unique_ptr<SpotPipeline> pipeline_;
  std::unique_ptr<LaserModes> modes_;
  std::unique_ptr<planning::ShapeDistance> clearance_;
  std::vector<int> arm_geoms_, user_geoms_;
  std::function<void()> cycle_hook_;
  std::function<std::vector<double>()> extra_values_;
  std::mt19937_64 rng_;
  RgbdFrame frame_;
  std::unique_ptr<KinematicData> measured_;
  Eigen::VectorXd q_measured_;
  std::deque<std::pair<double, SpotEstimate>> pending_;
  SpotEstimate delivered_;
  bool delivered_now_ = false;
  LaserModesOutput last_;
  std::optional<Eigen::Vector3d> dot_W_;
  int user_body_ = -1;
  int tool_site_ = -1, gripper_actuator_ = -1;  // looked up once
  Eigen::Vector3d plan_goal_W_ = Eigen::Vector3d::Zero();
  // Drawn in the video and the viewer (only when something draws).
  std::vector<Eigen::Vector3d> path_W_;
  std::vector<SceneMarkers::Box> map_boxes_;
  double next_frame_s_ = 0.0, next_map_s_ = 0.0;
  // Execution.
  bool executing_ = false;
  planning::PlanResult plan_;
  Eigen::VectorXd q_plan_, qd_plan_;
  double gripper_target_ = 1.0;   // what the user asked (1 open, 0 closed)
  double gripper_command_ = 1.0;  // ramped towards it
  double grip_last_opening_ = 1.0, grip_still_since_ = -1.0;
  bool grip_holding_ = false;
  double held_below_tip_m_ = 0.0;  // how far the held object reached down at the grasp
  int last_button_ = -1;
  Eigen::Vector3d yaw_pivot_T_ = Eigen::Vector3d::Zero();  // the keyboard yaw's axis, tool frame
  bool keyboard_at_limit_ = false;  // this press's motion reached a joint limit (stopped)
  bool height_hold_ = false;        // the height hold is on (see ToolTask)
  double hold_z_ = 0.0, hold_reference_z_ = 0.0, hold_offset_z_ = 0.0;  // measured and reference targets
  int keyboard_limit_stops_ = 0;
  // Statistics.
  int dwell_goals_ = 0, cancels_ = 0, keyboard_presses_ = 0, plans_ = 0, plan_failures_ = 0, path_stops_ = 0;
  int goals_reached_ = 0;
  std::vector<double> plan_ms_;
  std::vector<std::string> plan_messages_;
  long frames_ = 0, detections_ = 0;
  double min_user_clearance_ = std::numeric_limits<double>::infinity();
  std::vector<CommandInterval> commands_;
  std::vector<double> row_;
  // The logged tool velocity (differentiated, smoothed).
  double velocity_time_ = -1.0, velocity_yaw_ = 0.0;
  Eigen::Vector3d velocity_p_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d velocity_filtered_ = Eigen::Vector4d::Zero();
};

}  // namespace marionette
