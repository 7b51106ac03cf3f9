#include "marionette/missions/laser_rig.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <random>
#include <stdexcept>

#include "marionette/bt_xml/bt_xml.h"
#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/tree.h"
#include "marionette/core/locomanip/action_nodes.h"
#include "marionette/core/locomanip/whole_body_mapping.h"
#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/laser_sim/depth_noise.h"
#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/laser_sim/laser_spot_drawing.h"
#include "marionette/perception/hsv_spot_detector.h"
#include "marionette/perception/image_io.h"
#include "marionette/mujoco/camera_frame.h"
#include "marionette/render/offscreen_renderer.h"
#include "../common/run_until.h"

namespace marionette {
namespace {

using locomanip::Capability;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A capability responds to a moved spot once its command changed by this much (m/s, rad/s).
constexpr double kResponseThreshold = 0.01;
constexpr double kResponseWindow_s = 3.0;
constexpr double kMovedDistance = 0.02;  // m the aim must move before the response clock starts

std::vector<std::string> RigColumns(const std::vector<std::string>& extra) {
  std::vector<std::string> c = {"spot_valid", "spot_x", "spot_y", "spot_z", "laser_on", "hit_x", "hit_y", "hit_z",
                                "spot_in_image", "detected", "confidence"};
  for (int k = 0; k < locomanip::kNumCapabilities; ++k)
    c.push_back(std::string(locomanip::ToString(static_cast<Capability>(k))) + "_active");
  const char* cmd[] = {"left_arm_vx", "left_arm_vy", "left_arm_vz", "right_arm_vx", "right_arm_vy", "right_arm_vz",
                       "base_vx", "base_vy", "base_wz", "squat_rate", "gaze_rate", "gripper_rate",
                       "left_ee_x", "left_ee_y", "left_ee_z", "right_ee_x", "right_ee_y", "right_ee_z",
                       "pelvis_x", "pelvis_y", "pelvis_z_w", "head_pitch"};
  c.insert(c.end(), std::begin(cmd), std::end(cmd));
  c.insert(c.end(), extra.begin(), extra.end());
  return c;
}

}  // namespace

// Goal frames: the tracked laser spot and the robot's sites, from the robot's own estimates.
class LaserRig::Frames final : public locomanip::FrameSource {
 public:
  explicit Frames(LaserRig* rig) : rig_(rig) {}
  int Find(std::string_view name) const override {
    if (name == "laser_spot") return 0;
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return static_cast<int>(i) + 1;
    try {
      sites_.push_back(rig_->robot_->SiteFrame(std::string(name)));
    } catch (const std::exception&) {
      return -1;
    }
    names_.emplace_back(name);
    return static_cast<int>(names_.size());
  }
  bool PoseInWorld(int id, Eigen::Isometry3d* X_WF) const override {
    if (id == 0) {
      const SpotEstimate& s = delivered;
      if (!s.valid) return false;
      *X_WF = Eigen::Isometry3d::Identity();
      X_WF->translation() = s.p_R;
      return true;
    }
    if (id < 1 || id > static_cast<int>(sites_.size())) return false;
    const LinkFrame& f = sites_[id - 1];
    *X_WF = ToIsometry(FramePose(*measured, f.link, f.X_LP));
    return true;
  }
  SpotEstimate delivered;                 // what the perception has delivered so far
  const KinematicData* measured = nullptr;  // measured kinematics of this cycle

 private:
  LaserRig* rig_;
  mutable std::vector<std::string> names_;
  mutable std::vector<LinkFrame> sites_;
};

struct LaserRig::Impl {
  std::unique_ptr<OffscreenRenderer> renderer;
  std::unique_ptr<SpotDetector> detector;
  RgbdFrame frame;
  std::mt19937_64 rng;
  bt::Factory factory;
  bt::ManualClock clock;
  bt::Tree tree;
  bool tree_done = false;
  std::string tree_status = "running";
  std::unique_ptr<locomanip::WholeBodyMapping> mapping;
  std::unique_ptr<KinematicData> measured;
  Eigen::VectorXd q_measured;
  LinkFrame camera, squat, ee[2];
  int head_pitch_io = -1;
  int operator_body = -1;
  double gripper_opening = 1.0;
  // Perception results waiting for their delivery time.
  std::deque<std::pair<double, SpotEstimate>> pending;
  std::optional<LaserHit> last_hit;
  std::optional<DrawnSpot> drawn;  // the spot as it appears in the image (simulator truth)
  long visible_frames = 0, detected_visible = 0, detected_invisible = 0;
  SpotDetection last_detection;
  long frames = 0, detections = 0, accepted = 0, lost_events = 0;
  bool was_valid = false;
  std::vector<double> detector_ms;
  // Response latency: commands when the spot was moved, and the samples.
  double moved_at_s = -1.0;
  bool move_pending = false;
  Eigen::Vector3d aim_at_move = Eigen::Vector3d::Zero();
  std::array<Eigen::Matrix<double, 7, 1>, locomanip::kNumCapabilities> command_at_move;
  std::vector<double> latency_ms;
  std::map<std::string, double> active_s;
};

LaserRig::LaserRig(const MissionOptions& options, const std::filesystem::path& world, LaserRigParams params,
                   std::vector<std::string> extra_columns)
    : options_(options), params_(std::move(params)), extra_columns_(std::move(extra_columns)), impl_(std::make_unique<Impl>()) {
  if (!(params_.camera_rate_hz > 0) || !(params_.tree_period_s > 0) || !(params_.perception_latency_s >= 0))
    throw std::invalid_argument("LaserRig: camera_rate_hz > 0, tree_period_s > 0, perception_latency_s >= 0 expected");
  if (!options.tree.empty()) params_.tree = options.tree;
  params_.detector = options.detector;
  robot_ = std::make_unique<SimulatedRobot>(options.world.empty() ? world : options.world,
                                            options.data_dir / "robots/centauro_like/robot.yaml");
  pointer_ = std::make_unique<PointingOperator>(params_.pointer, options.seed * 104729 + 7);
  impl_->rng.seed(options.seed * 7727 + 3);
  OffscreenRendererOptions render;
  render.buffer_width = std::max(params_.camera_width, 640);
  render.buffer_height = std::max(params_.camera_height, 480);
  impl_->renderer = std::make_unique<OffscreenRenderer>(robot_->sim().model(), render);
  if (params_.detector == "nn") {
    impl_->detector = std::make_unique<NnSpotDetector>(options.data_dir / "models/spotnet.pt");
  } else if (params_.detector == "hsv") {
    impl_->detector = std::make_unique<HsvSpotDetector>();
  } else {
    throw std::invalid_argument("laser missions: detector '" + params_.detector + "' unknown; expected nn or hsv");
  }
  body_filter_ = std::make_unique<RobotBodyFilter>(robot_->model(), robot_->BodyCapsules());
  pipeline_ = std::make_unique<SpotPipeline>(params_.perception, body_filter_.get());
  frames_ = std::make_unique<Frames>(this);
  impl_->measured = std::make_unique<KinematicData>(robot_->model());
  frames_->measured = impl_->measured.get();
  params_.controller.dt = params_.tree_period_s;
  controller_ = std::make_unique<locomanip::CapabilityController>(params_.controller, frames_.get());
  impl_->camera = robot_->SiteFrame(params_.camera_site);
  impl_->squat = robot_->SiteFrame(params_.squat_site);
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) impl_->ee[s] = robot_->SiteFrame(robot_->config().end_effectors.at(sides[s]).site);

  // Which joints each capability drives, from the robot model.
  const KinematicModel& model = robot_->model();
  locomanip::WholeBodyMap map;
  map.base_q = robot_->controller().params().base_q;
  map.pelvis_q = model.QIndex("pelvis_z");
  map.head_pitch_q = model.QIndex("head_pitch");
  for (const std::string& j : params_.held_joints) {
    const int q = model.QIndex(j);
    if (q < 0) throw std::invalid_argument("laser missions: held joint '" + j + "' is not in the robot model");
    map.held_q.push_back(q);
  }
  for (int s = 0; s < 2; ++s) {
    const std::string prefix = s == 0 ? "j_arm1_" : "j_arm2_";
    for (int k = 1; k <= 7; ++k) map.arm_q[s].push_back(model.QIndex(prefix + std::to_string(k)));
    map.ee_link[s] = impl_->ee[s].link;
    map.p_LE[s] = impl_->ee[s].X_LP.translation;
  }
  impl_->mapping = std::make_unique<locomanip::WholeBodyMapping>(model, map);
  if (!params_.operator_body.empty() && mj_name2id(robot_->sim().model(), mjOBJ_BODY, params_.operator_body.c_str()) >= 0)
    impl_->operator_body = robot_->sim().BodyId(params_.operator_body);
  const auto& io_names = robot_->io().joint_names();
  for (std::size_t i = 0; i < io_names.size(); ++i)
    if (io_names[i] == "head_pitch") impl_->head_pitch_io = static_cast<int>(i);
  row_.reserve(64);
}

LaserRig::~LaserRig() {
  // The tree's nodes reference the controller and its observer the intervals: halt and destroy
  // it while they exist.
  if (impl_) impl_->tree.HaltTree();
  impl_.reset();
}

double LaserRig::time() const { return robot_->sim().time(); }

void LaserRig::Start() {
  locomanip::RegisterLocomanipNodes(impl_->factory, *controller_);
  bt::TreeOptions tree_options;
  tree_options.clock = &impl_->clock;
  impl_->tree = bt_xml::LoadTree(params_.tree, impl_->factory, tree_options);
  impl_->tree.root_blackboard()->Set("user_request", std::string("none"));
  impl_->tree.AddStatusObserver([this](std::chrono::nanoseconds, const bt::TreeNode& node, bt::NodeStatus previous,
                                       bt::NodeStatus next) {
    if (node.type() != bt::NodeType::kAction) return;
    const std::string name = node.name().empty() ? node.registration_id() : node.name();
    if (next == bt::NodeStatus::kRunning && previous != bt::NodeStatus::kRunning) {
      // A tracking action that succeeds and is restarted by the tree the next tick is one
      // activity: the interval goes on.
      for (auto it = intervals_.rbegin(); it != intervals_.rend(); ++it) {
        if (it->node != name) continue;
        if (it->end_s >= it->begin_s && time() - it->end_s <= 1.5 * params_.tree_period_s) {
          impl_->active_s[name] -= it->end_s - it->begin_s;
          it->end_s = -1.0;
          return;
        }
        break;
      }
      intervals_.push_back({name, time(), -1.0});
    } else if (previous == bt::NodeStatus::kRunning && next != bt::NodeStatus::kRunning) {
      for (auto it = intervals_.rbegin(); it != intervals_.rend(); ++it)
        if (it->node == name && it->end_s < it->begin_s) {
          it->end_s = time();
          impl_->active_s[name] += it->end_s - it->begin_s;
          break;
        }
    }
  });
  recorder_ = std::make_unique<MissionRecorder>(robot_.get(), options_, RigColumns(extra_columns_));
  impl_->gripper_opening = robot_->state().gripper_opening;
  next_frame_s_ = time();
  next_tick_s_ = time();
}

std::string LaserRig::UserRequest() const {
  const auto v = impl_->tree.root_blackboard()->Get<std::string>("user_request");
  return v ? *v : std::string();
}

void LaserRig::SetUserRequest(const std::string& request) {
  impl_->tree.root_blackboard()->Set("user_request", request);
}

void LaserRig::MarkSpotMoved() {
  impl_->moved_at_s = -1.0;
  impl_->move_pending = true;
  impl_->aim_at_move = pointer_->AimPoint(time());
  for (int k = 0; k < locomanip::kNumCapabilities; ++k) {
    const locomanip::CapabilityCommand& c = controller_->Command(static_cast<Capability>(k));
    impl_->command_at_move[k] << c.twist_B, c.rate;
  }
}

void LaserRig::Perceive() {
  Impl& I = *impl_;
  const double t = time();
  I.renderer->RenderCamera(robot_->sim().data(), params_.camera, params_.camera_width, params_.camera_height, true, &I.frame);
  I.last_hit.reset();
  I.drawn.reset();
  if (pointer_->laser_on()) {
    I.last_hit = CastLaser(robot_->sim().model(), robot_->sim().data(), pointer_->Pose(t), {}, I.operator_body);
    if (I.last_hit) {
      I.drawn = DrawLaserSpot(robot_->sim().model(), robot_->sim().data(), *I.last_hit, {}, {}, &I.frame, &I.rng);
    }
  } else {
    pointer_->Pose(t);  // the tremor keeps its time
  }
  ApplyDepthNoise({}, &I.rng, &I.frame);
  const auto start = std::chrono::steady_clock::now();
  I.last_detection = I.detector->Detect(RgbImageView{I.frame.width(), I.frame.height(), I.frame.rgb.data()});
  I.detector_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  ++I.frames;
  I.detections += I.last_detection.detected;
  // Detector quality in this run (simulator truth; for the report only).
  const bool visible = I.drawn && I.drawn->contrast >= kMinVisibleSpotContrast;
  I.visible_frames += visible;
  if (I.last_detection.detected) {
    const bool on_spot = visible && std::hypot(I.last_detection.u - I.drawn->pixel.x(), I.last_detection.v - I.drawn->pixel.y()) < 10.0;
    I.detected_visible += on_spot;
    I.detected_invisible += !on_spot;
  }
  // The camera's pose from the robot's own kinematics (measured joints), not the simulator's.
  SpotFrame f;
  f.colour_stamp_s = f.depth_stamp_s = t;
  f.detection = I.last_detection;
  f.intrinsics = I.frame.intrinsics;
  f.depth = DepthImageView{I.frame.width(), I.frame.height(), I.frame.depth_m.data()};
  f.X_RC = OpticalFromMujocoCamera(ToIsometry(FramePose(*I.measured, I.camera.link, I.camera.X_LP)));
  const SpotEstimate& e = pipeline_->Process(f, I.measured.get());
  I.accepted += e.fresh;
  I.pending.emplace_back(t + params_.perception_latency_s, e);
}

void LaserRig::DeliverPerception() {
  Impl& I = *impl_;
  while (!I.pending.empty() && I.pending.front().first <= time() + 1e-9) {
    frames_->delivered = I.pending.front().second;
    I.pending.pop_front();
    if (I.was_valid && !frames_->delivered.valid) ++I.lost_events;
    I.was_valid = frames_->delivered.valid;
  }
}

void LaserRig::Snapshot(locomanip::RobotSnapshot* s) const {
  const Impl& I = *impl_;
  const RobotState& state = robot_->state();
  s->X_WB = Eigen::Isometry3d::Identity();
  s->X_WB.translation() = Eigen::Vector3d(state.base_pose.x(), state.base_pose.y(), 0.0);
  s->X_WB.linear() = Eigen::AngleAxisd(state.base_pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d X_BW = s->X_WB.inverse();
  for (int k = 0; k < 2; ++k) s->X_BE[k] = X_BW * ToIsometry(FramePose(*I.measured, I.ee[k].link, I.ee[k].X_LP));
  s->squat_height_B = (X_BW * ToIsometry(FramePose(*I.measured, I.squat.link, I.squat.X_LP))).translation().z();
  s->X_BC = X_BW * OpticalFromMujocoCamera(ToIsometry(FramePose(*I.measured, I.camera.link, I.camera.X_LP)));
  // One gripper (right): its opening and whether the fingers are stopped by an object.
  s->gripper_opening = {1.0, state.gripper_opening};
  s->gripper_stalled = {false, state.gripper_opening - I.gripper_opening > 0.1};
}

void LaserRig::TickTree() {
  Impl& I = *impl_;
  I.clock.Set(std::chrono::nanoseconds(static_cast<long long>(std::llround(time() * 1e9))));
  if (!I.tree_done) {
    const bt::NodeStatus status = I.tree.TickOnce();
    if (status == bt::NodeStatus::kSuccess || status == bt::NodeStatus::kFailure) {
      I.tree_done = true;
      I.tree_status = status == bt::NodeStatus::kSuccess ? "success" : "failure";
    }
  }
  locomanip::RobotSnapshot snapshot;
  Snapshot(&snapshot);
  controller_->Update(snapshot);
  TrackResponse();
}

void LaserRig::TrackResponse() {
  Impl& I = *impl_;
  // The clock starts once the spot (the person's aim) has really moved 2 cm.
  if (I.move_pending && (pointer_->AimPoint(time()) - I.aim_at_move).norm() >= kMovedDistance) {
    I.move_pending = false;
    I.moved_at_s = time();
  }
  if (I.moved_at_s < 0) return;
  if (time() - I.moved_at_s > kResponseWindow_s) {
    I.moved_at_s = -1.0;  // no response (e.g. the spot moved outside every workspace)
    return;
  }
  for (int k = 0; k < locomanip::kNumCapabilities; ++k) {
    const locomanip::CapabilityCommand& c = controller_->Command(static_cast<Capability>(k));
    Eigen::Matrix<double, 7, 1> now;
    now << c.twist_B, c.rate;
    if ((now - I.command_at_move[k]).cwiseAbs().maxCoeff() > kResponseThreshold) {
      I.latency_ms.push_back(1000.0 * (time() - I.moved_at_s));
      I.moved_at_s = -1.0;
      return;
    }
  }
}

bool LaserRig::Cycle(const std::vector<double>& extra) {
  Impl& I = *impl_;
  robot_->BeginCycle();
  const double t = time();
  const bool frame_due = t + 1e-9 >= next_frame_s_, tick_due = t + 1e-9 >= next_tick_s_;
  // The measured kinematics are read by the perception and the tree/controller only.
  if (frame_due || tick_due) {
    robot_->MeasuredConfiguration(&I.q_measured);
    ForwardKinematics(robot_->model(), I.q_measured, I.measured.get());
  }
  if (frame_due) {
    Perceive();
    next_frame_s_ += 1.0 / params_.camera_rate_hz;
  }
  DeliverPerception();
  if (tick_due) {
    TickTree();
    next_tick_s_ += params_.tree_period_s;
  }
  I.mapping->Apply(*controller_, robot_->state().base_pose.z(), &robot_->controller());
  // Gripper: the controller's opening rate integrated into the opening reference.
  const locomanip::CapabilityCommand& g = controller_->Command(Capability::kRightGripper);
  if (g.active) I.gripper_opening = std::clamp(I.gripper_opening + g.rate * robot_->dt(), 0.0, 1.0);
  robot_->command().gripper_opening = I.gripper_opening;
  robot_->EndCycle();
  if (cycle_hook_) cycle_hook_();
  if (recorder_->RowDue()) {
    row_ = Row();
    row_.insert(row_.end(), extra.begin(), extra.end());
  }
  return recorder_->AfterCycle(row_);
}

bool LaserRig::RunUntil(double seconds, const std::function<bool()>& done, const std::vector<double>* extra) {
  return RunRigUntil(*this, seconds, done, extra);
}

std::optional<Eigen::Vector3d> LaserRig::LaserDot() const {
  if (!impl_->last_hit) return std::nullopt;
  return impl_->last_hit->point_W;
}

Eigen::Vector3d LaserRig::SitePosition(const std::string& site) const {
  const int id = robot_->sim().SiteId(site);
  return Eigen::Map<const Eigen::Vector3d>(robot_->sim().data()->site_xpos + 3 * id);
}

std::vector<double> LaserRig::Row() const {
  const Impl& I = *impl_;
  const SpotEstimate& s = frames_->delivered;
  std::vector<double> r = {double(s.valid), s.valid ? s.p_R.x() : kNaN, s.valid ? s.p_R.y() : kNaN,
                           s.valid ? s.p_R.z() : kNaN, double(pointer_->laser_on())};
  for (int k = 0; k < 3; ++k) r.push_back(I.last_hit ? I.last_hit->point_W[k] : kNaN);
  r.push_back(I.drawn && I.drawn->contrast >= kMinVisibleSpotContrast);
  r.push_back(I.last_detection.detected);
  r.push_back(I.last_detection.confidence);
  for (int k = 0; k < locomanip::kNumCapabilities; ++k) r.push_back(controller_->Command(static_cast<Capability>(k)).active);
  const auto& la = controller_->Command(Capability::kLeftArm);
  const auto& ra = controller_->Command(Capability::kRightArm);
  const auto& bp = controller_->Command(Capability::kBasePlanar);
  const auto& by = controller_->Command(Capability::kBaseYaw);
  const auto& base = bp.active ? bp : by;
  for (int k = 0; k < 3; ++k) r.push_back(la.twist_B[k]);
  for (int k = 0; k < 3; ++k) r.push_back(ra.twist_B[k]);
  r.push_back(base.twist_B[0]);
  r.push_back(base.twist_B[1]);
  r.push_back(base.twist_B[5]);
  r.push_back(controller_->Command(Capability::kSquat).rate);
  r.push_back(controller_->Command(Capability::kGaze).rate);
  r.push_back(controller_->Command(Capability::kRightGripper).rate);
  const char* sides[2] = {"left", "right"};
  for (const char* side : sides) {
    const Eigen::Vector3d p = SitePosition(robot_->config().end_effectors.at(side).site);
    r.insert(r.end(), {p.x(), p.y(), p.z()});
  }
  const Eigen::Vector3d pelvis = SitePosition(params_.squat_site);
  r.insert(r.end(), {pelvis.x(), pelvis.y(), pelvis.z()});
  r.push_back(I.head_pitch_io >= 0 ? robot_->state().q[I.head_pitch_io] : kNaN);
  return r;
}

void LaserRig::AddLaserSummary(nlohmann::json* summary) const {
  const Impl& I = *impl_;
  nlohmann::json& s = *summary;
  const double sim_s = std::max(1e-9, time());
  s["perception"] = params_.detector;
  s["camera"] = {{"name", params_.camera}, {"width", params_.camera_width}, {"height", params_.camera_height},
                 {"rate_hz", params_.camera_rate_hz}, {"latency_s", params_.perception_latency_s}};
  s["camera_frames"] = I.frames;
  // Frames in which the detector found the spot, per simulated second (camera rate x hit rate).
  s["detections_per_s"] = I.detections / sim_s;
  s["accepted_spot_points_per_s"] = I.accepted / sim_s;
  // Against the simulator's truth: frames where the spot was visible in the image, the share of
  // them the detector found (within 10 px), and detections elsewhere.
  s["frames_spot_visible"] = I.visible_frames;
  s["detector_recall_in_run"] = I.visible_frames > 0 ? double(I.detected_visible) / I.visible_frames : 0.0;
  s["detector_false_detections"] = I.detected_invisible;
  s["spot_lost_events"] = I.lost_events;
  std::vector<double> ms = I.detector_ms;
  std::sort(ms.begin(), ms.end());
  if (!ms.empty()) {
    s["detector_ms_p50"] = ms[ms.size() / 2];
    s["detector_ms_p95"] = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
    s["detector_max_hz"] = 1000.0 / std::max(1e-6, ms[ms.size() / 2]);
  }
  std::vector<double> lat = I.latency_ms;
  std::sort(lat.begin(), lat.end());
  s["spot_to_motion_latency_ms"] = lat.empty() ? nlohmann::json(nullptr) : nlohmann::json(lat[lat.size() / 2]);
  s["spot_to_motion_latency_samples_ms"] = lat;
  std::map<std::string, double> active = I.active_s;
  for (const ActionInterval& a : intervals_)
    if (a.end_s < a.begin_s) active[a.node] += time() - a.begin_s;
  s["action_active_s"] = active;
  s["tree"] = params_.tree.filename().string();
  s["tree_status"] = I.tree_status;
}

void LaserRig::SaveCameraImage(const std::filesystem::path& png) const {
  const Impl& I = *impl_;
  if (I.frame.rgb.empty()) return;
  RgbImage image;
  image.width = I.frame.width();
  image.height = I.frame.height();
  image.rgb = I.frame.rgb;
  const SpotDetection& d = I.last_detection;
  const std::uint8_t colour[3] = {static_cast<std::uint8_t>(d.detected ? 0 : 255),
                                  static_cast<std::uint8_t>(d.detected ? 255 : 0), 0};
  for (int k = 0; k < 720; ++k) {  // ring of radius 14 px, 2 px wide
    const double a = 2.0 * M_PI * k / 720.0;
    for (double r : {14.0, 15.0}) {
      const int u = static_cast<int>(std::lround(d.u + r * std::cos(a)));
      const int v = static_cast<int>(std::lround(d.v + r * std::sin(a)));
      if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
      for (int c = 0; c < 3; ++c) image.rgb[(static_cast<std::size_t>(v) * image.width + u) * 3 + c] = colour[c];
    }
  }
  WriteRgbImage(png, image);
}

std::vector<ShadedInterval> LaserRig::Shading(const std::vector<std::string>& nodes) const {
  std::vector<ShadedInterval> out;
  for (const ActionInterval& a : intervals_) {
    if (std::find(nodes.begin(), nodes.end(), a.node) == nodes.end()) continue;
    out.push_back({a.begin_s, a.end_s < a.begin_s ? time() : a.end_s, a.node, "", 0.18});
  }
  return out;
}

}  // namespace marionette
