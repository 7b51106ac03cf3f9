#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "marionette/config/bimanual_config.h"
#include "marionette/config/haptics_config.h"
#include "marionette/config/robot_config.h"
#include "marionette/config/tpo_config.h"

namespace marionette {
namespace {

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

constexpr const char* kGood = R"(name: test_bot
root_body: base
base: {joints: [bx, by, byaw], max_velocity: [0.5, 0.5, 1.0], max_acceleration: [1, 1, 2]}
gripper: {joint: grip, closed: 0.0, open: 1.0}
joints:
  - {name: shoulder, velocity: 2.0, acceleration: 10, kp: 300, kd: 20}
  - {name: elbow, velocity: 2.0, acceleration: 10, kp: 300, kd: 20, ik: false}
postures:
  home: [0.1, -0.2]
end_effectors:
  right: {site: tip}
)";

TEST(RobotConfig, ReadsAllSections) {
  const RobotConfig c = LoadRobotConfig(Write("marionette_good.yaml", kGood));
  EXPECT_EQ(c.name, "test_bot");
  EXPECT_EQ(c.base_joints[2], "byaw");
  EXPECT_DOUBLE_EQ(c.base_velocity[2], 1.0);
  ASSERT_EQ(c.joints.size(), 2u);
  EXPECT_FALSE(c.joints[1].ik);
  EXPECT_DOUBLE_EQ(c.Posture("home")[1], -0.2);
  EXPECT_EQ(c.end_effectors.at("right").site, "tip");
}

std::string ErrorOf(const std::string& text) {
  const auto path = Write("marionette_bad.yaml", text);
  try {
    LoadRobotConfig(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RobotConfig, ErrorsNameFileLineAndField) {
  std::string bad = kGood;
  bad.replace(bad.find("velocity: 2.0"), 13, "velocity: -1");
  const std::string e1 = ErrorOf(bad);
  EXPECT_NE(e1.find("marionette_bad.yaml:6: joints[0].velocity: is -1, expected a number > 0"), std::string::npos) << e1;
  bad = kGood;
  bad.replace(bad.find("home: [0.1, -0.2]"), 17, "home: [0.1]");
  EXPECT_NE(ErrorOf(bad).find("postures.home: expected a list of 2 numbers"), std::string::npos) << ErrorOf(bad);
  EXPECT_NE(ErrorOf("name: [unclosed").find("malformed YAML"), std::string::npos);
  EXPECT_NE(ErrorOf("name: x\n").find("root_body: missing"), std::string::npos) << ErrorOf("name: x\n");
  EXPECT_NE(ErrorOf(std::string(kGood) + "ik: {damping: abc}\n").find("ik.damping: 'abc' is not a number"),
            std::string::npos);
}

TEST(RobotConfig, TorqueSensorsDefaultsAndErrors) {
  const RobotConfig defaults = LoadRobotConfig(Write("marionette_good.yaml", kGood));
  EXPECT_DOUBLE_EQ(defaults.torque_sensor_noise_std, 0.05);
  const RobotConfig c = LoadRobotConfig(
      Write("marionette_sensors.yaml", std::string(kGood) + "torque_sensors: {noise_std: 0.1, bias_max: 0, resolution: 0.01}\n"));
  EXPECT_DOUBLE_EQ(c.torque_sensor_noise_std, 0.1);
  EXPECT_DOUBLE_EQ(c.torque_sensor_bias_max, 0.0);
  EXPECT_DOUBLE_EQ(c.torque_sensor_resolution, 0.01);
  const std::string negative = ErrorOf(std::string(kGood) + "torque_sensors: {noise_std: -0.1}\n");
  EXPECT_NE(negative.find("torque_sensors.noise_std: is -0.1, expected a number >= 0"), std::string::npos) << negative;
  const std::string unknown = ErrorOf(std::string(kGood) + "torque_sensors: {noise: 0.1}\n");
  EXPECT_NE(unknown.find("torque_sensors.noise: unknown key"), std::string::npos) << unknown;
}

TEST(TpoConfig, ReadsTheShippedCentauroSetUp) {
  const TpoConfig c = LoadTpoConfig(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/tpo.yaml");
  EXPECT_DOUBLE_EQ(c.k_cam, 1.8);
  EXPECT_EQ(c.initial_control_point[1], "right_ee");
  ASSERT_GE(c.control_points.size(), 9u);
  EXPECT_FALSE(c.control_points[0].cartesian);
  EXPECT_EQ(c.control_points[0].twin, "right_ee");
  EXPECT_DOUBLE_EQ(c.admittance_joints.at("j_arm2_7").damping, 0.4);
}

TEST(TpoConfig, ErrorsNameTheControlPointField) {
  const auto path = Write("marionette_tpo_bad.yaml", "base_link: b\ninitial_control_points: {left: a, right: a}\n"
                                                     "control_points:\n  - {name: a, kind: sideways, link: x, joints: [j]}\n");
  try {
    LoadTpoConfig(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("marionette_tpo_bad.yaml:4: control_points[0].kind: 'sideways', expected postural or cartesian"),
              std::string::npos) << e.what();
  }
  const auto twin = Write("marionette_tpo_twin.yaml", "base_link: b\ninitial_control_points: {left: a, right: a}\n"
                                                     "control_points:\n  - {name: a, kind: postural, link: x, joints: [j], twin: zz}\n");
  try {
    LoadTpoConfig(twin);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("twin 'zz' is not a control point"), std::string::npos) << e.what();
  }
}

TEST(TpoConfig, VtrSectionIsReadAndChecked) {
  const TpoConfig c = LoadTpoConfig(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/tpo.yaml");
  ASSERT_TRUE(c.vtr.present);
  EXPECT_FALSE(c.vtr.enabled);
  EXPECT_EQ(c.vtr.control_points.front(), "left_ee");
  EXPECT_EQ(c.vtr.planar_control_point, "locomotion");
  EXPECT_EQ(c.vtr.height_control_point, "squat");
  EXPECT_GT(c.vtr.delta.minCoeff(), 0.0);
  const std::string head = "base_link: b\ninitial_control_points: {left: a, right: a}\n"
                           "control_points:\n  - {name: a, kind: postural, link: x, joints: [j]}\n";
  auto error = [&](const std::string& name, const std::string& vtr) {
    try {
      LoadTpoConfig(Write(name, head + vtr));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("marionette_vtr1.yaml", "vtr: {control_points: [a], d: [0.1, 0.1, 0.05], delta: [0.05, 0.05, 0.1]}\n")
                .find("marionette_vtr1.yaml:5: vtr.d: d.z - delta.z < 0"),
            std::string::npos)
      << error("marionette_vtr1.yaml", "");
  EXPECT_NE(error("marionette_vtr2.yaml", "vtr: {control_points: [zz]}\n").find("vtr.control_points: 'zz' is not a control point"),
            std::string::npos);
  EXPECT_NE(error("marionette_vtr3.yaml", "vtr: {control_points: [a], delta: [0.1, 0, 0.1]}\n").find("vtr.delta[1]"),
            std::string::npos);
  EXPECT_NE(error("marionette_vtr4.yaml", "vtr: {control_points: [a], enabled: yes please}\n").find("vtr.enabled"),
            std::string::npos);
  EXPECT_NE(error("marionette_vtr5.yaml", "vtr: {control_points: [a], speed: 3}\n").find("unknown key 'speed'"),
            std::string::npos);
  EXPECT_NE(error("marionette_vtr6.yaml", "vtr: {control_points: [a], normalised: true, d: [0.98, 0.5, 0.5]}\n")
                .find("within [0, 1]"),
            std::string::npos);
  EXPECT_NE(error("marionette_vtr7.yaml", "vtr: {d: [0.2, 0.2, 0.2]}\n").find("vtr.control_points: missing"),
            std::string::npos);
}

TEST(HapticsConfig, ShippedMappingIsTheThesisAndBadFieldsAreNamed) {
  const HapticMappingParams p = LoadHapticsConfig(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/tpo.yaml");
  EXPECT_EQ(p.belts[1][1].source, SqueezeSource::kGripperForce);
  EXPECT_EQ(p.belts[0][1].source, SqueezeSource::kExternalForce);
  EXPECT_EQ(p.buttons[0][1], ButtonAction::kToggleControlPoint);
  EXPECT_EQ(p.buttons[1][1], ButtonAction::kToggleGripper);
  const HapticMappingParams custom = LoadHapticsConfig(Write("marionette_haptics0.yaml",
      "haptics:\n  belts: {left: {finger: {source: none}}, right: {forearm: {full_scale_n: 25}}}\n"
      "  buttons: {left: [none, force]}\n  moving_speed: 0.05\n"));
  EXPECT_EQ(custom.belts[0][1].source, SqueezeSource::kNone);
  EXPECT_DOUBLE_EQ(custom.belts[1][0].full_scale_n, 25.0);
  EXPECT_EQ(custom.belts[1][0].source, SqueezeSource::kVirtualForce);  // the rest stays the thesis's
  EXPECT_EQ(custom.buttons[0][1], ButtonAction::kToggleForce);
  EXPECT_DOUBLE_EQ(custom.moving_speed, 0.05);
  auto error = [&](const std::string& name, const std::string& text) {
    try {
      LoadHapticsConfig(Write(name, text));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("marionette_haptics1.yaml", "haptics:\n  belts: {right: {forearm: {source: temperature}}}\n")
                .find("marionette_haptics1.yaml:2: haptics.belts.right.forearm.source: 'temperature'"),
            std::string::npos);
  EXPECT_NE(error("marionette_haptics2.yaml", "haptics:\n  belts: {right: {forearm: {full_scale_n: 0}}}\n")
                .find("haptics.belts.right.forearm.full_scale_n: is 0, expected a number > 0"),
            std::string::npos);
  EXPECT_NE(error("marionette_haptics3.yaml", "haptics:\n  buttons: {right: [force]}\n").find("haptics.buttons.right: expected two actions"),
            std::string::npos);
  EXPECT_NE(error("marionette_haptics4.yaml", "haptics:\n  buttons: {middle: [force, force]}\n").find("unknown arm 'middle'"),
            std::string::npos);
  EXPECT_NE(error("marionette_haptics5.yaml", "haptics:\n  belts: {left: {knee: {}}}\n").find("unknown place 'knee'"),
            std::string::npos);
  EXPECT_NE(error("marionette_haptics6.yaml", "haptics:\n  belts: {left: {finger: {full_scale_n: 5, deadband_n: 6}}}\n")
                .find("deadband_n must be below full_scale_n"),
            std::string::npos);
}

TEST(BimanualConfig, ReadsTheShippedSetUpAndNamesBadFields) {
  const BimanualConfig c =
      LoadBimanualConfig(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/bimanual.yaml");
  EXPECT_DOUBLE_EQ(c.marker_size_m, 0.10);
  EXPECT_DOUBLE_EQ(c.initial_force_n, 45.0);
  EXPECT_DOUBLE_EQ(c.grasp.safety_gain, 1.4);
  EXPECT_DOUBLE_EQ(c.grasp.static_friction, 0.6);
  EXPECT_DOUBLE_EQ(c.grasp.damping.x(), 2500.0);
  EXPECT_DOUBLE_EQ(c.grasp.stiffness.z(), 200.0);
  auto error = [](const std::string& name, const std::string& text) {
    try {
      LoadBimanualConfig(Write(name, text));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("marionette_bi1.yaml", "marker:\n  id: 7\n  size_m: ten cm\n")
                .find("marionette_bi1.yaml:3: marker.size_m: 'ten cm' is not a number"),
            std::string::npos)
      << error("marionette_bi1.yaml", "marker:\n  id: 7\n  size_m: ten cm\n");
  EXPECT_NE(error("marionette_bi2.yaml", "marker: {size_m: -0.1}\n").find("marker.size_m"), std::string::npos);
  EXPECT_NE(error("marionette_bi3.yaml", "marker: {id: 2.5}\n").find("marker.id"), std::string::npos);
  EXPECT_NE(error("marionette_bi4.yaml", "grasp: {safety_gain: 0.8}\n").find("grasp.safety_gain"), std::string::npos);
  EXPECT_NE(error("marionette_bi5.yaml", "grasp: {damping: [1, 2]}\n").find("grasp.damping"), std::string::npos);
  EXPECT_NE(error("marionette_bi6.yaml", "grip: {}\n").find("unknown key 'grip'"), std::string::npos);
}

}  // namespace
}  // namespace marionette
