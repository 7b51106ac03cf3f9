#include "marionette/core/tpo/tpo_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

// Mirror about the robot's sagittal plane (base frame x-z).
Eigen::Vector3d Mirror(const Eigen::Vector3d& f_B) { return {f_B.x(), -f_B.y(), f_B.z()}; }

Eigen::Matrix3d BaseRotation(const KinematicData& data, int base_link) {
  return base_link >= 0 ? data.X_RL[base_link].rotation : Eigen::Matrix3d::Identity();
}

}  // namespace

TpoController::TpoController(const KinematicModel& model, TpoParams params)
    : model_(model), params_(std::move(params)) {
  const int n = model.num_q();
  std::vector<std::string> names;
  for (int j : model.movable_joints()) names.push_back(model.joint(j).name);
  ValidateJointAdmittanceParams(params_.admittance, names);
  if (params_.control_points.empty()) throw std::invalid_argument("TPO: no control points configured");
  if (!(params_.stop_time_s > 0)) throw std::invalid_argument("TPO: stop_time_s must be > 0");
  for (std::size_t i = 0; i < params_.control_points.size(); ++i) {
    const ControlPointParams& cp = params_.control_points[i];
    const std::string where = "TPO control point '" + cp.name + "'";
    if (cp.name.empty()) throw std::invalid_argument("TPO: a control point has no name");
    for (std::size_t k = 0; k < i; ++k)
      if (params_.control_points[k].name == cp.name) throw std::invalid_argument(where + " is defined twice");
    if (cp.link < 0 || cp.link >= model.num_links()) throw std::invalid_argument(where + ": unknown link");
    if (!cp.p_LP.allFinite() || !cp.linear_gain.allFinite() || !std::isfinite(cp.yaw_gain))
      throw std::invalid_argument(where + ": non-finite point or gain");
    if (cp.joints.empty()) throw std::invalid_argument(where + ": lists no joints it may move");
    for (int qi : cp.joints)
      if (qi < 0 || qi >= n) throw std::invalid_argument(where + ": joint index out of range");
    if (cp.kind == ControlPointKind::kCartesian && cp.task_rows.isZero())
      throw std::invalid_argument(where + ": a Cartesian control point needs task rows");
  }
  for (int share : {params_.base_share_planar_control_point, params_.base_share_height_control_point}) {
    if (share < 0) continue;
    if (share >= static_cast<int>(params_.control_points.size()))
      throw std::invalid_argument("TPO: base-share control point index out of range");
    if (params_.control_points[share].kind != ControlPointKind::kCartesian)
      throw std::invalid_argument("TPO: base-share control point '" + params_.control_points[share].name +
                                  "' must be Cartesian");
  }
  twin_.assign(params_.control_points.size(), -1);
  for (std::size_t i = 0; i < params_.control_points.size(); ++i) {
    const std::string& twin = params_.control_points[i].twin;
    if (twin.empty()) continue;
    twin_[i] = FindControlPoint(twin);
    if (twin_[i] < 0)
      throw std::invalid_argument("TPO control point '" + params_.control_points[i].name + "': unknown twin '" + twin + "'");
  }
  for (int s = 0; s < kNumInputs; ++s) {
    inputs_[s].control_point = FindControlPoint(params_.initial_control_point[s]);
    if (inputs_[s].control_point < 0)
      throw std::invalid_argument(std::string("TPO: initial control point of the ") + ToString(static_cast<InputSide>(s)) +
                                  " input '" + params_.initial_control_point[s] + "' is not a control point");
    input_tau_[s] = Eigen::VectorXd::Zero(n);
  }
  applied_.reserve(2 * kNumInputs);
  tau_ = Eigen::VectorXd::Zero(n);
  J_.resize(3, n);
  admittance_.q_ref = Eigen::VectorXd::Zero(n);
  admittance_.qdot_ref = Eigen::VectorXd::Zero(n);
  admittance_active_.assign(n, 0);
  joint_free_.assign(n, 0);
  taught_.reserve(64);
}

int TpoController::FindControlPoint(const std::string& name) const {
  for (std::size_t i = 0; i < params_.control_points.size(); ++i)
    if (params_.control_points[i].name == name) return static_cast<int>(i);
  return -1;
}

bool TpoController::HandleEvent(const OperatorEvent& event, const KinematicData& data) {
  TpoInputStatus& input = inputs_[Index(event.side)];
  switch (event.type) {
    case OperatorEventType::kActivate:
      input.active = true;
      RequestReferenceReset(&input.force);
      return true;
    case OperatorEventType::kDeactivate:
      input.active = false;
      input.force.f_B.setZero();
      return true;
    case OperatorEventType::kResetReference:
      RequestReferenceReset(&input.force);
      return true;
    case OperatorEventType::kSetControlPoint: {
      const int cp = FindControlPoint(event.control_point);
      if (cp < 0) {
        ++rejected_events_;
        return false;
      }
      if (cp != input.control_point) ++switches_;
      input.control_point = cp;
      RequestReferenceReset(&input.force);  // a new rope starts slack
      return true;
    }
    case OperatorEventType::kMirror:
      mirroring_ = event.enabled;
      return true;
    case OperatorEventType::kBlocking:
      blocking_ = event.enabled;
      return true;
    case OperatorEventType::kRecordPose: {
      const ControlPointParams& cp = params_.control_points[input.control_point];
      if (taught_.empty()) taught_control_point_ = input.control_point;
      if (input.control_point != taught_control_point_) {
        ++rejected_events_;  // one taught chain at a time
        return false;
      }
      RigidTransform X = data.X_RL[cp.link];
      X.translation = X * cp.p_LP;
      taught_.push_back(X);
      return true;
    }
    case OperatorEventType::kReplay:
      if (taught_.empty()) {
        ++rejected_events_;
        return false;
      }
      replay_requested_ = true;
      return true;
  }
  return false;
}

void TpoController::HandleSample(const WristPoseSample& sample) {
  TpoInputStatus& input = inputs_[Index(sample.side)];
  UpdateVirtualForce(params_.suit, sample.t, sample.X_OI, &input.force);
}

void TpoController::ApplyPostural(const AppliedForce& force, const KinematicData& data) {
  const ControlPointParams& cp = params_.control_points[force.control_point];
  PointLinearJacobian(model_, data, cp.link, cp.p_LP, J_);
  const Eigen::Vector3d f_W = BaseRotation(data, params_.base_link) * force.f_shaped_B;
  // Blocking Link: an active postural force on an ancestor link A of this chain takes the
  // joints root..A for itself.
  const std::vector<int>& my_chain = model_.ChainQIndices(cp.link);
  Eigen::VectorXd& tau_input = input_tau_[Index(force.source)];
  for (int qi : cp.joints) {
    bool blocked = false;
    if (blocking_) {
      for (const AppliedForce& other : applied_) {
        if (&other == &force) continue;
        const ControlPointParams& a = params_.control_points[other.control_point];
        if (a.kind != ControlPointKind::kPostural || a.link == cp.link) continue;
        const std::vector<int>& a_chain = model_.ChainQIndices(a.link);
        // A is an ancestor of this control point when its chain is a prefix of ours.
        const bool ancestor = a_chain.size() < my_chain.size() &&
                              std::equal(a_chain.begin(), a_chain.end(), my_chain.begin());
        if (ancestor && std::find(a_chain.begin(), a_chain.end(), qi) != a_chain.end()) {
          blocked = true;
          break;
        }
      }
    }
    if (blocked) continue;
    const double tau = J_.col(qi).dot(f_W);  // [T eq. 4.4], zero for joints after the control point
    tau_[qi] += tau;
    tau_input[qi] += tau;
  }
}

void TpoController::Step(double now, const Eigen::Ref<const Eigen::VectorXd>& q_measured, WholeBodyController* wb) {
  now_ = now;
  const KinematicData& data = wb->data();
  const int n = model_.num_q();
  tau_.setZero();
  for (auto& t : input_tau_) t.setZero();
  applied_.clear();
  base_share_B_.setZero();
  std::fill(joint_free_.begin(), joint_free_.end(), 0);

  // Teaching replay takes over until the trajectory ends.
  if (replay_requested_) {
    replay_requested_ = false;
    const ControlPointParams& cp = params_.control_points[taught_control_point_];
    std::vector<RigidTransform> poses;
    poses.reserve(taught_.size() + 1);
    RigidTransform X = data.X_RL[cp.link];
    X.translation = X * cp.p_LP;
    poses.push_back(X);
    poses.insert(poses.end(), taught_.begin(), taught_.end());
    replay_ = PoseTrajectory(std::move(poses), params_.replay_speed, params_.replay_angular_speed);
    replay_start_ = now;
    mode_ = TpoMode::kReplay;
  }

  // 1. Forces of the active, fresh inputs (and their mirrors).
  for (int s = 0; s < kNumInputs; ++s) {
    TpoInputStatus& input = inputs_[s];
    const bool was_stale = input.stale;
    input.stale = CheckStale(params_.suit, now, &input.force);
    if (input.stale && !was_stale && input.active) {
      ++stale_events_;
      input.stale_since = now;
    }
    if (!input.stale) input.stale_since = -1.0;
    if (!input.active || input.stale || mode_ == TpoMode::kReplay) continue;
    AppliedForce force;
    force.control_point = input.control_point;
    force.source = static_cast<InputSide>(s);
    force.f_B = input.force.f_B;
    applied_.push_back(force);
    const int twin = twin_[input.control_point];
    if (mirroring_ && twin >= 0) {
      AppliedForce mirrored = force;
      mirrored.control_point = twin;
      mirrored.mirrored = true;
      mirrored.f_B = Mirror(force.f_B);
      applied_.push_back(mirrored);
    }
  }
  // 2. Shaping hook (VTR weights, base velocity share).
  if (shaper_) shaper_->BeginCycle();
  for (AppliedForce& force : applied_) {
    force.W.setIdentity();
    if (shaper_) shaper_->Shape(data, q_measured, force.control_point, &force, &base_share_B_);
    force.f_shaped_B = force.W * force.f_B;
  }
  // 3. Postural torques; 4. Cartesian tasks.
  const Eigen::Matrix3d R_WB = BaseRotation(data, params_.base_link);
  for (const AppliedForce& force : applied_) {
    const ControlPointParams& cp = params_.control_points[force.control_point];
    if (cp.kind == ControlPointKind::kPostural) {
      ApplyPostural(force, data);
      for (int qi : cp.joints) admittance_active_[qi] = 1;
    } else {
      const Eigen::Vector3d v_B = cp.linear_gain.cwiseProduct(force.f_shaped_B);  // [T eq. 4.7]
      CartesianTask task;
      task.priority = params_.cartesian_priority;
      task.link = cp.link;
      task.p_LP = cp.p_LP;
      task.velocity.head<3>() = R_WB * v_B;
      task.velocity.tail<3>() = Eigen::Vector3d(0, 0, cp.yaw_gain * force.f_shaped_B.y());
      task.weights = cp.task_rows;
      wb->ik().AddTask(task);
      for (int qi : cp.joints) joint_free_[qi] = 1;
    }
  }
  // 2b. The base share: planar velocity to the locomotion control point, height rate to the
  // squat one (their own task rows; yaw held).
  auto share_task = [&](int index, const Eigen::Vector3d& v_W) {
    const ControlPointParams& cp = params_.control_points[index];
    CartesianTask task;
    task.priority = params_.cartesian_priority;
    task.link = cp.link;
    task.p_LP = cp.p_LP;
    task.velocity.head<3>() = v_W;
    task.velocity.tail<3>().setZero();
    task.weights = cp.task_rows;
    wb->ik().AddTask(task);
    for (int qi : cp.joints) joint_free_[qi] = 1;
  };
  const Eigen::Vector3d planar_B(base_share_B_.x(), base_share_B_.y(), 0.0);
  if (params_.base_share_planar_control_point >= 0 && planar_B.squaredNorm() > 0.0)
    share_task(params_.base_share_planar_control_point, R_WB * planar_B);
  if (params_.base_share_height_control_point >= 0 && base_share_B_.z() != 0.0)
    share_task(params_.base_share_height_control_point, Eigen::Vector3d(0, 0, base_share_B_.z()));
  // Teaching replay: the taught control point follows the trajectory through the IK.
  if (mode_ == TpoMode::kReplay) {
    const ControlPointParams& cp = params_.control_points[taught_control_point_];
    const PoseTrajectorySample sample = replay_.Evaluate(now - replay_start_);
    RigidTransform X = data.X_RL[cp.link];
    const Eigen::Vector3d p = X * cp.p_LP;
    CartesianTask task;
    task.priority = params_.cartesian_priority;
    task.link = cp.link;
    task.p_LP = cp.p_LP;
    task.velocity.head<3>() = sample.v_WP + params_.replay_gain * (sample.X_WP.translation - p);
    task.velocity.tail<3>() =
        sample.w_WP + params_.replay_gain * RotationVector(sample.X_WP.rotation * X.rotation.transpose());
    task.weights.setOnes();
    wb->ik().AddTask(task);
    for (int qi : cp.joints) joint_free_[qi] = 1;
    if (now - replay_start_ > replay_.duration() + 0.5) mode_ = TpoMode::kTeleoperation;
  }
  // 3b. Admittance on postural joints [T eq. 4.5]; joints keep integrating until at rest.
  for (int i = 0; i < n; ++i) {
    if (joint_free_[i]) admittance_active_[i] = 0;  // the IK owns it this cycle
    else if (!admittance_active_[i] && std::abs(admittance_.qdot_ref[i]) > 1e-6) admittance_active_[i] = 1;
  }
  StepJointAdmittance(params_.admittance, wb->params().dt, q_measured, tau_, admittance_active_, &admittance_);
  // 5. Stale inputs stop their joints: each ramps down to rest within kBrakeShare of
  // stop_time_s after the input went stale (harder than the acceleration limit when it moves
  // fast: the arms' 6 rad/s² would need 0.225 s from full speed), leaving the rest of
  // stop_time_s to the joint servos, and is then held where it settles.
  constexpr double kBrakeShare = 0.4;
  for (int s = 0; s < kNumInputs; ++s) {
    const TpoInputStatus& input = inputs_[s];
    if (input.stale_since < 0) continue;
    const ControlPointParams& cp = params_.control_points[input.control_point];
    const double time_to_rest = kBrakeShare * params_.stop_time_s - (now - input.stale_since);
    auto brake = [&](const ControlPointParams& c) {
      for (int qi : c.joints) {
        admittance_.qdot_ref[qi] = 0.0;
        wb->Brake(qi, time_to_rest);
      }
    };
    brake(cp);
    if (mirroring_ && twin_[input.control_point] >= 0) brake(params_.control_points[twin_[input.control_point]]);
  }
  for (int i = 0; i < n; ++i) {
    if (joint_free_[i]) continue;
    // Postural joints move with the admittance; every other joint holds still.
    wb->PrescribeJointVelocity(i, admittance_active_[i] ? admittance_.qdot_ref[i] : 0.0);
  }
}

void TpoController::AfterSolve(const WholeBodyController& wb) {
  // Anti-windup: the admittance continues from the velocity the hard bounds allowed.
  for (int i = 0; i < model_.num_q(); ++i)
    if (admittance_active_[i]) admittance_.qdot_ref[i] = wb.qdot()[i];
}

}  // namespace marionette
