#include "marionette/config/bimanual_config.h"

#include "yaml_fields.h"

namespace marionette {
namespace {

class BimanualReader : public YamlFields {
 public:
  using YamlFields::YamlFields;

  double Positive(const YAML::Node& n, const std::string& f) const { return Number(n, f, Sign::kPositive); }

  BimanualConfig Read() {
    const YAML::Node root = LoadRoot();
    BimanualConfig c;
    c.source = path();
    Keys(root, "bimanual.yaml", "marker, grasp, hands, approach, transport", [&](const std::string& key, const YAML::Node& v) {
      if (key == "marker") {
        c.marker_line = v.Mark().line + 1;
        Keys(v, "marker", "dictionary, id, size_m", [&](const std::string& k, const YAML::Node& x) {
          if (k == "dictionary") c.marker_dictionary = String(x, "marker.dictionary", true);
          else if (k == "id") {
            const double id = Number(x, "marker.id", Sign::kNonNegative);
            if (id != static_cast<int>(id)) Fail(x, "marker.id", "is " + Scalar(x) + ", expected a whole number");
            c.marker_id = static_cast<int>(id);
          } else if (k == "size_m") {
            c.marker_size_m = Positive(x, "marker.size_m");
            if (c.marker_size_m > 2.0) Fail(x, "marker.size_m", "is " + Scalar(x) + ", expected metres (<= 2)");
          } else return false;
          return true;
        });
      } else if (key == "grasp") {
        Keys(v, "grasp",
             "safety_gain, static_friction, initial_force_n, mass_samples, force_ramp_s, damping, stiffness, "
             "max_correction_speed, lift_m",
             [&](const std::string& k, const YAML::Node& x) {
               const std::string f = "grasp." + k;
               if (k == "safety_gain") {
                 c.grasp.safety_gain = Positive(x, f);
                 if (c.grasp.safety_gain <= 1.0) Fail(x, f, "is " + Scalar(x) + ", expected > 1 (a safety margin)");
               } else if (k == "static_friction") c.grasp.static_friction = Positive(x, f);
               else if (k == "initial_force_n") c.initial_force_n = Positive(x, f);
               else if (k == "mass_samples") {
                 const double n = Positive(x, f);
                 if (n != static_cast<int>(n) || n > 1e6) Fail(x, f, "is " + Scalar(x) + ", expected a whole number of samples");
                 c.mass_samples = static_cast<int>(n);
               } else if (k == "force_ramp_s") c.force_ramp_s = Number(x, f, Sign::kNonNegative);
               else if (k == "damping") c.grasp.damping = Vector(x, f, 3, Sign::kPositive);
               else if (k == "stiffness") c.grasp.stiffness = Vector(x, f, 3, Sign::kNonNegative);
               else if (k == "max_correction_speed") c.grasp.max_correction_speed = Positive(x, f);
               else if (k == "lift_m") c.lift_m = Positive(x, f);
               else return false;
               return true;
             });
      } else if (key == "hands") {
        Keys(v, "hands", "left, right", [&](const std::string& k, const YAML::Node& x) {
          if (k != "left" && k != "right") return false;
          Keys(x, "hands." + k, "site, contact_offset_m, contact_ahead_m", [&](const std::string& kk, const YAML::Node& y) {
            if (kk == "site") (k == "left" ? c.left_site : c.right_site) = String(y, "hands." + k + ".site", true);
            else if (kk == "contact_offset_m")
              (k == "left" ? c.left_contact_offset_m : c.right_contact_offset_m) =
                  Number(y, "hands." + k + ".contact_offset_m", Sign::kNonNegative);
            else if (kk == "contact_ahead_m")
              (k == "left" ? c.left_contact_ahead_m : c.right_contact_ahead_m) = Number(y, "hands." + k + ".contact_ahead_m");
            else return false;
            return true;
          });
          return true;
        });
      } else if (key == "approach") {
        Keys(v, "approach", "widen_m, speed, gain", [&](const std::string& k, const YAML::Node& x) {
          if (k == "widen_m") c.widen_m = Positive(x, "approach.widen_m");
          else if (k == "speed") c.approach_speed = Positive(x, "approach.speed");
          else if (k == "gain") c.approach_gain = Positive(x, "approach.gain");
          else return false;
          return true;
        });
      } else if (key == "transport") {
        Keys(v, "transport", "gain, max_speed, base_gain", [&](const std::string& k, const YAML::Node& x) {
          if (k == "gain") c.transport_gain = Positive(x, "transport.gain");
          else if (k == "max_speed") c.transport_max_speed = Positive(x, "transport.max_speed");
          else if (k == "base_gain") c.base_gain = Number(x, "transport.base_gain", Sign::kNonNegative);
          else return false;
          return true;
        });
      } else {
        return false;
      }
      return true;
    });
    try {
      ValidateBimanualGraspParams(c.grasp);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path().string() + ": " + e.what());
    }
    return c;
  }
};

}  // namespace

BimanualConfig LoadBimanualConfig(const std::filesystem::path& path) { return BimanualReader(path).Read(); }

}  // namespace marionette
