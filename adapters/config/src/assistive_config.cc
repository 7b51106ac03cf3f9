#include "marionette/config/assistive_config.h"

#include <cmath>

#include <Eigen/Geometry>

#include "yaml_fields.h"

namespace marionette {
namespace {

class AssistiveReader : public YamlFields {
 public:
  using YamlFields::YamlFields;

  double Positive(const YAML::Node& n, const std::string& f) const { return Number(n, f, Sign::kPositive); }
  Eigen::Vector3d Vector3(const YAML::Node& n, const std::string& f, Sign sign = Sign::kAny) const {
    return Vector(n, f, 3, sign);
  }

  AssistiveConfig Read() {
    const YAML::Node root = LoadRoot();
    AssistiveConfig c;
    c.source = path();
    Eigen::Vector3d keyboard_center = c.keyboard.X_WK.translation();
    double keyboard_yaw = 0.0;
    Keys(root, "assistive.yaml", "tool_site, camera, keyboard, dwell, goal, planning, octomap, restricted_boxes",
         [&](const std::string& key, const YAML::Node& v) {
      if (key == "tool_site") c.tool_site = String(v, "tool_site", true);
      else if (key == "camera") c.camera = String(v, "camera", true);
      else if (key == "keyboard") {
        Keys(v, "keyboard", "center, yaw, press_s, linear_speed, yaw_speed", [&](const std::string& k, const YAML::Node& x) {
          const std::string f = "keyboard." + k;
          if (k == "center") keyboard_center = Vector3(x, f);
          else if (k == "yaw") keyboard_yaw = Number(x, f);
          else if (k == "press_s") c.keyboard.press_s = Positive(x, f);
          else if (k == "linear_speed") c.keyboard.linear_speed = Positive(x, f);
          else if (k == "yaw_speed") c.keyboard.yaw_speed = Positive(x, f);
          else return false;
          return true;
        });
      } else if (key == "dwell") {
        Keys(v, "dwell", "time_s, radius_m, cancel_after_s", [&](const std::string& k, const YAML::Node& x) {
          const std::string f = "dwell." + k;
          if (k == "time_s") c.dwell.dwell_s = Positive(x, f);
          else if (k == "radius_m") c.dwell.radius_m = Positive(x, f);
          else if (k == "cancel_after_s") c.dwell.cancel_after_s = Positive(x, f);
          else return false;
          return true;
        });
      } else if (key == "goal") {
        Keys(v, "goal", "approach_height_m, carry_height_m, table_height_m", [&](const std::string& k, const YAML::Node& x) {
          if (k == "table_height_m") {
            c.table_height_m = Number(x, "goal." + k);
            return true;
          }
          if (k != "approach_height_m" && k != "carry_height_m") return false;
          const double h = Number(x, "goal." + k, Sign::kNonNegative);
          if (h > 0.5) Fail(x, "goal." + k, "is " + Scalar(x) + ", expected metres (<= 0.5)");
          (k == "approach_height_m" ? c.approach_height_m : c.carry_height_m) = h;
          return true;
        });
      } else if (key == "planning") {
        Keys(v, "planning", "planner, time_limit_s, check_resolution_rad, simplify_time_s, velocity_scale, padding_m",
             [&](const std::string& k, const YAML::Node& x) {
          const std::string f = "planning." + k;
          if (k == "planner") c.planner = String(x, f, true);
          else if (k == "time_limit_s") c.time_limit_s = Positive(x, f);
          else if (k == "check_resolution_rad") {
            c.check_resolution_rad = Positive(x, f);
            if (c.check_resolution_rad > 0.2) Fail(x, f, "is " + Scalar(x) + ", expected radians (<= 0.2)");
          } else if (k == "simplify_time_s") c.simplify_time_s = Number(x, f);
          else if (k == "velocity_scale") {
            c.velocity_scale = Positive(x, f);
            if (c.velocity_scale > 1) Fail(x, f, "is " + Scalar(x) + ", expected a fraction of the joint limits (<= 1)");
          } else if (k == "padding_m") c.padding_m = Number(x, f, Sign::kNonNegative);
          else return false;
          return true;
        });
      } else if (key == "octomap") {
        Keys(v, "octomap", "resolution_m, pixel_stride, crop_min, crop_max, robot_filter_margin_m, rate_hz",
             [&](const std::string& k, const YAML::Node& x) {
          const std::string f = "octomap." + k;
          if (k == "resolution_m") {
            c.octomap_resolution_m = Positive(x, f);
            if (c.octomap_resolution_m < 0.005 || c.octomap_resolution_m > 0.2)
              Fail(x, f, "is " + Scalar(x) + ", expected 0.005 to 0.2 m");
          } else if (k == "pixel_stride") {
            const double n = Positive(x, f);
            if (n != std::floor(n) || n > 64) Fail(x, f, "is " + Scalar(x) + ", expected a whole number of pixels (1 to 64)");
            c.octomap_pixel_stride = static_cast<int>(n);
          } else if (k == "crop_min") c.octomap_crop_min_W = Vector3(x, f);
          else if (k == "crop_max") c.octomap_crop_max_W = Vector3(x, f);
          else if (k == "robot_filter_margin_m") c.robot_filter_margin_m = Number(x, f, Sign::kNonNegative);
          else if (k == "rate_hz") c.octomap_rate_hz = Positive(x, f);
          else return false;
          return true;
        });
        if (!((c.octomap_crop_max_W - c.octomap_crop_min_W).array() > 0).all())
          Fail(v, "octomap.crop_max", "must exceed crop_min on every axis");
      } else if (key == "restricted_boxes") {
        if (!v.IsSequence()) Fail(v, "restricted_boxes", "expected a list of {name, center, half_size[, yaw]}");
        for (std::size_t i = 0; i < v.size(); ++i) {
          const std::string f = "restricted_boxes[" + std::to_string(i) + "]";
          AssistiveBoxConfig b;
          bool has_center = false, has_size = false;
          Keys(v[i], f, "name, center, half_size, yaw", [&](const std::string& k, const YAML::Node& x) {
            if (k == "name") b.name = String(x, f + ".name", true);
            else if (k == "center") b.center_W = Vector3(x, f + ".center"), has_center = true;
            else if (k == "half_size") b.half_size = Vector3(x, f + ".half_size", Sign::kPositive), has_size = true;
            else if (k == "yaw") b.yaw = Number(x, f + ".yaw");
            else return false;
            return true;
          });
          if (b.name.empty() || !has_center || !has_size) Fail(v[i], f, "needs name, center and half_size");
          for (const AssistiveBoxConfig& other : c.boxes)
            if (other.name == b.name) Fail(v[i], f + ".name", "'" + b.name + "' is used twice");
          c.boxes.push_back(b);
        }
      } else {
        return false;
      }
      return true;
    });
    c.keyboard.X_WK = Eigen::Isometry3d::Identity();
    c.keyboard.X_WK.linear() = Eigen::AngleAxisd(keyboard_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    c.keyboard.X_WK.translation() = keyboard_center;
    try {
      ValidatePaperKeyboardParams(c.keyboard);
      ValidateDwellGoalParams(c.dwell);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path().string() + ": " + e.what());
    }
    return c;
  }
};

}  // namespace

AssistiveConfig LoadAssistiveConfig(const std::filesystem::path& path) { return AssistiveReader(path).Read(); }

}  // namespace marionette
