#pragma once
// TpoRig: the plumbing every TelePhysicalOperation mission shares.
//
// A SimulatedRobot, the TPO Main Control Node (TpoController) configured from the robot's
// tpo.yaml, an operator (the closed-loop SimulatedOperator, or a recorded CSV when the user
// passes --operator), and the MissionRecorder with the TPO columns and force arrows. Cycle()
// runs one 1 ms control cycle: operator input -> TPO -> whole-body IK -> RobotIo -> physics,
// then the metrics. Missions script the operator through RunPhase().

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "marionette/core/autonomy/vtr_force_shaper.h"
#include "marionette/core/tpo/tpo_controller.h"
#include "marionette/missions/mission_recorder.h"
#include "marionette/missions/simulated_operator.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

class RealTimePacer;

// One step of the operator's plan.
struct OperatorPhase {
  std::string name;
  std::vector<OperatorEvent> start_events;            // issued at the start, in order
  std::array<WristGoal, kNumInputs> goals;            // per input (kRest = hands still)
  double tolerance = 0.02;                            // perceived error to call a goal reached
  std::array<bool, kNumInputs> required{true, true};  // false: that goal guides, not completes
  // A via point: when the robot stops getting closer (less than 5 mm in stall_s) within this
  // error, the operator takes it as reached and moves on (0 = off).
  double stall_tolerance = 0.0;
  double stall_s = 3.0;
  double hold_s = 0.4;                                // ... for this long
  double timeout_s = 40.0;
  std::vector<OperatorEvent> end_events;              // issued when reached
  std::function<bool()> done;                         // optional extra/other completion test
};

class TpoRig {
 public:
  TpoRig(const MissionOptions& options, const std::filesystem::path& world, std::vector<std::string> extra_columns = {});
  ~TpoRig();

  SimulatedRobot& robot() { return *robot_; }
  TpoController& tpo() { return *tpo_; }
  MissionRecorder& recorder() { return *recorder_; }
  // The simulated operator, or null when a CSV recording drives the mission.
  SimulatedOperator* simulated_operator() { return operator_; }
  bool scripted() const { return operator_ != nullptr; }

  // Before Start(): the mission's own set-up on top of tpo.yaml.
  void SetInitialControlPoint(InputSide side, const std::string& control_point);
  // Manipulability-aware arm/base sharing on or off (default: tpo.yaml's vtr.enabled).
  void SetVtrEnabled(bool enabled) { vtr_enabled_override_ = enabled ? 1 : 0; }
  // The shaped control point whose VTR, weights and base share are logged and drawn (default:
  // the first of vtr.control_points).
  void SetVtrFocus(const std::string& control_point) { vtr_focus_name_ = control_point; }

  // Wearable haptics boards the mission simulates itself (before Start()): `option` as
  // --haptics, the boards stepping on the simulation clock; `feedback` false = buttons only.
  void SetSimulatedHaptics(const std::string& option, bool feedback);
  // The --haptics boards' feedback on or off (before Start(); default on): off = buttons only.
  void SetHapticsFeedback(bool feedback);
  // A command from outside the suit (a second person at the control node's GUI), applied at the
  // start of the next cycle like the suit's own events.
  void QueueControlEvent(const OperatorEvent& event) { control_events_.push_back(event); }
  // The gripper commanded from outside the suit (0 closed .. 1 open), held from the next cycle
  // until the ring buttons command it.
  void SetGripperOpening(double opening) { gripper_opening_ = opening; }

  // Call once the scene is placed (initial posture set): builds the controller and recorder.
  void Start();
  // One control cycle. Returns false when the viewer was closed or the input ended
  // (CSV exhausted and everything at rest).
  bool Cycle(const std::vector<double>& extra = {});
  // Runs the phase with the simulated operator until its goals are held, `done` is true, or
  // timeout. Returns whether it completed. Without a simulated operator returns false at once.
  bool RunPhase(const OperatorPhase& phase, const std::vector<double>* extra = nullptr);
  // Plays the CSV recording to its end (plus `settle_s`), for --operator runs; a live UDP
  // operator until the stream has been silent for options.live_idle_timeout_s (or max_time_s).
  void RunRecording(double max_time_s, double settle_s = 1.0, const std::function<void()>& each_cycle = {});
  // Cycles with hands at rest.
  void Idle(double seconds);
  // Called once per control cycle after physics, in every phase, idle or recording (missions
  // track their metrics and extra columns here).
  void SetCycleHook(std::function<void()> hook) { cycle_hook_ = std::move(hook); }

  // VTR (null when tpo.yaml has no vtr section; measured for plots even when not enabled).
  const VtrForceShaper* vtr() const { return vtr_.get(); }
  bool vtr_enabled() const { return vtr_enabled_; }
  // The focus control point's VTR this cycle and its minimum per axis since Start().
  const VtrShapingState& vtr_focus_state() const { return vtr_focus_state_; }
  const Eigen::Vector3d& min_vtr() const { return min_vtr_; }

  // Mission-side summary fields added to the common ones (TPO metrics, phases).
  void AddTpoSummary(nlohmann::json* summary) const;
  // Standard TPO plots (forces with control-point intervals, torques, joints, EE velocities).
  std::vector<std::pair<std::string, PlotSpec>> StandardPlots() const;
  // The thesis's VTR figure (Fig. 6.7): per axis VTR with thresholds, weights, the virtual force,
  // the weighted force and the base velocity; one PNG per row. Empty without a vtr section.
  std::vector<std::pair<std::string, PlotSpec>> VtrPlots() const;
  // What the operator did: each phase RunPhase() ran, when, and whether it completed.
  struct PhaseRecord {
    std::string name;
    double start_s = 0.0, end_s = 0.0;
    bool completed = false;
  };
  const std::vector<PhaseRecord>& phase_log() const { return phase_log_; }
  // The check "operator_finished": `finished` (the mission's own verdict on its required
  // phases), measured as the names of the phases that did not complete.
  void AddOperatorCheck(bool finished, MissionChecks* checks) const;
  int ControlPointIndex(const std::string& name) const;
  const ControlPointParams& control_point(const std::string& name) const;
  // World position of a control point's attachment point (simulator).
  Eigen::Vector3d PointOf(const std::string& control_point) const;
  // Writes what the operator did as an operator CSV (only for simulated operators).
  void SaveOperatorRecording() const;

 private:
  bool RunPhaseCycles(const OperatorPhase& phase, const std::vector<double>* extra);
  void ObserveForOperator();
  void UpdateArrows();
  void UpdateVtr();
  std::vector<double> TpoRow() const;

  MissionOptions options_;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<TpoController> tpo_;
  std::unique_ptr<VtrForceShaper> vtr_;
  std::unique_ptr<class TpoHaptics> haptics_;  // --haptics
  bool haptics_simulated_ = false, haptics_feedback_ = true;
  std::vector<OperatorEvent> control_events_;
  double gripper_opening_ = -1.0;  // < 0: not commanded from outside
  double last_gripper_opening_ = -1.0, gripper_rate_ = 0.0;  // measured, for the grasp force
  std::unique_ptr<class EndEffectorForces> ee_forces_;  // for the haptic feedback
  bool ee_forces_tared_ = false;
  bool vtr_enabled_ = false;
  int vtr_enabled_override_ = -1;  // -1: as tpo.yaml says
  std::string vtr_focus_name_;
  int vtr_focus_ = -1;
  VtrShapingState vtr_focus_state_;
  ManipulabilityEllipsoid vtr_ellipsoid_B_;
  Eigen::Vector3d min_vtr_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  std::array<std::string, kNumInputs> initial_control_point_override_;
  std::unique_ptr<PoseSource> source_;
  SimulatedOperator* operator_ = nullptr;
  std::unique_ptr<MissionRecorder> recorder_;
  std::vector<std::string> extra_columns_;
  std::vector<WristPoseSample> samples_;
  std::vector<OperatorEvent> events_;
  std::vector<double> row_;
  std::vector<PhaseRecord> phase_log_;
  bool source_exhausted_ = false;
  bool live_ = false;  // a live (UDP) operator: paced to the wall clock
  std::unique_ptr<RealTimePacer> pacer_;  // live only
  std::function<void()> cycle_hook_;
  double last_input_time_ = -1.0;  // sim time of the last sample or event received
  double max_stale_stop_time_s_ = 0.0;
  struct StaleStop {
    double since = -1.0;        // s, when the input went stale (-1: not stale)
    double last_moving = -1.0;  // s, last time one of its joints was still moving
  };
  std::array<StaleStop, kNumInputs> stale_stop_;
  Eigen::Vector3d last_left_ee_ = Eigen::Vector3d::Zero(), last_right_ee_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_left_ee_ = Eigen::Vector3d::Zero(), v_right_ee_ = Eigen::Vector3d::Zero();
  int left_ee_site_ = -1, right_ee_site_ = -1;
  long cycles_ = 0;
};

}  // namespace marionette
