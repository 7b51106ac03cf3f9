#pragma once
// BimanualRig: what the bimanual grasp missions (thesis §6.3) share.
//
// A SimulatedRobot with both hands under Cartesian velocity control through the whole-body IK
// (orientation held), the base driven as a planar velocity; the object's pose from the ArUco
// marker in the rendered head camera image (camera pose from the robot's own kinematics); the
// hands' external forces from the joint torque sensors (momentum observer + contact-force
// estimator on the controller's model); the VTR of each arm; the recorder with the grasp
// columns; a phase runner that logs each named phase. Estimators and perception never read the
// simulator's state: only the judging (and the recorded "true" columns) does.

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "marionette/config/bimanual_config.h"
#include "marionette/core/autonomy/bimanual_grasp.h"
#include "marionette/core/autonomy/vtr.h"
#include "marionette/core/dynamics/momentum_observer.h"
#include "marionette/missions/mission_checks.h"
#include "marionette/missions/mission_recorder.h"
#include "marionette/missions/end_effector_forces.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

class ArucoMarkerDetector;
class OffscreenRenderer;

// The object as the robot sees it: a box of known size (a catalogue entry), pose from its marker.
struct ObjectEstimate {
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d grasp_axis_W = Eigen::Vector3d::UnitY();  // horizontal, towards the robot's left
  int detections = 0;
};

// Per cycle, set by a phase: the hands' world velocities and the base's planar velocity.
struct BimanualCommand {
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();  // world frame, m/s
  // Instead of the hands' velocities: the arms and the torso (every joint on the chains to the
  // hands but the base and the pelvis) towards their posture at Start, in joint space (a way
  // home that no straight hand line through a wrist limit blocks; the head camera looks ahead).
  bool arms_to_start = false;
  // The hands' orientations held with feedback (to where they were when the phase began), not
  // only with zero angular velocity: for an object in the hands, as a pure velocity hold drifts
  // near the arms' limits (the gripper's jaw lifted off and the block swung round the grip
  // axis). Off for the approach, where the arms must be free to turn the hands.
  bool hold_orientation = false;
};

// The bimanual worlds' table and block placed from `rng` within the ranges their MJCF documents:
// the table's x in [table_x_lo, table_x_hi], y ±0.1; the block 0.14–0.16 m behind its front edge,
// y ±0.05 from its centre, yaw ±0.15 rad. Call before mj_resetData (it sets qpos0). Returns the
// block's free joint qpos address.
int PlaceBlockOnTable(Simulation* sim, std::mt19937_64* rng, double table_x_lo, double table_x_hi);
// A side table (world body `body`, e.g. the place area) beside the block table, as the bimanual
// worlds document: x = block_table.x - 0.15 +- 0.05, y in [y_lo, y_hi]. After PlaceBlockOnTable,
// before mj_resetData. Returns its body id.
int PlaceBesideBlockTable(Simulation* sim, std::mt19937_64* rng, const std::string& body, double y_lo, double y_hi);

class BimanualRig {
 public:
  BimanualRig(const MissionOptions& options, const std::filesystem::path& world,
              std::vector<std::string> extra_columns = {});
  ~BimanualRig();

  SimulatedRobot& robot() { return *robot_; }
  MissionRecorder& recorder() { return *recorder_; }
  const BimanualConfig& config() const { return config_; }
  const MissionOptions& options() const { return options_; }

  // Scene set-up (before Start): the object's mass (to the simulator only; the inertia scales
  // with it).
  void SetBodyMass(const std::string& body, double kg);
  // The estimators' model with every link's mass (and inertia) off by a factor drawn uniformly
  // in [1 − fraction, 1 + fraction] (seeded): how a real robot's model errs. Before Start.
  void SetModelMassError(double fraction, std::uint64_t seed);
  // Builds the estimators and the recorder; call once the scene and the posture are set.
  void Start();

  // Renders the head camera and looks for the marker `marker_id` (-1: bimanual.yaml's) on an
  // object of half sizes `half_size` (the marker on its -x face at its centre's height, the grasp
  // along its y). Averages with earlier sightings of the same marker.
  std::optional<ObjectEstimate> LookForObject(const Eigen::Vector3d& half_size, int marker_id = -1);

  // Runs `step` every control cycle until it returns true (done) or `timeout_s` passes; each
  // call fills the cycle's command. Logged as a phase; returns whether it completed. A failed
  // phase stops every later one (they return false at once).
  bool RunPhase(const std::string& name, double timeout_s, const std::function<bool(BimanualCommand*)>& step);
  // Holds the hands still for `seconds` (part of the current phase list, logged).
  bool Hold(const std::string& name, double seconds);
  // Brings the arms and the torso back to their posture at Start in joint space (base still);
  // done within 0.01 rad on every one of those joints.
  bool ArmsToStart(const std::string& name, double timeout_s);
  void SetCycleHook(std::function<void()> hook) { cycle_hook_ = std::move(hook); }

  // This cycle's measurements (robot's own kinematics and estimators).
  const Eigen::Vector3d& left_position() const { return p_left_; }
  const Eigen::Vector3d& right_position() const { return p_right_; }
  const Eigen::Vector3d& left_force() const { return f_left_; }    // external force on the hand, world
  const Eigen::Vector3d& right_force() const { return f_right_; }
  Eigen::Matrix3d R_WB() const;
  // Removes the estimators' standing offsets (sensor bias, model error at this posture); call
  // with the hands free.
  void TareForces() { forces_->Tare(); }
  // The arms' VTR weights (base frame) and the split of hand velocities `v_left`, `v_right`
  // (world) into arm shares and a base velocity = the mean of the two arms' ν [T 6.3].
  BimanualCommand SplitWithVtr(const Eigen::Vector3d& v_left, const Eigen::Vector3d& v_right);
  const Eigen::Vector3d& left_weights() const { return w_left_; }
  const Eigen::Vector3d& right_weights() const { return w_right_; }

  void AddPhaseCheck(MissionChecks* checks) const;
  struct PhaseRecord {
    std::string name;
    double start_s = 0.0, end_s = 0.0;
    bool completed = false;
  };
  const std::vector<PhaseRecord>& phase_log() const { return phases_; }
  bool all_completed() const { return !failed_; }
  void AddSummary(nlohmann::json* summary) const;
  std::vector<std::pair<std::string, PlotSpec>> StandardPlots() const;
  // The extra columns' values for the next logged row.
  void SetExtra(std::vector<double> extra) { extra_ = std::move(extra); }

 private:
  void Cycle(const BimanualCommand& command);
  void Measure();

  MissionOptions options_;
  BimanualConfig config_;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<MissionRecorder> recorder_;
  std::vector<std::string> extra_columns_;
  std::vector<double> extra_, row_;
  std::unique_ptr<EndEffectorForces> forces_;  // the hands' forces from the joint torques
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<ArucoMarkerDetector> detector_;
  int object_marker_ = -1;  // the marker the current estimate belongs to
  LinkFrame left_, right_, camera_;
  std::vector<int> left_arm_, right_arm_;  // q indices of each arm's own joints
  std::vector<int> upper_body_;             // the chains to the hands, base and pelvis excluded
  int base_link_ = -1;
  std::array<int, 3> base_q_{-1, -1, -1};
  int pelvis_q_ = -1;
  VtrThresholds vtr_thresholds_;
  Eigen::VectorXd q_start_;  // the measured configuration at Start
  // The hands' orientations when the running phase began (held through it).
  Eigen::Matrix3d R_left_phase_ = Eigen::Matrix3d::Identity(), R_right_phase_ = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd J_, J_arm_;
  Eigen::Vector3d p_left_ = Eigen::Vector3d::Zero(), p_right_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_left_ = Eigen::Matrix3d::Identity(), R_right_ = Eigen::Matrix3d::Identity();  // this cycle's
  Eigen::Vector3d f_left_ = Eigen::Vector3d::Zero(), f_right_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_left_ = Eigen::Vector3d::Ones(), w_right_ = Eigen::Vector3d::Ones();
  BimanualCommand last_command_;
  ObjectEstimate object_;
  Eigen::Vector3d object_sum_ = Eigen::Vector3d::Zero(), axis_sum_ = Eigen::Vector3d::Zero();
  std::vector<PhaseRecord> phases_;
  bool failed_ = false;
  std::function<void()> cycle_hook_;
};

}  // namespace marionette
