#include "marionette/config/haptics_config.h"

#include "yaml_fields.h"

namespace marionette {
namespace {

class HapticsReader : public YamlFields {
 public:
  using YamlFields::YamlFields;

  HapticMappingParams Read() const {
    const YAML::Node root = LoadRoot();
    HapticMappingParams p = ThesisHapticMapping();
    const YAML::Node h = root["haptics"];
    if (!h) return p;
    if (!h.IsMap()) Fail(h, "haptics", "expected a mapping (belts, buttons, moving_speed)");
    for (const auto& item : h) {
      const std::string key = item.first.as<std::string>();
      if (key == "belts") Belts(item.second, &p);
      else if (key == "buttons") Buttons(item.second, &p);
      else if (key == "moving_speed") p.moving_speed = Number(item.second, "haptics.moving_speed", Sign::kNonNegative);
      else Fail(item.first, "haptics", "unknown key '" + key + "' (expected belts, buttons, moving_speed)");
    }
    const std::string error = ValidateHapticMapping(p);
    if (!error.empty()) Fail(h, "haptics", error);
    return p;
  }

 private:
  int Arm(const YAML::Node& key, const std::string& field) const {
    const std::string a = key.as<std::string>();
    if (a == "left") return 0;
    if (a == "right") return 1;
    Fail(key, field, "unknown arm '" + a + "' (expected left or right)");
  }

  void Belts(const YAML::Node& node, HapticMappingParams* p) const {
    if (!node.IsMap()) Fail(node, "haptics.belts", "expected {left: {...}, right: {...}}");
    for (const auto& arm_item : node) {
      const int arm = Arm(arm_item.first, "haptics.belts");
      const std::string arm_field = "haptics.belts." + arm_item.first.as<std::string>();
      if (!arm_item.second.IsMap()) Fail(arm_item.second, arm_field, "expected {forearm: {...}, finger: {...}}");
      for (const auto& place_item : arm_item.second) {
        const std::string place_name = place_item.first.as<std::string>();
        const std::string field = arm_field + "." + place_name;
        int place = place_name == "forearm" ? 0 : place_name == "finger" ? 1 : -1;
        if (place < 0) Fail(place_item.first, arm_field, "unknown place '" + place_name + "' (expected forearm or finger)");
        BeltMapping& b = p->belts[arm][place];
        const YAML::Node belt = place_item.second;
        if (!belt.IsMap()) Fail(belt, field, "expected {source, full_scale_n, deadband_n}");
        for (const auto& f : belt) {
          const std::string k = f.first.as<std::string>();
          if (k == "source") {
            const std::string s = Scalar(f.second);
            if (s == "none") b.source = SqueezeSource::kNone;
            else if (s == "virtual_force") b.source = SqueezeSource::kVirtualForce;
            else if (s == "gripper_force") b.source = SqueezeSource::kGripperForce;
            else if (s == "external_force") b.source = SqueezeSource::kExternalForce;
            else Fail(f.second, field + ".source", "'" + s + "' (expected none, virtual_force, gripper_force or external_force)");
          } else if (k == "full_scale_n") {
            b.full_scale_n = Number(f.second, field + ".full_scale_n", Sign::kPositive);
          } else if (k == "deadband_n") {
            b.deadband_n = Number(f.second, field + ".deadband_n", Sign::kNonNegative);
          } else {
            Fail(f.first, field, "unknown key '" + k + "' (expected source, full_scale_n, deadband_n)");
          }
        }
        if (!(b.deadband_n < b.full_scale_n)) Fail(belt, field, "deadband_n must be below full_scale_n");
      }
    }
  }

  void Buttons(const YAML::Node& node, HapticMappingParams* p) const {
    if (!node.IsMap()) Fail(node, "haptics.buttons", "expected {left: [B1, B2], right: [B1, B2]}");
    for (const auto& arm_item : node) {
      const int arm = Arm(arm_item.first, "haptics.buttons");
      const std::string field = "haptics.buttons." + arm_item.first.as<std::string>();
      const YAML::Node list = arm_item.second;
      if (!list.IsSequence() || list.size() != 2) Fail(list, field, "expected two actions [B1, B2]");
      for (std::size_t b = 0; b < 2; ++b) {
        const std::string a = Scalar(list[b]);
        ButtonAction action = ButtonAction::kNone;
        if (a == "force") action = ButtonAction::kToggleForce;
        else if (a == "gripper") action = ButtonAction::kToggleGripper;
        else if (a == "control_point") action = ButtonAction::kToggleControlPoint;
        else if (a != "none") Fail(list[b], field, "'" + a + "' (expected none, force, gripper or control_point)");
        p->buttons[arm][b] = action;
      }
    }
  }
};

}  // namespace

HapticMappingParams LoadHapticsConfig(const std::filesystem::path& tpo_yaml) { return HapticsReader(tpo_yaml).Read(); }

}  // namespace marionette
