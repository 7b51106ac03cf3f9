#include "marionette/missions/assistive_planning.h"

#include <cmath>
#include <stdexcept>

#include "marionette/mujoco/camera_frame.h"

namespace marionette {

AssistivePlanning::AssistivePlanning(const SimulatedRobot& robot, const AssistiveConfig& config,
                                     const AssistivePlanningOptions& options)
    : config_(config) {
  const std::string where = config.source.string() + ": ";
  try {
    tool_ = robot.SiteFrame(config.tool_site);
  } catch (const std::exception& e) {
    throw std::invalid_argument(where + "tool_site: " + e.what());
  }
  const Simulation& sim = robot.sim();
  const std::string camera_site = config.camera + "_site";
  if (mj_name2id(sim.model(), mjOBJ_SITE, camera_site.c_str()) < 0)
    throw std::invalid_argument(where + "camera: the world has no site '" + camera_site + "' placed like camera '" +
                                config.camera + "'");
  const int site = sim.SiteId(camera_site);
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translation() = Eigen::Map<const Eigen::Vector3d>(sim.model()->site_pos + 3 * site);
  const mjtNum* q = sim.model()->site_quat + 4 * site;
  X_WS.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X_WC_ = OpticalFromMujocoCamera(X_WS);  // the camera hangs from the world: its calibration

  const KinematicModel& model = robot.model();
  arm_q_ = robot.sensed_joints();
  std::vector<BodyCapsule> capsules = robot.BodyCapsules();
  body_filter_ = std::make_unique<RobotBodyFilter>(model, capsules, config.robot_filter_margin_m);

  planning::OccupancyMapParams mp;
  mp.resolution_m = config.octomap_resolution_m;
  mp.pixel_stride = config.octomap_pixel_stride;
  mp.crop_min_W = config.octomap_crop_min_W;
  mp.crop_max_W = config.octomap_crop_max_W;
  map_ = std::make_unique<planning::OccupancyMap>(mp);

  planning::CollisionSceneParams sp;
  sp.padding_m = config.padding_m;
  sp.fast = options.fast;
  for (const AssistiveBoxConfig& b : config.boxes) {
    planning::RestrictedBox box{b.name, Eigen::Isometry3d::Identity(), b.half_size};
    box.X_WB.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.X_WB.translation() = b.center_W;
    sp.boxes.push_back(box);
  }
  Eigen::VectorXd home = Eigen::VectorXd::Zero(model.num_q());
  const Eigen::VectorXd posture = robot.config().Posture("home");
  for (std::size_t k = 0; k < arm_q_.size(); ++k) home[arm_q_[k]] = posture[static_cast<Eigen::Index>(k)];
  sp.reference_configurations = {Eigen::VectorXd::Zero(model.num_q()), home};
  scene_ = std::make_unique<planning::CollisionScene>(model, capsules, sp, map_.get());

  planning::ArmPlannerParams pp;
  pp.tool_link = tool_.link;
  pp.X_LT = tool_.X_LP;
  pp.planner = config.planner;
  pp.time_limit_s = config.time_limit_s;
  pp.check_resolution_rad = config.check_resolution_rad;
  pp.simplify_time_s = options.fast ? config.simplify_time_s : -1.0;
  pp.try_direct = options.fast;
  pp.velocity_scale = config.velocity_scale;
  pp.seed = options.seed;
  const int n = static_cast<int>(arm_q_.size());
  pp.velocity_limit.resize(n);
  pp.acceleration_limit.resize(n);
  const WholeBodyParams& wb = robot.controller().params();
  for (int k = 0; k < n; ++k) {
    pp.velocity_limit[k] = wb.velocity_limit[arm_q_[k]];
    pp.acceleration_limit[k] = wb.acceleration_limit[arm_q_[k]];
  }
  try {
    planner_ = std::make_unique<planning::ArmPlanner>(scene_.get(), arm_q_, pp);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + "planning: " + e.what());
  }
}

AssistivePlanning::~AssistivePlanning() = default;

int AssistivePlanning::Integrate(const RgbdFrame& frame, const KinematicData& measured) {
  const DepthImageView depth{frame.width(), frame.height(), frame.depth_m.data()};
  return map_->Insert(depth, frame.intrinsics, X_WC_, body_filter_.get(), &measured);
}

RigidTransform AssistivePlanning::GoalAbove(const Eigen::Vector3d& spot_W, double yaw, double height_m) const {
  RigidTransform X;
  // Tool axis (+z of the tool frame) down; its x (the jaws' opening direction) at `yaw`.
  X.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  X.translation = spot_W + Eigen::Vector3d(0, 0, height_m);
  return X;
}

double AssistivePlanning::ToolYaw(const RigidTransform& X_WT) {
  const Eigen::Vector3d x = X_WT.rotation.col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace marionette
