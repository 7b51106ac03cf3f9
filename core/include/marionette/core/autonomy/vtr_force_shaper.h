#pragma once
// VtrForceShaper: manipulability-aware shared locomanipulation for TPO (thesis §6.2), on the
// TPO controller's ForceShaper hook.
//
// For every force on a shaped control point (an end-effector), per cycle:
//   J   the 3 x N linear Jacobian of the attachment point over the control point's joints (the
//       arm), expressed in the mobile base's frame;
//   β   its velocity transmission ratios along base x, y, z (vtr.h), optionally normalised by
//       the arm's largest β per axis;
//   W   the smooth-step weights from β and the robot's thresholds;
//   postural:  τ = Jᵀ W f   (the controller applies f_shaped = W f),  ν = K_ν (I − W) f;
//   Cartesian: ẋ* = K W f   (the controller applies W f),             ν = (I − W) K f,
// K the control point's own gains, K_ν the postural base gains (m/(N·s)). ν (base frame: x, y
// for the planar base, z for the body height, e.g. the pelvis squat) is added to the cycle's
// base-share request, which the controller hands to its locomotion and height control points.
// The base moves only along components of f where the arm's VTR is low: nothing moves in a
// direction the operator did not command.
//
// Extension beyond the thesis: when the height joint sits at a limit in the direction ν_z asks
// for (the pelvis fully up, say), the base cannot take that share and it goes back to the arm
// (w_z = 1) instead of stalling the end-effector.
//
// Real-time: Shape() neither allocates nor throws; the constructor validates everything.

#include <vector>

#include "marionette/core/autonomy/vtr.h"
#include "marionette/core/tpo/tpo_controller.h"

namespace marionette {

struct VtrShaperParams {
  VtrThresholds thresholds;
  // Thresholds apply to β / beta_max (per axis) instead of β. beta_max: the arm's largest VTR
  // per axis (EstimateMaxVtr below, or measured on the robot).
  bool normalised = false;
  Eigen::Vector3d beta_max = Eigen::Vector3d::Ones();
  Eigen::Vector3d postural_base_gain = Eigen::Vector3d(0.8, 0.8, 0.3);  // K_ν, m/(N·s)
  std::vector<int> control_points;  // TPO control point indices that are shaped
  int base_link = -1;               // frame of J, f and ν
  int height_joint = -1;            // q index realising ν_z (-1: none; ν_z then never saturates)
  double height_lower = 0.0, height_upper = 0.0;  // its position limits
  double height_margin = 0.005;     // within this of a limit counts as at the limit
};

// What the shaper saw on one control point in the last cycle it was shaped or measured.
struct VtrShapingState {
  bool shaped = false;              // a force was shaped this cycle
  Eigen::Vector3d beta = Eigen::Vector3d::Zero();         // raw VTR
  Eigen::Vector3d beta_used = Eigen::Vector3d::Zero();    // the one thresholded (normalised or raw)
  Eigen::Vector3d weights = Eigen::Vector3d::Ones();
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();      // f before shaping
  Eigen::Vector3d base_share_B = Eigen::Vector3d::Zero(); // ν from this control point
  bool height_saturated = false;
};

class VtrForceShaper final : public ForceShaper {
 public:
  // Throws std::invalid_argument naming the field at fault (thresholds, beta_max, gains, an
  // unknown control point, a height joint with lower > upper).
  VtrForceShaper(const KinematicModel& model, const TpoParams& tpo, VtrShaperParams params);

  void Shape(const KinematicData& data, const Eigen::Ref<const Eigen::VectorXd>& q, int control_point,
             AppliedForce* force, Eigen::Vector3d* base_share_B) override;

  // β, ellipsoid and weights of `control_point` without a force (for plots and drawings);
  // false when it is not shaped. Does not allocate.
  bool Measure(const KinematicData& data, int control_point, VtrShapingState* state,
               ManipulabilityEllipsoid* ellipsoid_B = nullptr);
  // Last cycle's state of `control_point` (shaped == false when no force came).
  const VtrShapingState& state(int control_point) const { return states_[control_point]; }
  void BeginCycle();  // clears `shaped` flags (TpoController::Step calls it through the hook)
  bool shapes(int control_point) const {
    return control_point >= 0 && control_point < static_cast<int>(shaped_.size()) && shaped_[control_point];
  }
  const VtrShaperParams& params() const { return params_; }

 private:
  void ArmJacobian(const KinematicData& data, int control_point);

  const KinematicModel& model_;
  const TpoParams& tpo_;
  VtrShaperParams params_;
  std::vector<char> shaped_;
  std::vector<VtrShapingState> states_;
  Eigen::MatrixXd J_full_, J_arm_;  // 3 x num_q, 3 x max arm joints
};

// The largest β per axis of the point p_LP on `link` over `joints`, sampled at `samples`
// configurations spread uniformly in the joint limits (deterministic). For normalised VTR.
Eigen::Vector3d EstimateMaxVtr(const KinematicModel& model, int link, const Eigen::Vector3d& p_LP,
                               const std::vector<int>& joints, int base_link, int samples = 4000);

}  // namespace marionette
