#include "bimanual_rig.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "marionette/config/tpo_config.h"
#include "marionette/mujoco/camera_frame.h"
#include "marionette/perception/aruco_marker.h"
#include "marionette/render/offscreen_renderer.h"

namespace marionette {
namespace {

constexpr int kCameraWidth = 1280, kCameraHeight = 720;
constexpr double kOrientationGain = 2.0;      // 1/s, the hands' orientation hold
constexpr double kMaxOrientationSpeed = 0.5;  // rad/s

std::vector<std::string> Columns(std::vector<std::string> extra) {
  std::vector<std::string> c = {"left_x", "left_y", "left_z", "right_x", "right_y", "right_z",
                                "f_left_x", "f_left_y", "f_left_z", "f_right_x", "f_right_y", "f_right_z",
                                "cmd_left_x", "cmd_left_y", "cmd_left_z", "cmd_right_x", "cmd_right_y", "cmd_right_z",
                                "cmd_base_x", "cmd_base_y", "w_left_x", "w_left_y", "w_left_z", "w_right_x",
                                "w_right_y", "w_right_z", "phase"};
  c.insert(c.end(), extra.begin(), extra.end());
  return c;
}

// The q indices of the movable joints on the chain to `link` that are not on the chain to
// `other` (an arm's own joints, without torso, pelvis and base).
std::vector<int> OwnJoints(const KinematicModel& model, int link, int other) {
  const std::vector<int>& mine = model.ChainQIndices(link);
  const std::vector<int>& theirs = model.ChainQIndices(other);
  std::vector<int> own;
  for (int q : mine)
    if (std::find(theirs.begin(), theirs.end(), q) == theirs.end()) own.push_back(q);
  return own;
}

}  // namespace

int PlaceBlockOnTable(Simulation* sim, std::mt19937_64* rng, double table_x_lo, double table_x_hi) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); };
  mjModel* m = sim->model();
  const int table = sim->BodyId("block_table");
  m->body_pos[3 * table + 0] = uniform(table_x_lo, table_x_hi);
  m->body_pos[3 * table + 1] = uniform(-0.1, 0.1);
  const int q = m->jnt_qposadr[sim->JointId("block_free")];
  const double yaw = uniform(-0.15, 0.15);
  m->qpos0[q + 0] = m->body_pos[3 * table] - uniform(0.14, 0.16);
  m->qpos0[q + 1] = m->body_pos[3 * table + 1] + uniform(-0.05, 0.05);
  m->qpos0[q + 2] = 0.926;  // 1 mm above the top: it settles
  m->qpos0[q + 3] = std::cos(yaw / 2);
  m->qpos0[q + 4] = m->qpos0[q + 5] = 0.0;
  m->qpos0[q + 6] = std::sin(yaw / 2);
  return q;
}

int PlaceBesideBlockTable(Simulation* sim, std::mt19937_64* rng, const std::string& body, double y_lo, double y_hi) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); };
  mjModel* m = sim->model();
  const int table = sim->BodyId("block_table"), b = sim->BodyId(body);
  m->body_pos[3 * b + 0] = m->body_pos[3 * table] - 0.15 + uniform(-0.05, 0.05);
  m->body_pos[3 * b + 1] = uniform(y_lo, y_hi);
  return b;
}

BimanualRig::BimanualRig(const MissionOptions& options, const std::filesystem::path& world,
                         std::vector<std::string> extra_columns)
    : options_(options),
      config_(LoadBimanualConfig(options.data_dir / "robots/centauro_like/bimanual.yaml")),
      extra_columns_(std::move(extra_columns)) {
  robot_ = std::make_unique<SimulatedRobot>(options.world.empty() ? world : options.world,
                                            options.data_dir / "robots/centauro_like/robot.yaml");
  ArucoMarkerParams marker;
  marker.dictionary = config_.marker_dictionary;
  marker.id = config_.marker_id;
  marker.size_m = config_.marker_size_m;
  try {
    detector_ = std::make_unique<ArucoMarkerDetector>(marker);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(config_.source.string() + ":" + std::to_string(config_.marker_line) + ": " + e.what());
  }
  const std::filesystem::path tpo = options.data_dir / "robots/centauro_like/tpo.yaml";
  const TpoConfig tpo_config = LoadTpoConfig(tpo);
  if (tpo_config.vtr.present) {
    vtr_thresholds_.d = tpo_config.vtr.d;
    vtr_thresholds_.delta = tpo_config.vtr.delta;
  }
  ValidateVtrThresholds(vtr_thresholds_);
  left_ = robot_->SiteFrame(config_.left_site);
  right_ = robot_->SiteFrame(config_.right_site);
  forces_ = std::make_unique<EndEffectorForces>(robot_.get(), std::vector<LinkFrame>{left_, right_});
  camera_ = robot_->SiteFrame("head_camera_site");
  const KinematicModel& model = robot_->model();
  left_arm_ = OwnJoints(model, left_.link, right_.link);
  right_arm_ = OwnJoints(model, right_.link, left_.link);
  if (left_arm_.empty() || right_arm_.empty())
    throw std::invalid_argument(config_.source.string() + ": hands: the two hands' sites are on one chain");
  base_link_ = model.LinkIndex(robot_->config().root_body);
  for (int k = 0; k < 3; ++k) base_q_[k] = model.QIndex(robot_->config().base_joints[k]);
  pelvis_q_ = model.FindJoint("pelvis_z") >= 0 ? model.QIndex("pelvis_z") : -1;
  for (int link : {left_.link, right_.link})
    for (int q : model.ChainQIndices(link)) {
      const bool excluded = q == pelvis_q_ || std::find(base_q_.begin(), base_q_.end(), q) != base_q_.end() ||
                            std::find(upper_body_.begin(), upper_body_.end(), q) != upper_body_.end();
      if (!excluded) upper_body_.push_back(q);
    }
  J_.resize(3, model.num_q());
  J_arm_.resize(3, static_cast<Eigen::Index>(std::max(left_arm_.size(), right_arm_.size())));
}

BimanualRig::~BimanualRig() = default;

void BimanualRig::SetBodyMass(const std::string& body, double kg) {
  mjModel* m = robot_->sim().model();
  const int b = robot_->sim().BodyId(body);
  const double scale = kg / m->body_mass[b];
  m->body_mass[b] = kg;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= scale;
  mj_setConst(m, robot_->sim().data());
}

void BimanualRig::SetModelMassError(double fraction, std::uint64_t seed) { forces_->SetModelMassError(fraction, seed); }

void BimanualRig::Start() {
  recorder_ = std::make_unique<MissionRecorder>(robot_.get(), options_, Columns(extra_columns_));
  renderer_ = std::make_unique<OffscreenRenderer>(robot_->sim().model());
  extra_.assign(extra_columns_.size(), 0.0);
  Measure();
  q_start_ = forces_->q();
}

Eigen::Matrix3d BimanualRig::R_WB() const {
  return robot_->controller().data().X_RL[base_link_].rotation;
}

std::optional<ObjectEstimate> BimanualRig::LookForObject(const Eigen::Vector3d& half_size, int marker_id) {
  if (marker_id < 0) marker_id = config_.marker_id;
  if (marker_id != object_marker_) {  // another object: a fresh estimate and its detector
    ArucoMarkerParams params = detector_->params();
    params.id = marker_id;
    detector_ = std::make_unique<ArucoMarkerDetector>(params);
    object_ = ObjectEstimate{};
    object_sum_.setZero();
    axis_sum_.setZero();
    object_marker_ = marker_id;
  }
  RgbdFrame frame;
  renderer_->RenderCamera(robot_->sim().data(), "head_camera", kCameraWidth, kCameraHeight, false, &frame);
  const auto seen = detector_->Detect(RgbImageView{frame.width(), frame.height(), frame.rgb.data()}, frame.intrinsics);
  if (!seen) return object_.detections > 0 ? std::optional<ObjectEstimate>(object_) : std::nullopt;
  // The camera from the robot's own kinematics (measured joints).
  const Eigen::Isometry3d X_WC = OpticalFromMujocoCamera(ToIsometry(robot_->FramePoseNow(camera_)));
  const Eigen::Isometry3d X_WM = X_WC * seen->X_CM;
  const Eigen::Vector3d normal = X_WM.linear().col(2);  // out of the -x face, towards the robot
  const Eigen::Vector3d centre = X_WM.translation() - half_size.x() * normal;
  // The grasp axis: the marker's edge direction nearest the robot's y, pointing left.
  Eigen::Vector3d axis = X_WM.linear().col(0);
  const Eigen::Vector3d y_B = R_WB().col(1);
  if (std::abs(X_WM.linear().col(1).dot(y_B)) > std::abs(axis.dot(y_B))) axis = X_WM.linear().col(1);
  axis.z() = 0.0;
  axis.normalize();
  if (axis.dot(y_B) < 0) axis = -axis;
  object_sum_ += centre;
  axis_sum_ += axis;
  ++object_.detections;
  object_.centre_W = object_sum_ / object_.detections;
  object_.grasp_axis_W = axis_sum_.normalized();
  return object_;
}

void BimanualRig::Measure() {
  forces_->Update();
  const KinematicData& data = robot_->controller().data();
  f_left_ = forces_->force(0);
  f_right_ = forces_->force(1);
  const RigidTransform X_left = FramePose(data, left_.link, left_.X_LP), X_right = FramePose(data, right_.link, right_.X_LP);
  p_left_ = X_left.translation;
  p_right_ = X_right.translation;
  R_left_ = X_left.rotation;
  R_right_ = X_right.rotation;
  // Each arm's VTR along the base axes.
  const Eigen::Matrix3d R = R_WB();
  auto weights = [&](const LinkFrame& hand, const std::vector<int>& arm) {
    PointLinearJacobian(robot_->model(), data, hand.link, hand.X_LP.translation, J_);
    for (std::size_t k = 0; k < arm.size(); ++k) J_arm_.col(static_cast<Eigen::Index>(k)) = R.transpose() * J_.col(arm[k]);
    return VtrWeights(VelocityTransmissionRatios(J_arm_.leftCols(static_cast<Eigen::Index>(arm.size()))), vtr_thresholds_);
  };
  w_left_ = weights(left_, left_arm_);
  w_right_ = weights(right_, right_arm_);
}

BimanualCommand BimanualRig::SplitWithVtr(const Eigen::Vector3d& v_left, const Eigen::Vector3d& v_right) {
  const Eigen::Matrix3d R = R_WB();
  const Eigen::Vector3d l_B = R.transpose() * v_left, r_B = R.transpose() * v_right;
  const VtrSplit sl = SplitByVtr(w_left_, l_B), sr = SplitByVtr(w_right_, r_B);
  Eigen::Vector3d nu_B = 0.5 * (sl.base + sr.base);
  nu_B.z() = 0.0;  // the pelvis stays: the hands take z
  const Eigen::Vector3d nu_W = R * nu_B;
  BimanualCommand c;
  c.base_xy = nu_W.head<2>();
  // The arms' shares plus the base's motion, which carries them.
  c.left = R * sl.arm + Eigen::Vector3d(0, 0, sl.base.z()) + nu_W;
  c.right = R * sr.arm + Eigen::Vector3d(0, 0, sr.base.z()) + nu_W;
  return c;
}

void BimanualRig::Cycle(const BimanualCommand& command) {
  robot_->BeginCycle();
  Measure();
  WholeBodyController& wb = robot_->controller();
  if (command.arms_to_start) {
    constexpr double kGain = 1.5, kMaxSpeed = 0.4;  // 1/s, rad/s
    for (int i : upper_body_)
      wb.PrescribeJointVelocity(i, std::clamp(kGain * (q_start_[i] - forces_->q()[i]), -kMaxSpeed, kMaxSpeed));
  }
  for (int side = 0; side < 2 && !command.arms_to_start; ++side) {
    const LinkFrame& hand = side == 0 ? left_ : right_;
    CartesianTask task;
    task.priority = 1;
    task.link = hand.link;
    task.p_LP = hand.X_LP.translation;
    // Position as commanded, the orientation held (a hand's face stays as it reached the
    // object); see BimanualCommand::hold_orientation.
    task.velocity.head<3>() = side == 0 ? command.left : command.right;
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    if (command.hold_orientation) {
      const Eigen::AngleAxisd error(side == 0 ? Eigen::Matrix3d(R_left_phase_ * R_left_.transpose())
                                              : Eigen::Matrix3d(R_right_phase_ * R_right_.transpose()));
      omega = kOrientationGain * error.angle() * error.axis();
      if (omega.norm() > kMaxOrientationSpeed) omega *= kMaxOrientationSpeed / omega.norm();
    }
    task.velocity.tail<3>() = omega;
    wb.ik().AddTask(task);
  }
  wb.PrescribeJointVelocity(base_q_[0], command.base_xy.x());
  wb.PrescribeJointVelocity(base_q_[1], command.base_xy.y());
  wb.PrescribeJointVelocity(base_q_[2], 0.0);
  if (pelvis_q_ >= 0) wb.PrescribeJointVelocity(pelvis_q_, 0.0);
  robot_->EndCycle();
  last_command_ = command;
  if (cycle_hook_) cycle_hook_();
  if (recorder_->RowDue()) {
    row_.clear();
    for (const Eigen::Vector3d* v : std::initializer_list<const Eigen::Vector3d*>{&p_left_, &p_right_, &f_left_, &f_right_, &command.left, &command.right})
      for (int k = 0; k < 3; ++k) row_.push_back((*v)[k]);
    row_.push_back(command.base_xy.x());
    row_.push_back(command.base_xy.y());
    for (const Eigen::Vector3d* v : std::initializer_list<const Eigen::Vector3d*>{&w_left_, &w_right_})
      for (int k = 0; k < 3; ++k) row_.push_back((*v)[k]);
    row_.push_back(static_cast<double>(phases_.size()));
    row_.insert(row_.end(), extra_.begin(), extra_.end());
  }
  recorder_->AfterCycle(row_);
}

bool BimanualRig::RunPhase(const std::string& name, double timeout_s, const std::function<bool(BimanualCommand*)>& step) {
  phases_.push_back({name, robot_->sim().time(), robot_->sim().time(), false});
  if (failed_) return false;
  const double start = robot_->sim().time();
  R_left_phase_ = R_left_;
  R_right_phase_ = R_right_;
  bool done = false;
  while (robot_->sim().time() - start < timeout_s) {
    BimanualCommand command;
    done = step(&command);
    if (done) break;
    Cycle(command);
  }
  phases_.back().end_s = robot_->sim().time();
  phases_.back().completed = done;
  failed_ = !done;
  return done;
}

bool BimanualRig::Hold(const std::string& name, double seconds) {
  const double until = robot_->sim().time() + seconds;
  return RunPhase(name, seconds + 1.0, [&](BimanualCommand*) { return robot_->sim().time() >= until; });
}

bool BimanualRig::ArmsToStart(const std::string& name, double timeout_s) {
  return RunPhase(name, timeout_s, [&](BimanualCommand* c) {
    double worst = 0.0;
    for (int i : upper_body_) worst = std::max(worst, std::abs(q_start_[i] - forces_->q()[i]));
    c->arms_to_start = true;
    return worst < 0.01;
  });
}

void BimanualRig::AddPhaseCheck(MissionChecks* checks) const {
  std::string missing;
  for (const PhaseRecord& p : phases_)
    if (!p.completed) missing += (missing.empty() ? "" : ", ") + p.name;
  checks->Add("phases_completed", !failed_, failed_ ? "did not complete: " + missing : "every phase completed");
}

void BimanualRig::AddSummary(nlohmann::json* summary) const {
  nlohmann::json phases = nlohmann::json::array();
  for (const PhaseRecord& p : phases_)
    phases.push_back({{"phase", p.name}, {"start_s", p.start_s}, {"end_s", p.end_s}, {"completed", p.completed}});
  (*summary)["phases"] = phases;
  (*summary)["object_detections"] = object_.detections;
  (*summary)["object_centre_estimate"] = {object_.centre_W.x(), object_.centre_W.y(), object_.centre_W.z()};
  (*summary)["object_grasp_axis_estimate"] = {object_.grasp_axis_W.x(), object_.grasp_axis_W.y(), object_.grasp_axis_W.z()};
}

std::vector<std::pair<std::string, PlotSpec>> BimanualRig::StandardPlots() const {
  std::vector<std::pair<std::string, PlotSpec>> plots;
  PlotSpec forces = TimePlot("Estimated external forces on the hands (joint torques, momentum observer)", "[N]");
  for (const char* hand : {"left", "right"})
    for (const char* axis : {"x", "y", "z"})
      forces.series.push_back({std::string("f_") + hand + "_" + axis, std::string(hand) + " " + axis});
  plots.emplace_back("hand_forces.png", forces);
  PlotSpec hands = TimePlot("Hand positions (robot kinematics)", "[m]");
  for (const char* hand : {"left", "right"})
    for (const char* axis : {"x", "y", "z"}) hands.series.push_back({std::string(hand) + "_" + axis, std::string(hand) + " " + axis});
  plots.emplace_back("hands.png", hands);
  PlotSpec weights = TimePlot("VTR weights of the arms (1: the arm moves alone)", "w [-]");
  for (const char* hand : {"left", "right"})
    for (const char* axis : {"x", "y", "z"})
      weights.series.push_back({std::string("w_") + hand + "_" + axis, std::string(hand) + " " + axis});
  plots.emplace_back("vtr_weights.png", weights);
  return plots;
}

}  // namespace marionette
