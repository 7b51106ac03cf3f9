#include "marionette/core/autonomy/vtr_force_shaper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "marionette/core/kinematics/forward_kinematics.h"

namespace marionette {
namespace {

void CheckVector(const Eigen::Vector3d& v, const char* field, bool positive) {
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v[i]) || (positive ? !(v[i] > 0) : v[i] < 0))
      throw std::invalid_argument(std::string("VTR: ") + field + "." + axis[i] + " = " + std::to_string(v[i]) +
                                  (positive ? ", expected a finite value > 0" : ", expected a finite value >= 0"));
}

}  // namespace

VtrForceShaper::VtrForceShaper(const KinematicModel& model, const TpoParams& tpo, VtrShaperParams params)
    : model_(model), tpo_(tpo), params_(std::move(params)) {
  ValidateVtrThresholds(params_.thresholds);
  CheckVector(params_.beta_max, "beta_max", true);
  CheckVector(params_.postural_base_gain, "base_gain", false);
  if (params_.base_link < 0 || params_.base_link >= model.num_links())
    throw std::invalid_argument("VTR: base_link is not a link of the model");
  if (params_.height_joint >= model.num_q())
    throw std::invalid_argument("VTR: height joint index out of range");
  if (params_.height_joint >= 0 && !(params_.height_lower <= params_.height_upper))
    throw std::invalid_argument("VTR: height joint limits lower > upper");
  const int num_cp = static_cast<int>(tpo.control_points.size());
  shaped_.assign(num_cp, 0);
  states_.assign(num_cp, VtrShapingState{});
  int max_joints = 1;
  for (int cp : params_.control_points) {
    if (cp < 0 || cp >= num_cp) throw std::invalid_argument("VTR: control point index out of range");
    shaped_[cp] = 1;
    max_joints = std::max(max_joints, static_cast<int>(tpo.control_points[cp].joints.size()));
  }
  J_full_.resize(3, model.num_q());
  J_arm_.resize(3, max_joints);
}

void VtrForceShaper::BeginCycle() {
  for (VtrShapingState& s : states_) s.shaped = false;
}

void VtrForceShaper::ArmJacobian(const KinematicData& data, int control_point) {
  const ControlPointParams& cp = tpo_.control_points[control_point];
  PointLinearJacobian(model_, data, cp.link, cp.p_LP, J_full_);
  const Eigen::Matrix3d& R_WB = data.X_RL[params_.base_link].rotation;
  for (std::size_t k = 0; k < cp.joints.size(); ++k)
    J_arm_.col(static_cast<Eigen::Index>(k)).noalias() = R_WB.transpose() * J_full_.col(cp.joints[k]);
}

bool VtrForceShaper::Measure(const KinematicData& data, int control_point, VtrShapingState* state,
                             ManipulabilityEllipsoid* ellipsoid_B) {
  if (!shapes(control_point)) return false;
  ArmJacobian(data, control_point);
  const auto J = J_arm_.leftCols(static_cast<Eigen::Index>(tpo_.control_points[control_point].joints.size()));
  state->beta = VelocityTransmissionRatios(J);
  state->beta_used = params_.normalised ? Eigen::Vector3d(state->beta.cwiseQuotient(params_.beta_max)) : state->beta;
  state->weights = VtrWeights(state->beta_used, params_.thresholds);
  if (ellipsoid_B) *ellipsoid_B = Ellipsoid(J);
  return true;
}

void VtrForceShaper::Shape(const KinematicData& data, const Eigen::Ref<const Eigen::VectorXd>& q, int control_point,
                           AppliedForce* force, Eigen::Vector3d* base_share_B) {
  if (!shapes(control_point)) return;
  VtrShapingState& s = states_[control_point];
  Measure(data, control_point, &s);
  s.shaped = true;
  s.force_B = force->f_B;
  const ControlPointParams& cp = tpo_.control_points[control_point];
  const Eigen::Vector3d gain = cp.kind == ControlPointKind::kCartesian ? cp.linear_gain : params_.postural_base_gain;
  Eigen::Vector3d w = s.weights;
  Eigen::Vector3d nu = gain.cwiseProduct((Eigen::Vector3d::Ones() - w).cwiseProduct(force->f_B));
  // The base cannot go further up (down): its share of z returns to the arm.
  s.height_saturated = false;
  if (params_.height_joint >= 0 && nu.z() != 0.0) {
    const double h = q[params_.height_joint];
    if ((nu.z() > 0 && h >= params_.height_upper - params_.height_margin) ||
        (nu.z() < 0 && h <= params_.height_lower + params_.height_margin)) {
      w.z() = 1.0;
      nu.z() = 0.0;
      s.height_saturated = true;
    }
  }
  force->W = w.asDiagonal();
  s.base_share_B = nu;
  *base_share_B += nu;
}

Eigen::Vector3d EstimateMaxVtr(const KinematicModel& model, int link, const Eigen::Vector3d& p_LP,
                               const std::vector<int>& joints, int base_link, int samples) {
  if (joints.empty()) throw std::invalid_argument("EstimateMaxVtr: no joints");
  if (samples < 1) throw std::invalid_argument("EstimateMaxVtr: samples must be >= 1");
  KinematicData data(model);
  Eigen::VectorXd q = model.NeutralConfiguration();
  const Eigen::VectorXd lo = model.LowerLimits(), hi = model.UpperLimits();
  Eigen::MatrixXd J(3, model.num_q()), Ja(3, static_cast<Eigen::Index>(joints.size()));
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  // A fixed low-discrepancy sequence (additive recurrence, steps √p for distinct primes p):
  // spread, deterministic, no random-number state.
  constexpr double kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  constexpr int kNumPrimes = sizeof(kPrimes) / sizeof(kPrimes[0]);
  for (int s = 0; s < samples; ++s) {
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const int qi = joints[k];
      const double a = std::isfinite(lo[qi]) ? lo[qi] : -M_PI, b = std::isfinite(hi[qi]) ? hi[qi] : M_PI;
      const double u = std::fmod(0.5 + (s + 1) * std::sqrt(kPrimes[k % kNumPrimes] + 60.0 * static_cast<double>(k / kNumPrimes)), 1.0);
      q[qi] = a + u * (b - a);
    }
    ForwardKinematics(model, q, &data);
    PointLinearJacobian(model, data, link, p_LP, J);
    const Eigen::Matrix3d R = base_link >= 0 ? data.X_RL[base_link].rotation : Eigen::Matrix3d::Identity();
    for (std::size_t k = 0; k < joints.size(); ++k)
      Ja.col(static_cast<Eigen::Index>(k)) = R.transpose() * J.col(joints[k]);
    best = best.cwiseMax(VelocityTransmissionRatios(Ja));
  }
  return best;
}

}  // namespace marionette
