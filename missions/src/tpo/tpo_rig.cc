#include "marionette/missions/tpo_rig.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "marionette/config/haptics_config.h"
#include "marionette/config/tpo_config.h"
#include "marionette/missions/end_effector_forces.h"
#include "marionette/missions/tpo_setup.h"
#include "marionette/operator_input/csv_pose_source.h"
#include "marionette/operator_input/udp_pose_source.h"
#include "marionette/viewer/real_time_pacer.h"
#include "tpo_haptics.h"

namespace marionette {
namespace {

constexpr double kForceTare_s = 0.5;  // s: the end-effector force estimate is tared then (hands free)

constexpr double kArrowMetresPerNewton = 0.8;
constexpr double kLiveFirstRowWait_s = 60.0;  // a live run with no stream at all ends after this
constexpr double kStillSpeed = 0.02;   // rad/s (m/s): a joint slower than this is at rest
constexpr double kStopWindow_s = 1.0;  // a stale stop is judged over this long after going stale
const std::array<float, 4> kYellow = {1.0f, 0.85f, 0.0f, 1.0f};      // teleoperation off
const std::array<float, 4> kGreen = {0.1f, 0.85f, 0.2f, 1.0f};       // postural
const std::array<float, 4> kLightBlue = {0.35f, 0.75f, 1.0f, 1.0f};  // Cartesian

constexpr double kEllipsoidMetresPerVtr = 0.6;  // drawn semi-axis per unit of β (m/s per rad/s)

std::vector<std::string> TpoColumns(const SimulatedRobot& robot, const std::vector<std::string>& extra, bool vtr) {
  std::vector<std::string> c = {"f_left_x", "f_left_y", "f_left_z", "f_right_x", "f_right_y", "f_right_z",
                                "left_active", "right_active", "left_cp", "right_cp", "mirror", "blocking",
                                "replay", "left_ee_x", "left_ee_y", "left_ee_z", "right_ee_x", "right_ee_y",
                                "right_ee_z", "left_ee_vx", "left_ee_vy", "left_ee_vz", "right_ee_vx", "right_ee_vy",
                                "right_ee_vz"};
  for (const char* side : {"left", "right"})
    for (const JointConfig& j : robot.config().joints) c.push_back(std::string("tau_") + side + "_" + j.name);
  if (vtr)
    for (const char* quantity : {"beta", "w", "f", "wf", "nu"})
      for (const char* axis : {"x", "y", "z"}) c.push_back(std::string("vtr_") + quantity + "_" + axis);
  c.insert(c.end(), extra.begin(), extra.end());
  return c;
}

// "udp:PORT" or "udp:ADDRESS:PORT" -> the UDP source's parameters; false for anything else.
bool ParseUdpInput(const std::string& spec, UdpPoseSourceParams* params) {
  if (spec.rfind("udp:", 0) != 0) return false;
  std::string address;
  if (!ParseAddressPort(std::string_view(spec).substr(4), &address, &params->port))
    throw std::invalid_argument("--operator " + spec + ": expected udp:PORT or udp:ADDRESS:PORT with PORT 1..65535");
  if (!address.empty()) params->bind_address = address;
  return true;
}

}  // namespace

TpoRig::TpoRig(const MissionOptions& options, const std::filesystem::path& world, std::vector<std::string> extra_columns)
    : options_(options), extra_columns_(std::move(extra_columns)) {
  robot_ = std::make_unique<SimulatedRobot>(options.world.empty() ? world : options.world,
                                            options.data_dir / "robots/centauro_like/robot.yaml");
  if (options.operator_input.empty()) {
    auto simulated = std::make_unique<SimulatedOperator>(OperatorModelParams{}, options.seed * 7919 + 17);
    operator_ = simulated.get();
    source_ = std::move(simulated);
  } else if (UdpPoseSourceParams udp; ParseUdpInput(options.operator_input, &udp)) {
    source_ = std::make_unique<UdpPoseSource>(udp);
    live_ = true;
    pacer_ = std::make_unique<RealTimePacer>();
  } else {
    source_ = std::make_unique<CsvPoseSource>(options.operator_input);
  }
  left_ee_site_ = robot_->sim().SiteId(robot_->config().end_effectors.at("left").site);
  right_ee_site_ = robot_->sim().SiteId(robot_->config().end_effectors.at("right").site);
  samples_.reserve(64);
  events_.reserve(16);
  control_events_.reserve(8);
}

TpoRig::~TpoRig() = default;

void TpoRig::SetInitialControlPoint(InputSide side, const std::string& control_point) {
  initial_control_point_override_[Index(side)] = control_point;
}

void TpoRig::SetSimulatedHaptics(const std::string& option, bool feedback) {
  options_.haptics = option;
  haptics_simulated_ = true;
  haptics_feedback_ = feedback;
}

void TpoRig::SetHapticsFeedback(bool feedback) { haptics_feedback_ = feedback; }

void TpoRig::Start() {
  const TpoConfig config = LoadTpoConfig(options_.data_dir / "robots/centauro_like/tpo.yaml");
  TpoParams params = ResolveTpoConfig(config, *robot_);
  for (int s = 0; s < kNumInputs; ++s)
    if (!initial_control_point_override_[s].empty()) params.initial_control_point[s] = initial_control_point_override_[s];
  VtrShaperParams vtr_params;
  if (config.vtr.present) vtr_params = ResolveVtrConfig(config, *robot_, &params);
  else if (vtr_enabled_override_ == 1)
    throw std::invalid_argument(config.source.string() + ": this mission needs a vtr section (manipulability-aware sharing)");
  tpo_ = std::make_unique<TpoController>(robot_->model(), std::move(params));
  if (config.vtr.present) {
    vtr_ = std::make_unique<VtrForceShaper>(robot_->model(), tpo_->params(), vtr_params);
    vtr_enabled_ = vtr_enabled_override_ >= 0 ? vtr_enabled_override_ == 1 : config.vtr.enabled;
    if (vtr_enabled_) tpo_->SetForceShaper(vtr_.get());
    vtr_focus_ = vtr_focus_name_.empty() ? vtr_params.control_points.front() : tpo_->FindControlPoint(vtr_focus_name_);
    if (!vtr_->shapes(vtr_focus_))
      throw std::invalid_argument(config.source.string() + ": vtr.control_points does not list '" + vtr_focus_name_ + "'");
  }
  if (!options_.haptics.empty()) {
    const std::string locomotion = config.vtr.planar_control_point.empty() ? "locomotion" : config.vtr.planar_control_point;
    haptics_ = std::make_unique<TpoHaptics>(options_.haptics, LoadHapticsConfig(config.source), locomotion,
                                            !haptics_simulated_);
    haptics_->SetFeedback(haptics_feedback_);
    ee_forces_ = std::make_unique<EndEffectorForces>(robot_.get(),
                                                     std::vector<LinkFrame>{robot_->SiteFrame(robot_->config().end_effectors.at("left").site),
                                                                            robot_->SiteFrame(robot_->config().end_effectors.at("right").site)});
  }
  recorder_ = std::make_unique<MissionRecorder>(robot_.get(), options_, TpoColumns(*robot_, extra_columns_, vtr_ != nullptr));
  last_left_ee_ = Eigen::Map<const Eigen::Vector3d>(robot_->sim().data()->site_xpos + 3 * left_ee_site_);
  last_right_ee_ = Eigen::Map<const Eigen::Vector3d>(robot_->sim().data()->site_xpos + 3 * right_ee_site_);
}

int TpoRig::ControlPointIndex(const std::string& name) const { return tpo_->FindControlPoint(name); }

const ControlPointParams& TpoRig::control_point(const std::string& name) const {
  const int index = tpo_->FindControlPoint(name);
  if (index < 0) throw std::invalid_argument("TPO mission: no control point '" + name + "' in tpo.yaml");
  return tpo_->params().control_points[index];
}

Eigen::Vector3d TpoRig::PointOf(const std::string& name) const { return ControlPointPosition(control_point(name), *robot_); }

void TpoRig::ObserveForOperator() {
  if (!operator_) return;
  const RobotState& s = robot_->state();
  OperatorView view;
  view.base_yaw = s.base_pose.z();
  view.R_WB = Eigen::AngleAxisd(view.base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int side = 0; side < kNumInputs; ++side) {
    const int cp = tpo_->inputs()[side].control_point;
    view.point_W = ControlPointPosition(tpo_->params().control_points[cp], *robot_);
    operator_->Observe(robot_->sim().time(), static_cast<InputSide>(side), view);
  }
}

void TpoRig::UpdateArrows() {
  std::vector<SceneArrow> arrows;
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(robot_->state().base_pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto add = [&](int cp_index, const Eigen::Vector3d& f_B, bool active) {
    if (f_B.norm() < 1e-3) return;
    const ControlPointParams& cp = tpo_->params().control_points[cp_index];
    SceneArrow a;
    a.from_W = ControlPointPosition(cp, *robot_);
    a.to_W = a.from_W + kArrowMetresPerNewton * (R_WB * f_B);
    a.rgba = !active ? kYellow : (cp.kind == ControlPointKind::kPostural ? kGreen : kLightBlue);
    arrows.push_back(a);
  };
  for (const AppliedForce& f : tpo_->applied_forces()) add(f.control_point, f.f_shaped_B, true);
  for (int side = 0; side < kNumInputs; ++side) {
    const TpoInputStatus& input = tpo_->inputs()[side];
    if (!input.active && !input.stale) add(input.control_point, input.force.f_B, false);
  }
  recorder_->SetArrows(arrows);
  if (!vtr_ || !recorder_->drawing()) return;  // the ellipsoid is for videos and the viewer
  // The focus end-effector's manipulability ellipsoid (thesis Fig. 6.6), labelled with the axes
  // where the base shares the motion ("VTR ON").
  VtrShapingState measured;
  vtr_->Measure(robot_->controller().data(), vtr_focus_, &measured, &vtr_ellipsoid_B_);
  SceneEllipsoid e;
  e.centre_W = ControlPointPosition(tpo_->params().control_points[vtr_focus_], *robot_);
  e.axes_W = R_WB * vtr_ellipsoid_B_.axes;
  e.semi_axes_m = kEllipsoidMetresPerVtr * vtr_ellipsoid_B_.semi_axes;
  std::string on;
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (vtr_focus_state_.weights[i] < 1.0) on += std::string(on.empty() ? "" : " ") + axis[i];
  if (vtr_enabled_ && !on.empty()) {
    char weights[48];
    std::snprintf(weights, sizeof(weights), " (w %.2f %.2f %.2f)", vtr_focus_state_.weights.x(),
                  vtr_focus_state_.weights.y(), vtr_focus_state_.weights.z());
    e.label = "VTR ON " + on + weights;
    e.rgba = {1.0f, 0.45f, 0.0f, 0.4f};
  }
  recorder_->SetEllipsoids({e});
}

void TpoRig::UpdateVtr() {
  if (!vtr_) return;
  if (vtr_enabled_ && vtr_->state(vtr_focus_).shaped) {
    vtr_focus_state_ = vtr_->state(vtr_focus_);
  } else {
    // Not shaping (off, or no force on it): what the VTR is, and the force as applied.
    vtr_->Measure(robot_->controller().data(), vtr_focus_, &vtr_focus_state_);
    if (!vtr_enabled_) vtr_focus_state_.weights.setOnes();
    vtr_focus_state_.force_B.setZero();
    for (const AppliedForce& f : tpo_->applied_forces())
      if (f.control_point == vtr_focus_) vtr_focus_state_.force_B += f.f_B;
    vtr_focus_state_.base_share_B.setZero();
    vtr_focus_state_.height_saturated = false;
  }
  min_vtr_ = min_vtr_.cwiseMin(vtr_focus_state_.beta);
}


std::vector<double> TpoRig::TpoRow() const {
  std::vector<double> row;
  row.reserve(64 + extra_columns_.size());
  const auto& in = tpo_->inputs();
  for (int side = 0; side < kNumInputs; ++side)
    for (int k = 0; k < 3; ++k) row.push_back(in[side].force.f_B[k]);
  row.push_back(in[0].active);
  row.push_back(in[1].active);
  row.push_back(in[0].control_point);
  row.push_back(in[1].control_point);
  row.push_back(tpo_->mirroring());
  row.push_back(tpo_->blocking());
  row.push_back(tpo_->mode() == TpoMode::kReplay);
  for (int k = 0; k < 3; ++k) row.push_back(last_left_ee_[k]);
  for (int k = 0; k < 3; ++k) row.push_back(last_right_ee_[k]);
  for (int k = 0; k < 3; ++k) row.push_back(v_left_ee_[k]);
  for (int k = 0; k < 3; ++k) row.push_back(v_right_ee_[k]);
  const std::vector<int>& io_q = robot_->controller().params().io_joint_q;
  for (InputSide side : {InputSide::kLeft, InputSide::kRight})
    for (int qi : io_q) row.push_back(tpo_->input_torque(side)[qi]);
  if (vtr_) {
    const VtrShapingState& v = vtr_focus_state_;
    const Eigen::Vector3d wf = v.weights.cwiseProduct(v.force_B);
    for (const Eigen::Vector3d* x : {&v.beta_used, &v.weights, &v.force_B, &wf, &v.base_share_B})
      for (int k = 0; k < 3; ++k) row.push_back((*x)[k]);
  }
  return row;
}

bool TpoRig::Cycle(const std::vector<double>& extra) {
  const double now = robot_->sim().time();
  if (live_) {
    // A live operator: simulated time follows the wall clock.
    const auto wall_now = RealTimePacer::Clock::now();
    const auto due = pacer_->DueTime(now, wall_now);
    if (due > wall_now) std::this_thread::sleep_until(due);
  }
  // Operator input.
  samples_.clear();
  events_.clear();
  if (!source_->Poll(now, &samples_, &events_)) source_exhausted_ = true;
  if (!samples_.empty() || !events_.empty()) last_input_time_ = now;
  if (haptics_) haptics_->Poll(now, *tpo_, robot_->command().gripper_opening, &events_);  // ring buttons: the operator's events too
  events_.insert(events_.end(), control_events_.begin(), control_events_.end());
  control_events_.clear();
  robot_->BeginCycle();
  if (ee_forces_) {
    ee_forces_->Update();
    if (!ee_forces_tared_ && now >= kForceTare_s) {  // the hands are free at the start
      ee_forces_->Tare();
      ee_forces_tared_ = true;
    }
  }
  WholeBodyController& wb = robot_->controller();
  for (const OperatorEvent& e : events_) tpo_->HandleEvent(e, wb.data());
  for (const WristPoseSample& s : samples_) tpo_->HandleSample(s);
  // TPO -> IK -> robot -> physics.
  tpo_->Step(now, wb.q(), &wb);
  UpdateVtr();
  robot_->EndCycle();
  tpo_->AfterSolve(wb);
  if (haptics_) {
    // The gripper's grasp force from its jaw effort (N·m over the jaws' 6 cm lever) while the
    // jaws are stalled (a servo driving free jaws saturates its effort too: that is no grasp);
    // the end-effectors' external forces from the joint torques (zero until the tare).
    constexpr double kJawLever_m = 0.06, kStalledRate = 0.05;  // opening per second
    const double opening = robot_->state().gripper_opening;
    if (last_gripper_opening_ >= 0.0)
      gripper_rate_ += 0.05 * (std::abs(opening - last_gripper_opening_) / robot_->dt() - gripper_rate_);
    last_gripper_opening_ = opening;
    const double grasp_n = gripper_rate_ < kStalledRate ? std::abs(robot_->state().gripper_effort) / kJawLever_m : 0.0;
    const std::array<double, 2> external = {ee_forces_tared_ ? ee_forces_->force(0).norm() : 0.0,
                                            ee_forces_tared_ ? ee_forces_->force(1).norm() : 0.0};
    haptics_->Send(now, *tpo_, wb.data(), grasp_n, external);
  }
  if (haptics_ && haptics_->gripper_commanded())
    robot_->command().gripper_opening = haptics_->gripper_closed() ? 0.0 : 1.0;
  else if (gripper_opening_ >= 0.0)
    robot_->command().gripper_opening = gripper_opening_;
  ++cycles_;
  // Metrics: how long stale inputs take to bring their joints to rest (simulator velocities):
  // from going stale to the last moment, within kStopWindow_s, that a joint of the control point
  // moved faster than kStillSpeed — at rest means staying at rest, not passing through zero.
  const mjModel* m = robot_->sim().model();
  const mjData* d = robot_->sim().data();
  for (int side = 0; side < kNumInputs; ++side) {
    const TpoInputStatus& input = tpo_->inputs()[side];
    StaleStop& stop = stale_stop_[side];
    if (input.stale_since >= 0) {
      if (stop.since < 0) stop = {input.stale_since, input.stale_since};
      if (now - stop.since <= kStopWindow_s) {
        double speed = 0.0;
        for (int qi : tpo_->params().control_points[input.control_point].joints) {
          const int j = robot_->kinematics().mujoco_joint[qi];
          speed = std::max(speed, std::abs(d->qvel[m->jnt_dofadr[j]]));
        }
        if (speed >= kStillSpeed) stop.last_moving = now;
      }
      max_stale_stop_time_s_ = std::max(max_stale_stop_time_s_, stop.last_moving - stop.since);
    } else {
      stop = {};
    }
  }
  if (cycle_hook_) cycle_hook_();
  ObserveForOperator();
  // End-effector motion from the simulator, for plots.
  const Eigen::Vector3d left = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * left_ee_site_);
  const Eigen::Vector3d right = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * right_ee_site_);
  const double alpha = 0.02;  // ~50 ms smoothing of the finite-difference velocity
  v_left_ee_ += alpha * ((left - last_left_ee_) / robot_->dt() - v_left_ee_);
  v_right_ee_ += alpha * ((right - last_right_ee_) / robot_->dt() - v_right_ee_);
  last_left_ee_ = left;
  last_right_ee_ = right;
  bool keep_going = true;
  if (recorder_->RowDue()) {
    row_ = TpoRow();
    row_.insert(row_.end(), extra.begin(), extra.end());
    UpdateArrows();
  }
  keep_going = recorder_->AfterCycle(row_);
  return keep_going;
}

bool TpoRig::RunPhase(const OperatorPhase& phase, const std::vector<double>* extra) {
  if (!operator_) return false;
  phase_log_.push_back({phase.name, robot_->sim().time(), robot_->sim().time(), false});
  const bool completed = RunPhaseCycles(phase, extra);
  phase_log_.back().end_s = robot_->sim().time();
  phase_log_.back().completed = completed;
  return completed;
}

bool TpoRig::RunPhaseCycles(const OperatorPhase& phase, const std::vector<double>* extra) {
  for (const OperatorEvent& e : phase.start_events) operator_->QueueEvent(e);
  for (int side = 0; side < kNumInputs; ++side) operator_->SetGoal(static_cast<InputSide>(side), phase.goals[side]);
  const double start = robot_->sim().time();
  double held_since = -1.0;
  double progress_error = std::numeric_limits<double>::infinity(), progress_t = start;
  static const std::vector<double> kNoExtra;
  while (robot_->sim().time() - start < phase.timeout_s) {
    if (!Cycle(extra ? *extra : kNoExtra)) return false;
    // The phase's own test runs every cycle (missions also use it to track metrics).
    const bool done = phase.done ? phase.done() : true;
    if (operator_->EventsPending()) continue;
    bool reached = true;
    bool any_goal = false;
    double error = 0.0;
    for (int side = 0; side < kNumInputs; ++side) {
      if (phase.goals[side].kind == WristGoal::Kind::kRest || !phase.required[side]) continue;
      any_goal = true;
      const double e = operator_->PerceivedError(static_cast<InputSide>(side));
      error = std::max(error, e);
      reached &= e < phase.tolerance;
    }
    bool stalled = false;  // reached as a via point: it has been still for long enough
    if (!reached && phase.stall_tolerance > 0 && std::isfinite(error)) {
      const double now = robot_->sim().time();
      if (error < progress_error - 0.005) {
        progress_error = error;
        progress_t = now;
      } else if (now - progress_t > phase.stall_s && error < phase.stall_tolerance) {
        reached = stalled = true;
      }
    }
    if (phase.done) reached = (any_goal ? reached : true) && done;
    if (reached) {
      if (held_since < 0) held_since = robot_->sim().time();
      if (stalled || robot_->sim().time() - held_since >= phase.hold_s) {
        for (const OperatorEvent& e : phase.end_events) operator_->QueueEvent(e);
        // Let the end events go out, hands returning to rest.
        for (int side = 0; side < kNumInputs; ++side) operator_->SetGoal(static_cast<InputSide>(side), WristGoal{});
        while (operator_->EventsPending()) {
          if (!Cycle(extra ? *extra : kNoExtra)) return false;
        }
        return true;
      }
    } else {
      held_since = -1.0;
    }
  }
  return false;
}

void TpoRig::RunRecording(double max_time_s, double settle_s, const std::function<void()>& each_cycle) {
  phase_log_.push_back({"recording", robot_->sim().time(), robot_->sim().time(), true});
  double exhausted_at = -1.0;
  // A recording may also hold a teaching replay: keep going while it runs.
  while (robot_->sim().time() < max_time_s) {
    if (each_cycle) each_cycle();
    if (!Cycle()) return;
    if (tpo_->mode() == TpoMode::kReplay) continue;
    // A live stream never ends by itself: it is over once silent for live_idle_timeout_s (and
    // when nothing has arrived within kLiveFirstRowWait_s).
    if (live_ && last_input_time_ >= 0 && robot_->sim().time() - last_input_time_ > options_.live_idle_timeout_s)
      return;
    if (live_ && last_input_time_ < 0 && robot_->sim().time() > kLiveFirstRowWait_s) return;
    if (source_exhausted_ && exhausted_at < 0) exhausted_at = robot_->sim().time();
    if (exhausted_at >= 0 && robot_->sim().time() - exhausted_at > settle_s) return;
  }
}

void TpoRig::Idle(double seconds) {
  if (operator_)
    for (int side = 0; side < kNumInputs; ++side) operator_->SetGoal(static_cast<InputSide>(side), WristGoal{});
  const double end = robot_->sim().time() + seconds;
  while (robot_->sim().time() < end)
    if (!Cycle()) return;
}

void TpoRig::AddOperatorCheck(bool finished, MissionChecks* checks) const {
  std::string timed_out;
  for (const PhaseRecord& p : phase_log_)
    if (!p.completed) timed_out += (timed_out.empty() ? "" : ", ") + p.name;
  if (!operator_) {
    checks->Add("operator_finished", finished, "recorded operator: " + options_.operator_input);
    return;
  }
  checks->Add("operator_finished", finished,
              finished ? "every phase completed" : "phases not completed: " + (timed_out.empty() ? "?" : timed_out));
}

void TpoRig::AddTpoSummary(nlohmann::json* summary) const {
  if (haptics_) haptics_->AddSummary(summary);
  (*summary)["operator"] = operator_ ? "simulated" : options_.operator_input;
  if (robot_->io().has_gripper()) (*summary)["gripper_opening_end"] = robot_->state().gripper_opening;
  (*summary)["rejected_input_samples"] = source_->rejected_samples();
  (*summary)["stale_input_events"] = tpo_->stale_events();
  (*summary)["max_stale_stop_time_s"] = max_stale_stop_time_s_;
  (*summary)["control_point_switches"] = tpo_->control_point_switches();
  (*summary)["rejected_operator_events"] = tpo_->rejected_events();
  nlohmann::json phases = nlohmann::json::array();
  for (const PhaseRecord& p : phase_log_)
    phases.push_back({{"phase", p.name}, {"start_s", p.start_s}, {"end_s", p.end_s}, {"completed", p.completed}});
  (*summary)["phases"] = phases;
  if (vtr_) {
    const VtrShaperParams& p = vtr_->params();
    auto xyz = [](const Eigen::Vector3d& v) { return nlohmann::json{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; };
    (*summary)["vtr"] = {{"enabled", vtr_enabled_},
                         {"control_point", tpo_->params().control_points[vtr_focus_].name},
                         {"normalised", p.normalised},
                         {"d", xyz(p.thresholds.d)},
                         {"delta", xyz(p.thresholds.delta)}};
    (*summary)["min_vtr"] = xyz(min_vtr_.allFinite() ? min_vtr_ : Eigen::Vector3d::Zero());
  }
}

std::vector<std::pair<std::string, PlotSpec>> TpoRig::StandardPlots() const {
  // Control-point intervals per input, from the logged control point indices.
  const TimeSeriesLog& log = const_cast<TpoRig*>(this)->recorder().log();
  auto intervals = [&](const std::string& column, const std::string& active_column) {
    std::vector<ShadedInterval> out;
    if (log.num_rows() == 0) return out;
    const std::vector<double> t = log.Column("t"), cp = log.Column(column), active = log.Column(active_column);
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= t.size(); ++i) {
      if (i == t.size() || cp[i] != cp[begin] || active[i] != active[begin]) {
        if (active[begin] > 0.5) {
          ShadedInterval s;
          s.begin = t[begin];
          s.end = t[i - 1];
          s.label = tpo_->params().control_points[static_cast<int>(cp[begin])].name;
          out.push_back(s);
        }
        begin = i;
      }
    }
    return out;
  };
  std::vector<std::pair<std::string, PlotSpec>> plots;
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    PlotSpec forces =
        TimePlot("Virtual force of the " + s + " input (shaded: control point while active)",
                 "force [N] (robot base frame)");
    forces.series = {{"f_" + s + "_x", "f x"}, {"f_" + s + "_y", "f y"}, {"f_" + s + "_z", "f z"}};
    forces.intervals = intervals(s + "_cp", s + "_active");
    plots.emplace_back("forces_" + s + ".png", forces);
    PlotSpec torques =
        TimePlot("Joint torques from the " + s + " input's virtual force (tau_cp = J^T f)", "torque [N m]");
    const std::string arm = s == "left" ? "j_arm1_" : "j_arm2_";
    for (int k = 1; k <= 7; ++k) torques.series.push_back({"tau_" + s + "_" + arm + std::to_string(k), arm + std::to_string(k)});
    torques.intervals = forces.intervals;
    plots.emplace_back("torques_" + s + ".png", torques);
    PlotSpec joints = TimePlot("Joint positions, " + s + " arm", "[rad]");
    for (int k = 1; k <= 7; ++k) joints.series.push_back({"q_" + arm + std::to_string(k), arm + std::to_string(k)});
    plots.emplace_back("joints_" + s + ".png", joints);
    PlotSpec velocity = TimePlot("End-effector linear velocity, " + s + " (simulator)", "[m/s]");
    velocity.series = {{s + "_ee_vx", "vx"}, {s + "_ee_vy", "vy"}, {s + "_ee_vz", "vz"}};
    plots.emplace_back("ee_velocity_" + s + ".png", velocity);
  }
  return plots;
}

std::vector<std::pair<std::string, PlotSpec>> TpoRig::VtrPlots() const {
  std::vector<std::pair<std::string, PlotSpec>> plots;
  if (!vtr_) return plots;
  const TimeSeriesLog& log = const_cast<TpoRig*>(this)->recorder().log();
  const std::string cp = tpo_->params().control_points[vtr_focus_].name;
  const VtrThresholds& th = vtr_->params().thresholds;
  const char* axes[3] = {"x", "y", "z"};
  // Shaded where the VTR is under d + Δ on that axis (w < 1: the base shares the motion).
  auto low_vtr = [&](int axis) {
    std::vector<ShadedInterval> out;
    if (log.num_rows() == 0) return out;
    const std::vector<double> t = log.Column("t"), w = log.Column(std::string("vtr_w_") + axes[axis]);
    for (std::size_t i = 0; i < t.size();) {
      if (w[i] >= 1.0) { ++i; continue; }
      std::size_t j = i;
      while (j + 1 < t.size() && w[j + 1] < 1.0) ++j;
      out.push_back({t[i], t[j], std::string("VTR under d+delta (") + axes[axis] + ")", "", 0.18});
      i = j + 1;
    }
    return out;
  };
  const std::string scale = vtr_->params().normalised ? " (normalised)" : "";
  for (int a = 0; a < 3; ++a) {
    const std::string x = axes[a];
    PlotSpec p = TimePlot("VTR and weight along base " + x + ", " + cp + scale + (vtr_enabled_ ? "" : " (VTR off)"),
                          "beta [m/s per rad/s], w [-]");
    p.series = {{"vtr_beta_" + x, "beta " + x}, {"vtr_w_" + x, "w " + x}};
    p.lines = {{th.d[a] - th.delta[a], "d - delta", "#808080"}, {th.d[a], "d", "#404040"},
               {th.d[a] + th.delta[a], "d + delta", "#808080"}};
    p.intervals = low_vtr(a);
    plots.emplace_back("vtr_" + x + ".png", p);
  }
  PlotSpec forces = TimePlot("Virtual force on " + cp + ": applied f and weighted W f (base frame)", "[N]");
  for (const char* x : axes) {
    forces.series.push_back({std::string("vtr_f_") + x, std::string("f ") + x, true});
    forces.series.push_back({std::string("vtr_wf_") + x, std::string("w f ") + x});
  }
  plots.emplace_back("vtr_forces.png", forces);
  PlotSpec nu = TimePlot("Base velocity share nu = K (I - W) f (x, y: wheels; z: pelvis)", "[m/s]");
  for (const char* x : axes) nu.series.push_back({std::string("vtr_nu_") + x, std::string("nu ") + x});
  plots.emplace_back("vtr_base_velocity.png", nu);
  return plots;
}

void TpoRig::SaveOperatorRecording() const {
  if (!operator_) return;
  WriteOperatorCsv(options_.out_dir / "operator.csv", operator_->sent_samples(), operator_->sent_events());
}

}  // namespace marionette
