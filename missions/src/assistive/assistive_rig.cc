#include "assistive_rig.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/laser_sim/depth_noise.h"
#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/laser_sim/laser_spot_drawing.h"
#include "marionette/mujoco/camera_frame.h"
#include "marionette/perception/hsv_spot_detector.h"
#include "marionette/perception/image_io.h"
#include "marionette/render/offscreen_renderer.h"
#include "../common/run_until.h"

namespace marionette {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> RigColumns(const std::vector<std::string>& extra) {
  std::vector<std::string> c = {"spot_valid", "spot_x", "spot_y", "spot_z", "hit_x", "hit_y", "hit_z", "mode",
                                "executing", "tip_x", "tip_y", "tip_z", "tip_qw", "tip_qx", "tip_qy", "tip_qz",
                                "goal_x", "goal_y", "goal_z", "tip_vx", "tip_vy", "tip_vz", "tip_wz",
                                "gripper_q", "gripper_target", "gripper_effort"};
  c.insert(c.end(), extra.begin(), extra.end());
  return c;
}

planning::Shape GeomShape(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  planning::Shape shape;
  shape.size = Eigen::Vector3d(s[0], s[1], s[2]);
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: shape.type = planning::Shape::Type::kSphere; break;
    case mjGEOM_CAPSULE: shape.type = planning::Shape::Type::kCapsule; break;
    case mjGEOM_CYLINDER: shape.type = planning::Shape::Type::kCylinder; break;
    case mjGEOM_BOX: shape.type = planning::Shape::Type::kBox; break;
    default:  // meshes, ellipsoids: their bounding sphere
      shape.type = planning::Shape::Type::kSphere;
      shape.size = Eigen::Vector3d(m->geom_rbound[g], 0, 0);
  }
  return shape;
}

Eigen::Isometry3d GeomPose(const mjData* d, int g) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
  return X;
}

}  // namespace

AssistiveRig::AssistiveRig(const MissionOptions& options, const std::filesystem::path& world, AssistiveRigParams params)
    : options_(options), params_(std::move(params)) {
  if (!(params_.camera_rate_hz > 0) || !(params_.perception_latency_s >= 0))
    throw std::invalid_argument("AssistiveRig: camera_rate_hz > 0 and perception_latency_s >= 0 expected");
  const std::filesystem::path robot_dir = options.data_dir / "robots/assistive_arm";
  robot_ = std::make_unique<SimulatedRobot>(options.world.empty() ? world : options.world, robot_dir / "robot.yaml");
  config_ = LoadAssistiveConfig(robot_dir / "assistive.yaml");
  AssistivePlanningOptions po;
  po.seed = options.seed * 6151 + 3;
  planning_ = std::make_unique<AssistivePlanning>(*robot_, config_, po);
  rng_.seed(options.seed * 7727 + 5);
  const mjModel* m = robot_->sim().model();
  user_body_ = mj_name2id(m, mjOBJ_BODY, params_.user_body.c_str());
  if (user_body_ < 0) throw std::invalid_argument("AssistiveRig: the world has no body '" + params_.user_body + "'");
  // The laser on the user's head: PointingOperator's hand is the emitter.
  PointingOperatorParams pointer = params_.pointer;
  const int head = mj_name2id(m, mjOBJ_GEOM, "user_head");
  pointer.hand_W = Eigen::Vector3d(m->body_pos[3 * user_body_], m->body_pos[3 * user_body_ + 1], m->body_pos[3 * user_body_ + 2]) +
                   (head >= 0 ? Eigen::Vector3d(m->geom_pos[3 * head], m->geom_pos[3 * head + 1], m->geom_pos[3 * head + 2])
                              : Eigen::Vector3d(0, 0, 0.85)) +
                   params_.laser_on_head;
  laser_ = std::make_unique<PointingOperator>(pointer, options.seed * 104729 + 11);

  OffscreenRendererOptions render;
  render.buffer_width = std::max(params_.camera_width, 640);
  render.buffer_height = std::max(params_.camera_height, 480);
  renderer_ = std::make_unique<OffscreenRenderer>(m, render);
  if (options.detector == "nn") detector_ = std::make_unique<NnSpotDetector>(options.data_dir / "models/spotnet.pt");
  else if (options.detector == "hsv") detector_ = std::make_unique<HsvSpotDetector>();
  else throw std::invalid_argument("assistive missions: detector '" + options.detector + "' unknown; expected nn or hsv");
  body_filter_ = std::make_unique<RobotBodyFilter>(robot_->model(), robot_->BodyCapsules());
  SpotPipelineParams sp;
  // The spot is wanted on the table and what stands on it (world frame = R here).
  sp.tracker.crop_box_R = Eigen::AlignedBox3d(config_.octomap_crop_min_W, config_.octomap_crop_max_W);
  pipeline_ = std::make_unique<SpotPipeline>(sp, body_filter_.get());
  modes_ = std::make_unique<LaserModes>(config_.dwell, config_.keyboard);
  measured_ = std::make_unique<KinematicData>(robot_->model());

  // Clearance to the user: the arm's collision geoms against the user's geoms (simulator).
  std::vector<planning::Shape> arm, user;
  const int root = robot_->sim().BodyId(robot_->config().root_body);
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    bool on_arm = false;
    for (int x = b; x > 0; x = m->body_parentid[x]) on_arm |= x == root;
    if (on_arm && (m->geom_contype[g] || m->geom_conaffinity[g])) {
      arm_geoms_.push_back(g);
      arm.push_back(GeomShape(m, g));
    } else if (IsUserBody(m, b)) {
      user_geoms_.push_back(g);
      user.push_back(GeomShape(m, g));
    }
  }
  clearance_ = std::make_unique<planning::ShapeDistance>(arm, user);
  // Keep the arm off the user and the chair in the controller too; the table is touched on purpose.
  robot_->SetStaticObstacleAvoidance(true, {"table"});
  tool_site_ = robot_->sim().SiteId(config_.tool_site);
  gripper_actuator_ = mj_name2id(m, mjOBJ_ACTUATOR, robot_->config().gripper_joint.c_str());
  q_plan_.resize(planning_->arm_q().size());
  qd_plan_.resize(planning_->arm_q().size());
  row_.reserve(48);
}

AssistiveRig::~AssistiveRig() = default;

bool AssistiveRig::IsUserBody(const mjModel* m, int body) const {
  if (body == user_body_) return true;
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  const std::string prefix = params_.user_body + "_";
  return name && std::string(name).rfind(prefix, 0) == 0;
}

double AssistiveRig::time() const { return robot_->sim().time(); }

void AssistiveRig::Start(std::vector<std::string> extra_columns) {
  recorder_ = std::make_unique<MissionRecorder>(robot_.get(), options_, RigColumns(extra_columns));
  gripper_target_ = gripper_command_ = robot_->state().gripper_opening;
  next_frame_s_ = next_map_s_ = time();
}

void AssistiveRig::Perceive() {
  const double t = time();
  const mjModel* m = robot_->sim().model();
  const mjData* d = robot_->sim().data();
  renderer_->RenderCamera(d, config_.camera, params_.camera_width, params_.camera_height, true, &frame_);
  dot_W_.reset();
  const Eigen::Isometry3d X_WE = laser_->Pose(t);
  if (laser_->laser_on()) {
    if (const auto hit = CastLaser(m, d, X_WE, {}, user_body_)) {
      dot_W_ = hit->point_W;
      DrawLaserSpot(m, d, *hit, {}, {}, &frame_, &rng_);
    }
  }
  ApplyDepthNoise({}, &rng_, &frame_);
  const SpotDetection detection = detector_->Detect(RgbImageView{frame_.width(), frame_.height(), frame_.rgb.data()});
  ++frames_;
  detections_ += detection.detected;
  SpotFrame f;
  f.colour_stamp_s = f.depth_stamp_s = t;
  f.detection = detection;
  f.intrinsics = frame_.intrinsics;
  f.depth = DepthImageView{frame_.width(), frame_.height(), frame_.depth_m.data()};
  f.X_RC = planning_->X_WC();
  pending_.emplace_back(t + params_.perception_latency_s, pipeline_->Process(f, measured_.get()));
  if (t + 1e-9 >= next_map_s_) {
    planning_->Integrate(frame_, *measured_);
    next_map_s_ += 1.0 / config_.octomap_rate_hz;
    if (recorder_->drawing()) {
      map_boxes_.clear();
      for (const planning::OccupiedCell& c : planning_->map().OccupiedCells()) {
        if (c.center_W.z() < config_.table_height_m + 0.015) continue;  // the table top itself: drawn, it hides the rest
        SceneMarkers::Box b;
        b.centre_W = c.center_W;
        b.half_size_m = Eigen::Vector3d::Constant(0.45 * c.size_m);
        b.rgba = {0.35f, 0.55f, 0.95f, 0.25f};
        map_boxes_.push_back(b);
      }
    }
    // Monitoring: the rest of the executing path against the new map.
    if (executing_ && !planning_->planner().RemainderValid(plan_.trajectory, t, q_measured_)) {
      ++path_stops_;
      plan_messages_.push_back("t=" + std::to_string(t) + ": stopped, the octomap changed in the path's way");
      Stop();
    }
  }
}

void AssistiveRig::Deliver() {
  delivered_now_ = false;
  while (!pending_.empty() && pending_.front().first <= time() + 1e-9) {
    delivered_ = pending_.front().second;
    pending_.pop_front();
    delivered_now_ = true;
  }
}

void AssistiveRig::OpenInterval(const std::string& what) { commands_.push_back({what, time(), -1.0}); }

void AssistiveRig::CloseInterval(const std::string& what) {
  for (auto it = commands_.rbegin(); it != commands_.rend(); ++it)
    if (it->what == what && it->end_s < it->begin_s) {
      it->end_s = time();
      return;
    }
}

void AssistiveRig::Stop() {
  if (!executing_) return;
  executing_ = false;
  CloseInterval("environment");
}

void AssistiveRig::StartPlan(const Eigen::Vector3d& goal_W) {
  const RigidTransform X_WT = FramePose(*measured_, planning_->tool().link, planning_->tool().X_LP);
  // Holding something (the gripper told to close, its jaws stopped apart): it hangs below the tip.
  // A tall object (what reached down to the table at the grasp) is carried high enough to clear it.
  const bool holding = gripper_target_ < 0.5 && robot_->state().gripper_opening > 0.05;
  const double height =
      holding ? std::max(config_.carry_height_m, held_below_tip_m_ + config_.approach_height_m) : config_.approach_height_m;
  const RigidTransform goal = planning_->GoalAbove(goal_W, AssistivePlanning::ToolYaw(X_WT), height);
  Stop();
  // From where the controller's references are (the arm is at rest between commands).
  Eigen::VectorXd q_start = robot_->controller().q();
  plan_ = planning_->planner().PlanToPose(q_start, goal, time());
  ++plans_;
  plan_ms_.push_back(plan_.total_ms);
  if (!plan_.solved()) {
    ++plan_failures_;
    plan_messages_.push_back("t=" + std::to_string(time()) + ": " + planning::ToString(plan_.status) + ": " + plan_.message);
    return;
  }
  KinematicData kd(robot_->model());  // the tool at the planned goal, for the log and the drawings
  ForwardKinematics(robot_->model(), plan_.q_goal, &kd);
  plan_goal_W_ = FramePose(kd, planning_->tool().link, planning_->tool().X_LP).translation;
  // The tool's path along the plan (joint-space segments, 4 points each), for the drawings.
  path_W_.clear();
  if (recorder_->drawing()) {
    const std::vector<Eigen::VectorXd>& w = plan_.trajectory.waypoints();
    Eigen::VectorXd q = q_start;
    for (std::size_t i = 0; i < w.size(); ++i)
      for (int k = (i == 0 ? 4 : 1); k <= 4; ++k) {
        const Eigen::VectorXd qa = i == 0 ? w[0] : Eigen::VectorXd(w[i - 1] + (w[i] - w[i - 1]) * (k / 4.0));
        for (std::size_t j = 0; j < planning_->arm_q().size(); ++j) q[planning_->arm_q()[j]] = qa[j];
        ForwardKinematics(robot_->model(), q, &kd);
        path_W_.push_back(FramePose(kd, planning_->tool().link, planning_->tool().X_LP).translation);
      }
  }
  executing_ = true;
  yaw_pivot_T_.setZero();
  OpenInterval("environment");
}

void AssistiveRig::Act() {
  const double t = time();
  // The modes see a spot when the camera delivered one this cycle (the tracker's estimate of an
  // accepted detection); between frames and after a miss, none: they bridge short gaps
  // themselves (lost_after_s), and a spot that left does not linger as the tracker's hold.
  const Eigen::Vector3d p = delivered_.p_R;
  last_ = modes_->Update(t, delivered_now_ && delivered_.valid && delivered_.fresh ? &p : nullptr);
  if (last_.dwell.type == DwellEventType::kGoal) {
    ++dwell_goals_;
    StartPlan(last_.dwell.goal);
  } else if (last_.dwell.type == DwellEventType::kCancel) {
    ++cancels_;
    Stop();
  }
  const KeyboardCommand& k = last_.keyboard;
  if (k.button != last_button_) {
    if (last_button_ >= 0) CloseInterval(config_.keyboard.buttons[last_button_].name);
    if (k.button >= 0) {
      ++keyboard_presses_;
      OpenInterval(config_.keyboard.buttons[k.button].name);
      Stop();  // the user takes over
    }
    last_button_ = k.button;
    keyboard_at_limit_ = false;
  }
  if (k.gripper > 0) gripper_target_ = 1.0, grip_holding_ = false;
  if (k.gripper < 0) gripper_target_ = 0.0, grip_holding_ = false;

  WholeBodyController& c = robot_->controller();
  const std::vector<int>& arm_q = planning_->arm_q();
  const double opening = robot_->state().gripper_opening;  // measured
  if (executing_) {
    plan_.trajectory.Sample(t, q_plan_, qd_plan_);
    double worst = 0.0;
    for (std::size_t j = 0; j < arm_q.size(); ++j) {
      const double error = q_plan_[j] - c.q()[arm_q[j]];
      worst = std::max(worst, std::abs(error));
      c.PrescribeJointVelocity(arm_q[j], qd_plan_[j] + params_.tracking_gain * error);
    }
    if (t >= plan_.trajectory.end_s() && worst < params_.arrival_tolerance_rad) {
      ++goals_reached_;
      modes_->dwell().GoalReached();
      Stop();
    }
  }
  // Closed on something, the tool also holds its height (see ToolTask).
  if (!executing_) {
    const bool moving = k.button >= 0 && (k.linear_T.squaredNorm() > 0 || k.yaw_rate != 0) && !KeyboardAtLimit(arm_q);
    if (moving || grip_holding_) ToolTask(moving ? &k : nullptr);
  }
  if (executing_ || !grip_holding_) height_hold_ = false;
  // Closing: hold a gentle squeeze once the jaws have stalled on something (measured opening).
  if (gripper_target_ < 0.5 && !grip_holding_) {
    // Stalled: the opening stays within 5 mrad for grip_stall_s while the command is well below it.
    if (std::abs(opening - grip_last_opening_) > 0.005 || opening < 0.05 || gripper_command_ > opening - 0.1)
      grip_last_opening_ = opening, grip_still_since_ = t;
    if (t - grip_still_since_ >= params_.grip_stall_s) {
      grip_holding_ = true;
      // What they hold is midway between the jaws: the keyboard's yaw turns about it.
      yaw_pivot_T_ = Eigen::Vector3d(0.5 * (params_.jaw_hinge_from_tip_m - params_.yaw_pivot_above_tip_m) * std::tan(opening),
                                     0.0, -params_.yaw_pivot_above_tip_m);
      const RigidTransform X_WT = FramePose(*measured_, planning_->tool().link, planning_->tool().X_LP);
      held_below_tip_m_ = std::max(0.0, X_WT.translation.z() - config_.table_height_m);
      gripper_command_ = std::max(0.0, opening - params_.grip_squeeze);
    }
  }
  if (grip_holding_) {
    // A steady squeeze: the command stays grip_squeeze under the jaws however the object gives.
    gripper_command_ = std::max(0.0, opening - params_.grip_squeeze);
  } else {
    const double step = params_.gripper_rate * robot_->dt();
    gripper_command_ += std::clamp(gripper_target_ - gripper_command_, -step, step);
  }
  robot_->command().gripper_opening = gripper_command_;
}

void AssistiveRig::ToolTask(const KeyboardCommand* k) {
  // Keyboard motion (k): the tool's velocity in the table frame (the world's axes here), yaw about
  // the tool axis; the orientation otherwise held. The yaw turns about what the jaws hold (set at
  // the grasp); open, about where they last held it until the tool moves (a regrasp turns around
  // what it let go of), or else about the tool's own axis.
  WholeBodyController& c = robot_->controller();
  const LinkFrame& tool = planning_->tool();
  const RigidTransform X = FramePose(c.data(), tool.link, tool.X_LP);  // the reference
  if (k != nullptr && !grip_holding_ && k->linear_T.squaredNorm() > 0) yaw_pivot_T_.setZero();
  const Eigen::Vector3d omega = (k != nullptr ? k->yaw_rate : 0.0) * X.rotation.col(2);
  Eigen::Vector3d v = (k != nullptr ? k->linear_T : Eigen::Vector3d::Zero()) + omega.cross(-(X.rotation * yaw_pivot_T_));
  if (grip_holding_) {
    // Holding something, the tool keeps the height it had when the jaws stalled on it (plus what
    // the keyboard commands since) against what the squeeze and the load push: a joint-impedance
    // arm yields another ~1.5 cm to the wedge of a beak's jaws on a cap held down while it turns.
    // A bounded integral of the measured height's error moves the reference. (Held from the start
    // of the close instead, it presses the jaws down on a standing bottle and they push it over.)
    const double z = FramePose(*measured_, tool.link, tool.X_LP).translation.z();
    if (!height_hold_) height_hold_ = true, hold_z_ = z, hold_reference_z_ = X.translation.z(), hold_offset_z_ = 0.0;
    const double dt = robot_->dt();
    hold_z_ += v.z() * dt;
    hold_reference_z_ += v.z() * dt;
    hold_offset_z_ = std::clamp(hold_offset_z_ + params_.height_hold_ki * dt * (hold_z_ - z), -params_.height_hold_max_m,
                                params_.height_hold_max_m);
    v.z() += params_.height_hold_gain * (hold_reference_z_ + hold_offset_z_ - X.translation.z());
  }
  CartesianTask task;
  task.link = tool.link;
  task.p_LP = tool.X_LP.translation;
  task.velocity.head<3>() = v;
  task.velocity.tail<3>() = omega;
  c.ik().AddTask(task);
}

bool AssistiveRig::KeyboardAtLimit(const std::vector<int>& arm_q) {
  if (keyboard_at_limit_) return true;
  // Moving (the last solution) towards a limit that is within the guard: stop this press.
  const WholeBodyController& c = robot_->controller();
  const KinematicModel& model = robot_->model();
  for (const int i : arm_q) {
    const JointLimits& limits = model.joint(model.movable_joints()[i]).limits;
    const double qd = c.qdot()[i], q = c.q()[i];
    constexpr double kMoving = 0.02;  // rad/s: not a hold's residue
    if ((qd > kMoving && q > limits.upper - params_.keyboard_limit_guard_rad) ||
        (qd < -kMoving && q < limits.lower + params_.keyboard_limit_guard_rad)) {
      keyboard_at_limit_ = true;
      ++keyboard_limit_stops_;
      return true;
    }
  }
  return false;
}

void AssistiveRig::DrawMarkers() {
  // What the robot side knows, drawn into the video and the viewer: the spot it tracks (red), the
  // goal it plans to (green), the planned tool path (blue), the octomap's occupied cells above
  // the table top.
  SceneMarkers m;
  if (delivered_.valid) m.spheres.push_back({delivered_.p_R, 0.015, {1.0f, 0.1f, 0.1f, 0.9f}});
  if (executing_) {
    m.spheres.push_back({plan_goal_W_, 0.02, {0.1f, 0.9f, 0.2f, 0.9f}});
    for (std::size_t i = 1; i < path_W_.size(); ++i) m.segments.push_back({path_W_[i - 1], path_W_[i], 0.006, {0.1f, 0.4f, 1.0f, 0.9f}});
  }
  m.boxes = map_boxes_;
  recorder_->SetMarkers(std::move(m));
}

void AssistiveRig::MeasureClearance() {
  const mjData* d = robot_->sim().data();
  std::vector<Eigen::Isometry3d> a, b;
  a.reserve(arm_geoms_.size());
  b.reserve(user_geoms_.size());
  for (int g : arm_geoms_) a.push_back(GeomPose(d, g));
  for (int g : user_geoms_) b.push_back(GeomPose(d, g));
  min_user_clearance_ = std::min(min_user_clearance_, clearance_->Min(a, b));
}

bool AssistiveRig::Cycle(const std::vector<double>& extra) {
  robot_->BeginCycle();
  const double t = time();
  robot_->MeasuredConfiguration(&q_measured_);
  ForwardKinematics(robot_->model(), q_measured_, measured_.get());
  if (t + 1e-9 >= next_frame_s_) {
    Perceive();
    next_frame_s_ += 1.0 / params_.camera_rate_hz;
    if (recorder_->drawing()) DrawMarkers();
  }
  Deliver();
  Act();
  robot_->EndCycle();
  if (std::llround(t * 1000) % 10 == 0) MeasureClearance();
  if (cycle_hook_) cycle_hook_();
  if (recorder_->RowDue()) {
    row_ = Row();
    const std::vector<double> more = extra_values_ ? extra_values_() : extra;
    row_.insert(row_.end(), more.begin(), more.end());
  }
  return recorder_->AfterCycle(row_);
}

bool AssistiveRig::RunUntil(double seconds, const std::function<bool()>& done, const std::vector<double>* extra) {
  return RunRigUntil(*this, seconds, done, extra);
}

std::optional<Eigen::Vector3d> AssistiveRig::LaserDot() const { return dot_W_; }

Eigen::Vector3d AssistiveRig::TipPosition() const {
  const int id = tool_site_;
  return Eigen::Map<const Eigen::Vector3d>(robot_->sim().data()->site_xpos + 3 * id);
}

Eigen::Vector3d AssistiveRig::GapCentre() const { return ToolPoint(params_.gap_T); }

Eigen::Vector3d AssistiveRig::ToolPoint(const Eigen::Vector3d& p_T) const {
  const int id = tool_site_;
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(robot_->sim().data()->site_xmat + 9 * id);
  return TipPosition() + R * p_T;
}

double AssistiveRig::TipYaw() const {
  const int id = tool_site_;
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(robot_->sim().data()->site_xmat + 9 * id);
  return std::atan2(R(1, 0), R(0, 0));
}

double AssistiveRig::GripperOpening() const { return robot_->state().gripper_opening; }

std::vector<double> AssistiveRig::Row() {
  const SpotEstimate& s = delivered_;
  std::vector<double> r = {double(s.valid), s.valid ? s.p_R.x() : kNaN, s.valid ? s.p_R.y() : kNaN, s.valid ? s.p_R.z() : kNaN};
  for (int k = 0; k < 3; ++k) r.push_back(dot_W_ ? (*dot_W_)[k] : kNaN);
  r.push_back(static_cast<double>(last_.mode));
  r.push_back(executing_);
  const int id = tool_site_;
  const mjData* d = robot_->sim().data();
  const Eigen::Vector3d p = TipPosition();
  r.insert(r.end(), {p.x(), p.y(), p.z()});
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * id);
  const Eigen::Quaterniond q{Eigen::Matrix3d(R)};
  r.insert(r.end(), {q.w(), q.x(), q.y(), q.z()});
  if (executing_ && plan_.solved()) {
    r.insert(r.end(), {plan_goal_W_.x(), plan_goal_W_.y(), plan_goal_W_.z()});
  } else {
    r.insert(r.end(), {kNaN, kNaN, kNaN});
  }
  // Tool velocity as the thesis plots it: differentiated from the sensed joint positions (the
  // tool pose by forward kinematics), smoothed by a moving average (exponential, ~50 ms).
  const LinkFrame& tool = planning_->tool();
  const RigidTransform X = FramePose(*measured_, tool.link, tool.X_LP);
  const double yaw = AssistivePlanning::ToolYaw(X), now = time();
  if (velocity_time_ >= 0 && now > velocity_time_) {
    const double dt = now - velocity_time_, alpha = std::min(1.0, dt / 0.05);
    const Eigen::Vector3d v = (X.translation - velocity_p_) / dt;
    const double wz = std::remainder(yaw - velocity_yaw_, 2 * M_PI) / dt;
    velocity_filtered_.head<3>() += alpha * (v - velocity_filtered_.head<3>());
    velocity_filtered_[3] += alpha * (wz - velocity_filtered_[3]);
  }
  velocity_time_ = now;
  velocity_p_ = X.translation;
  velocity_yaw_ = yaw;
  r.insert(r.end(), {velocity_filtered_[0], velocity_filtered_[1], velocity_filtered_[2], velocity_filtered_[3]});
  r.push_back(robot_->state().gripper_opening);
  r.push_back(gripper_target_);
  r.push_back(gripper_actuator_ >= 0 ? d->actuator_force[gripper_actuator_] : kNaN);
  return r;
}

void AssistiveRig::AddAssistiveSummary(nlohmann::json* summary) const {
  nlohmann::json& s = *summary;
  s["dwell_goals"] = dwell_goals_;
  s["dwell_cancels"] = cancels_;
  s["goals_reached"] = goals_reached_;
  s["keyboard_presses"] = keyboard_presses_;
  s["plans"] = plans_;
  std::vector<double> ms = plan_ms_;
  std::sort(ms.begin(), ms.end());
  s["plan_time_ms_median"] = ms.empty() ? nlohmann::json(nullptr) : nlohmann::json(ms[ms.size() / 2]);
  s["plan_failures"] = plan_failures_;
  s["path_stops"] = path_stops_;
  s["keyboard_limit_stops"] = keyboard_limit_stops_;
  s["plan_log"] = plan_messages_;
  s["min_user_clearance_m"] = min_user_clearance_;
  s["camera_frames"] = frames_;
  s["detections_per_s"] = frames_ > 0 ? detections_ / std::max(1e-9, time()) : 0.0;
  s["octomap_cells"] = planning_->map().occupied_leaves();
  s["planner"] = config_.planner;
  s["perception"] = options_.detector;
}

void AssistiveRig::SaveCameraImage(const std::filesystem::path& png) const {
  if (frame_.rgb.empty()) return;
  RgbImage image;
  image.width = frame_.width();
  image.height = frame_.height();
  image.rgb = frame_.rgb;
  WriteRgbImage(png, image);
}

std::vector<ShadedInterval> AssistiveRig::Shading(const std::string& prefix) const {
  std::vector<ShadedInterval> out;
  for (const CommandInterval& c : commands_) {
    if (!prefix.empty() && c.what.rfind(prefix, 0) != 0) continue;
    out.push_back({c.begin_s, c.end_s < c.begin_s ? time() : c.end_s, c.what, "", 0.18});
  }
  return out;
}

}  // namespace marionette
