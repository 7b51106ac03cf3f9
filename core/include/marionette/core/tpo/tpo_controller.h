#pragma once
// TpoController: the TelePhysicalOperation Main Control Node [T 4.2.2].
//
// Each operator input (left, right wrist) pulls a virtual rope attached to one control point
// of the robot. Per control cycle:
//   1. Forces: the TPO Suit force of every active, fresh input (virtual_force.h); with
//      Mirroring Motion, the force on a control point with a twin is also applied to the twin,
//      mirrored about the robot's sagittal plane (base frame x-z: f_y -> −f_y).
//   2. Force shaping hook (ForceShaper): lets autonomy features scale a force by W and request
//      a base velocity ν (SPEC §3; autonomy/vtr_force_shaper.h); identity by default. The
//      cycle's base share ν (base frame x, y, z) drives the planar-base control point (x, y) and
//      the body-height control point (z) named in TpoParams, as Cartesian tasks.
//   3. Postural control points: τ_cp = J_cpᵀ f_cp over the control point's joints (its chain);
//      forces on the same chain sum [T eq. 4.6]. Blocking Link: when force A's link is an
//      ancestor of force B's link on the same chain, τ_B is zeroed on the joints root..A, so
//      only f_A moves them. The joints follow the admittance [T eq. 4.5]; their velocity is
//      prescribed to the whole-body IK, which clamps it into the hard joint bounds.
//   4. Cartesian control points: ẋ_cp = K_cart,cp f_cp (base frame; zero gains lock axes; an
//      optional yaw gain turns a lateral push into a yaw rate) as an IK task on the control
//      point, with its held axes at zero velocity.
//   5. Joints no active control point may move are held still. Stale inputs (no sample for
//      stale_timeout_s) give zero force and stop their joints: a linear ramp to rest within 40 %
//      of stop_time_s (WholeBodyController::Brake; harder than the acceleration limit if need
//      be), the rest of stop_time_s left to the joint servos; at rest they are held where
//      they settle.
//   6. Teaching: RecordPose stores the pose of the input's control point; Replay follows a
//      minimum-jerk trajectory through the recorded poses with the IK, then returns to teleop.
// Call after WholeBodyController::Update() and before Solve(); after Solve() call
// AfterSolve() so the admittance sees the velocities the bounds allowed.
// Real-time: Step/AfterSolve/HandleSample do not allocate or throw; HandleEvent may allocate
// only when recording a teaching pose or starting a replay (reserved up front).

#include <array>
#include <string>
#include <vector>

#include "marionette/core/control/whole_body_controller.h"
#include "marionette/core/tpo/joint_admittance.h"
#include "marionette/core/tpo/operator_input.h"
#include "marionette/core/tpo/pose_trajectory.h"
#include "marionette/core/tpo/virtual_force.h"

namespace marionette {

enum class ControlPointKind { kPostural, kCartesian };

struct ControlPointParams {
  std::string name;
  ControlPointKind kind = ControlPointKind::kPostural;
  int link = -1;                                   // model link the rope is attached to
  Eigen::Vector3d p_LP = Eigen::Vector3d::Zero();  // attachment point in the link frame
  std::vector<int> joints;  // q indices this control point may move (its chain / its IK joints)
  // Cartesian only: gains in the base frame, ẋ = K f (m/(N·s)); ω_z = yaw_gain · f_y.
  Eigen::Vector3d linear_gain = Eigen::Vector3d::Zero();
  double yaw_gain = 0.0;
  // Cartesian only: IK rows (linear xyz, angular xyz in the world frame) taking part; rows
  // without a gain are held at zero velocity.
  Eigen::Matrix<double, 6, 1> task_rows = Eigen::Matrix<double, 6, 1>::Zero();
  std::string twin;  // mirrored control point (other arm), "" if none
};

struct TpoParams {
  VirtualForceParams suit;
  std::vector<ControlPointParams> control_points;
  JointAdmittanceParams admittance;       // num_q entries (used on postural joints)
  std::array<std::string, kNumInputs> initial_control_point;
  double stop_time_s = 0.2;               // stale input: its joints brake to rest within this
  int base_link = -1;                     // for the base frame (yaw) of forces and gains
  double replay_speed = 0.15;             // m/s, teaching replay
  double replay_angular_speed = 0.5;      // rad/s
  double replay_gain = 4.0;               // 1/s, feedback on the replayed pose
  int cartesian_priority = 1;
  // Where a ForceShaper's base share goes: Cartesian control points (-1: dropped). The planar
  // one gets (ν_x, ν_y) and zero yaw rate, the height one ν_z.
  int base_share_planar_control_point = -1;
  int base_share_height_control_point = -1;
};

// One force applied this cycle.
struct AppliedForce {
  int control_point = -1;
  InputSide source = InputSide::kLeft;
  bool mirrored = false;
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();   // N, robot base frame, before shaping
  Eigen::Matrix3d W = Eigen::Matrix3d::Identity(); // shaping weights (VTR), 1 = untouched
  Eigen::Vector3d f_shaped_B = Eigen::Vector3d::Zero();  // W f
};

// Autonomy hook (SPEC §3): may set force.W and add to the cycle's base share ν (robot base
// frame: v_x, v_y of the planar base, v_z of the body height; m/s). `q` is the measured
// configuration. Must not allocate or throw.
class ForceShaper {
 public:
  virtual ~ForceShaper() = default;
  virtual void BeginCycle() {}
  virtual void Shape(const KinematicData& data, const Eigen::Ref<const Eigen::VectorXd>& q, int control_point,
                     AppliedForce* force, Eigen::Vector3d* base_share_B) = 0;
};

struct TpoInputStatus {
  bool active = false;
  bool stale = true;
  int control_point = -1;
  double stale_since = -1.0;  // s, when it went stale while active (-1: not stale)
  VirtualForceState force;
};

enum class TpoMode { kTeleoperation, kReplay };

class TpoController {
 public:
  // Validates params against the model; throws std::invalid_argument naming the control point
  // or joint at fault.
  TpoController(const KinematicModel& model, TpoParams params);

  // Operator input. Unknown control-point names are rejected (returns false, counted).
  bool HandleEvent(const OperatorEvent& event, const KinematicData& data);
  void HandleSample(const WristPoseSample& sample);

  // Adds tasks / prescriptions to `wb` for this cycle. `q_measured` (num_q) is the measured
  // configuration used by the admittance's elastic term.
  void Step(double now, const Eigen::Ref<const Eigen::VectorXd>& q_measured, WholeBodyController* wb);
  // Reads back the velocities the IK allowed for the prescribed joints.
  void AfterSolve(const WholeBodyController& wb);

  void SetForceShaper(ForceShaper* shaper) { shaper_ = shaper; }

  // Results of the last Step.
  const std::array<TpoInputStatus, kNumInputs>& inputs() const { return inputs_; }
  const std::vector<AppliedForce>& applied_forces() const { return applied_; }
  // Joint torques τ (num_q) produced by each input's force(s) this cycle (after Blocking Link).
  const Eigen::VectorXd& input_torque(InputSide side) const { return input_tau_[Index(side)]; }
  // ν this cycle (base frame x, y, z; m/s), after the shaper.
  const Eigen::Vector3d& base_share() const { return base_share_B_; }
  bool mirroring() const { return mirroring_; }
  bool blocking() const { return blocking_; }
  TpoMode mode() const { return mode_; }
  int control_point_switches() const { return switches_; }
  int rejected_events() const { return rejected_events_; }
  int stale_events() const { return stale_events_; }
  const std::vector<RigidTransform>& taught_poses() const { return taught_; }
  const PoseTrajectory& replay_trajectory() const { return replay_; }
  double replay_start() const { return replay_start_; }
  const TpoParams& params() const { return params_; }
  int FindControlPoint(const std::string& name) const;

 private:
  void ApplyPostural(const AppliedForce& force, const KinematicData& data);

  const KinematicModel& model_;
  TpoParams params_;
  std::array<TpoInputStatus, kNumInputs> inputs_;
  std::vector<int> twin_;        // per control point: twin index or -1
  std::vector<AppliedForce> applied_;
  std::array<Eigen::VectorXd, kNumInputs> input_tau_;
  Eigen::VectorXd tau_;          // total postural torque (num_q)
  Eigen::MatrixXd J_;            // 3 x num_q scratch
  JointAdmittanceState admittance_;
  std::vector<char> admittance_active_, joint_free_;
  Eigen::Vector3d base_share_B_ = Eigen::Vector3d::Zero();
  ForceShaper* shaper_ = nullptr;
  bool mirroring_ = false;
  bool blocking_ = false;
  TpoMode mode_ = TpoMode::kTeleoperation;
  int switches_ = 0;
  int rejected_events_ = 0;
  int stale_events_ = 0;
  std::vector<RigidTransform> taught_;
  int taught_control_point_ = -1;
  PoseTrajectory replay_;
  double replay_start_ = 0.0;
  bool replay_requested_ = false;
  double now_ = 0.0;
};

}  // namespace marionette
