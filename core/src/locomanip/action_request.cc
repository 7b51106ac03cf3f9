#include "marionette/core/locomanip/action_request.h"

#include <cmath>
#include <cstdlib>
#include <vector>

namespace marionette::locomanip {
std::optional<std::vector<double>> ParseNumberList(std::string_view text) {
  std::vector<double> out;
  std::string item;
  auto flush = [&]() -> bool {
    std::size_t a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a == std::string::npos) return false;
    const std::string s = item.substr(a, b - a + 1);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
    out.push_back(v);
    item.clear();
    return true;
  };
  for (char c : text) {
    if (c == ';' || c == ',') {
      if (!flush()) return std::nullopt;
    } else {
      item += c;
    }
  }
  if (!flush()) return std::nullopt;
  return out;
}

const char* ToString(Capability c) {
  switch (c) {
    case Capability::kLeftArm: return "LeftArm";
    case Capability::kRightArm: return "RightArm";
    case Capability::kBasePlanar: return "BasePlanar";
    case Capability::kBaseYaw: return "BaseYaw";
    case Capability::kSquat: return "Squat";
    case Capability::kGaze: return "Gaze";
    case Capability::kLeftGripper: return "LeftGripper";
    case Capability::kRightGripper: return "RightGripper";
  }
  return "?";
}

const char* ToString(CommandMode m) { return m == CommandMode::kTrack ? "Track" : "Reach"; }

const char* ToString(AxisMode m) {
  switch (m) {
    case AxisMode::kSet: return "Set";
    case AxisMode::kKeep: return "Keep";
    case AxisMode::kNone: return "None";
  }
  return "?";
}

std::optional<CommandMode> ParseCommandMode(std::string_view t) {
  if (t == "Track") return CommandMode::kTrack;
  if (t == "Reach") return CommandMode::kReach;
  return std::nullopt;
}

std::optional<AxisMode> ParseAxisMode(std::string_view t) {
  if (t == "Set") return AxisMode::kSet;
  if (t == "Keep") return AxisMode::kKeep;
  if (t == "None") return AxisMode::kNone;
  return std::nullopt;
}

std::optional<Eigen::Quaterniond> ParseOrientation(std::string_view text) {
  const auto v = ParseNumberList(text);
  if (!v) return std::nullopt;
  if (v->size() == 3) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd((*v)[2], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd((*v)[1], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd((*v)[0], Eigen::Vector3d::UnitX());
    return q;
  }
  if (v->size() == 4) {
    Eigen::Quaterniond q((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
    if (!(q.norm() > 1e-9)) return std::nullopt;
    q.normalize();
    return q;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> ParseVector3(std::string_view text) {
  const auto v = ParseNumberList(text);
  if (!v || v->size() != 3) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

std::string Validate(const ActionRequest& r) {
  if (r.linear_mode == AxisMode::kNone && r.angular_mode == AxisMode::kNone)
    return "linear_mode and angular_mode are both None: nothing to control";
  if (r.goal_frame.empty() && (r.linear_mode == AxisMode::kSet || r.angular_mode == AxisMode::kSet))
    return "goal_frame is empty";
  if (!r.final_goal_distance.allFinite()) return "final_goal_distance is not finite";
  if (!r.final_ref_orientation.coeffs().allFinite() || std::abs(r.final_ref_orientation.norm() - 1.0) > 1e-6)
    return "final_ref_orientation is not a unit quaternion";
  if (!(r.linear_error_norm > 0) || !std::isfinite(r.linear_error_norm)) return "linear_error_norm must be > 0";
  if (!(r.angular_error_norm > 0) || !std::isfinite(r.angular_error_norm)) return "angular_error_norm must be > 0";
  return {};
}

}  // namespace marionette::locomanip
