#include "marionette/missions/mission_recorder.h"

#include <fstream>
#include <functional>
#include <iostream>

#include "marionette/render/offscreen_renderer.h"
#include "marionette/report/html_report.h"
#include "marionette/report/video_writer.h"
#include "marionette/viewer/window_viewer.h"

namespace marionette {

namespace {
OffscreenRendererOptions VideoOptions() {
  OffscreenRendererOptions options;
  options.overlays_in_camera_images = true;  // force arrows belong in the video
  return options;
}
}  // namespace

// The scene camera rendered into an MP4.
class SceneVideo {
 public:
  SceneVideo(Simulation* sim, const MissionOptions& options)
      : sim_(sim),
        renderer_(sim->model(), VideoOptions()),
        writer_(options.out_dir / "video.mp4", options.video_width, options.video_height, options.video_fps),
        width_(options.video_width),
        height_(options.video_height) {
    renderer_.SetShadows(true);
  }
  void SetArrows(std::vector<OverlayArrow> arrows) { renderer_.SetOverlayArrows(std::move(arrows)); }
  void SetOverlayCallback(std::function<void(mjvScene*)> callback) { renderer_.SetOverlayCallback(std::move(callback)); }
  void AddFrame() {
    renderer_.RenderCamera(sim_->data(), "scene_camera", width_, height_, false, &frame_);
    writer_.AddFrame(frame_.rgb.data());
  }
  VideoCloseResult Close() { return writer_.Close(); }

 private:
  Simulation* sim_;
  OffscreenRenderer renderer_;
  VideoWriter writer_;
  RgbdFrame frame_;
  int width_, height_;
};

namespace {

std::vector<std::string> StandardColumns(const SimulatedRobot& robot, std::vector<std::string> extra) {
  std::vector<std::string> columns = {"t", "base_x", "base_y", "base_yaw"};
  for (const JointConfig& j : robot.config().joints) columns.push_back("q_" + j.name);
  columns.insert(columns.end(), extra.begin(), extra.end());
  return columns;
}

}  // namespace

MissionRecorder::MissionRecorder(SimulatedRobot* robot, const MissionOptions& options,
                                 std::vector<std::string> extra_columns, double log_period_s)
    : robot_(robot),
      options_(options),
      log_period_s_(log_period_s),
      log_(StandardColumns(*robot, std::move(extra_columns))),
      wall_start_(std::chrono::steady_clock::now()) {
  std::filesystem::create_directories(options.out_dir);
  row_.resize(log_.num_columns());
  log_.Reserve(20000);
  if (options.video) video_ = std::make_unique<SceneVideo>(&robot->sim(), options);
  if (options.viewer) {
    if (!WindowViewer::DisplayAvailable())
      throw std::runtime_error("--viewer needs a display (DISPLAY is not set or cannot be opened)");
    viewer_ = std::make_unique<WindowViewer>(robot->sim().model(), "marionette: " + options.out_dir.string());
  }
}

MissionRecorder::~MissionRecorder() = default;

void MissionRecorder::SetArrows(const std::vector<SceneArrow>& arrows) {
  std::vector<OverlayArrow> overlay;
  overlay.reserve(arrows.size());
  for (const SceneArrow& a : arrows) {
    OverlayArrow o;
    o.from_W = a.from_W;
    o.to_W = a.to_W;
    o.rgba = a.rgba;
    overlay.push_back(o);
  }
  if (video_) video_->SetArrows(overlay);
  if (viewer_) viewer_->SetOverlayArrows(std::move(overlay));
}

void MissionRecorder::SetEllipsoids(const std::vector<SceneEllipsoid>& ellipsoids) {
  if (!drawing()) return;
  auto overlay = std::make_shared<std::vector<OverlayEllipsoid>>();
  overlay->reserve(ellipsoids.size());
  for (const SceneEllipsoid& e : ellipsoids) {
    OverlayEllipsoid o;
    o.centre_W = e.centre_W;
    o.axes_W = e.axes_W;
    o.semi_axes_m = e.semi_axes_m;
    o.rgba = e.rgba;
    o.label = e.label;
    overlay->push_back(o);
  }
  ellipsoids_ = std::move(overlay);
  UpdateOverlayCallback();
}

void MissionRecorder::SetMarkers(SceneMarkers markers) {
  if (!drawing()) return;
  markers_ = std::make_shared<SceneMarkers>(std::move(markers));
  UpdateOverlayCallback();
}

void MissionRecorder::UpdateOverlayCallback() {
  // The lists are shared (not copied) into the callback: markers may be replaced at a camera's rate.
  auto draw = [ellipsoids = ellipsoids_, markers = markers_](mjvScene* scene) {
    if (ellipsoids)
      for (const OverlayEllipsoid& o : *ellipsoids) AppendEllipsoidGeom(o, scene);
    if (!markers) return;
    for (const SceneMarkers::Segment& m : markers->segments) {
      OverlaySegment o;
      o.from_W = m.from_W, o.to_W = m.to_W, o.width_m = m.width_m, o.rgba = m.rgba;
      AppendSegmentGeom(o, scene);
    }
    for (const SceneMarkers::Sphere& m : markers->spheres) {
      OverlayEllipsoid o;
      o.centre_W = m.centre_W, o.semi_axes_m = Eigen::Vector3d::Constant(m.radius_m), o.rgba = m.rgba;
      AppendEllipsoidGeom(o, scene);
    }
    for (const SceneMarkers::Box& m : markers->boxes) {
      OverlayBox o;
      o.centre_W = m.centre_W, o.half_size_m = m.half_size_m, o.rgba = m.rgba;
      AppendBoxGeom(o, scene);
    }
  };
  if (video_) video_->SetOverlayCallback(draw);
  if (viewer_) viewer_->SetOverlayCallback(draw);
}

bool MissionRecorder::RowDue() const { return robot_->sim().time() + 1e-9 >= next_log_time_; }

bool MissionRecorder::AfterCycle(const std::vector<double>& extra) {
  std::string joint;
  const double violation = robot_->JointLimitViolation(&joint);
  if (violation > max_violation_) {
    max_violation_ = violation;
    max_violation_joint_ = joint;
  }
  const double ratio = robot_->JointVelocityRatio(&joint);
  if (ratio > max_velocity_ratio_) {
    max_velocity_ratio_ = ratio;
    max_velocity_joint_ = joint;
    max_velocity_time_s_ = robot_->sim().time();
  }
  if (robot_->SelfContacts() > 0) ++self_collision_cycles_;
  const double t = robot_->sim().time();
  if (RowDue()) {
    next_log_time_ += log_period_s_;
    const RobotState& s = robot_->state();
    std::size_t k = 0;
    row_[k++] = t;
    for (int i = 0; i < 3; ++i) row_[k++] = s.base_pose[i];
    for (Eigen::Index i = 0; i < s.q.size(); ++i) row_[k++] = s.q[i];
    for (double v : extra) {
      if (k < row_.size()) row_[k++] = v;
    }
    while (k < row_.size()) row_[k++] = 0.0;
    log_.Append(row_);
  }
  if (video_ && t + 1e-9 >= next_frame_time_) {
    next_frame_time_ += 1.0 / options_.video_fps;
    video_->AddFrame();
  }
  return !viewer_ || viewer_->Sync(robot_->sim().data(), t);
}

void MissionRecorder::AddSafetyChecks(MissionChecks* checks) const {
  checks->AddAtMost("joint_positions_within_limits", max_violation_, 0.0, "rad beyond");
  checks->AddAtMost("joint_speeds_within_limits", max_velocity_ratio_, 1.0, "x limit");
  checks->AddAtMost("no_nan_commands", static_cast<double>(robot_->io().statistics().rejected_non_finite), 0.0,
                    "commands");
  checks->AddAtMost("no_self_collision", static_cast<double>(self_collision_cycles_), 0.0, "cycles");
}

nlohmann::json MissionRecorder::Summary(const Mission& mission, MissionChecks checks) const {
  AddSafetyChecks(&checks);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const RobotIoStatistics& io = robot_->io().statistics();
  return {{"mission", mission.name()},
          {"description", mission.description()},
          {"success", checks.all_passed()},
          {"failed_checks", checks.failed()},
          {"checks", checks.ToJson()},
          {"seed", options_.seed},
          {"sim_time_s", robot_->sim().time()},
          {"wall_time_s", wall},
          {"real_time_factor", wall > 0 ? robot_->sim().time() / wall : 0.0},
          {"max_joint_limit_violation_rad", max_violation_},
          {"max_joint_limit_violation_joint", max_violation_joint_},
          {"max_joint_velocity_ratio", max_velocity_ratio_},
          {"max_joint_velocity_joint", max_velocity_joint_},
          {"max_joint_velocity_time_s", max_velocity_time_s_},
          {"nan_commands", io.rejected_non_finite},
          {"clamped_commands", io.clamped},
          {"self_collision_cycles", self_collision_cycles_},
          {"forbidden_contact_cycles", forbidden_contact_cycles_},
          {"mujoco_warnings", robot_->sim().WarningSummary()}};
}

nlohmann::json MissionRecorder::Finish(nlohmann::json summary,
                                       const std::vector<std::pair<std::string, PlotSpec>>& plots) {
  const std::filesystem::path& dir = options_.out_dir;
  if (video_) {
    const VideoCloseResult closed = video_->Close();
    summary["video"] = closed.ok ? "video.mp4" : "failed: " + closed.message;
    video_.reset();
  }
  const std::filesystem::path csv = dir / "timeseries.csv";
  log_.WriteCsv(csv);
  ReportContent report;
  report.title = summary.value("mission", std::string("mission"));
  report.description = summary.value("description", std::string());
  report.data_files.push_back("timeseries.csv");
  for (const auto& [file, spec] : plots) {
    try {
      WritePlotPng(csv, spec, dir / file);
      report.figures.push_back({file, spec.title});
    } catch (const std::exception& e) {
      std::cerr << "warning: plot " << file << " not written: " << e.what() << "\n";
      summary["plot_errors"].push_back(file + ": " + e.what());
    }
  }
  report.data_files.push_back("summary.json");
  std::ofstream(dir / "summary.json") << summary.dump(2) << "\n";
  report.summary_json = summary.dump();
  if (std::filesystem::exists(dir / "video.mp4") && summary.contains("video")) report.video = "video.mp4";
  WriteHtmlReport(dir, report);
  return summary;
}

}  // namespace marionette
