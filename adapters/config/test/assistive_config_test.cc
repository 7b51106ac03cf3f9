// assistive.yaml: the shipped file loads with the thesis's numbers; bad values name the file, the
// line and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "marionette/config/assistive_config.h"

namespace marionette {
namespace {

const std::filesystem::path kShipped = std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/assistive_arm/assistive.yaml";

std::filesystem::path WriteVariant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(kShipped);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(AssistiveConfig, ShippedFileHasTheThesisNumbers) {
  const AssistiveConfig c = LoadAssistiveConfig(kShipped);
  EXPECT_EQ(c.tool_site, "right_tip");
  EXPECT_DOUBLE_EQ(c.dwell.dwell_s, 3.0);
  EXPECT_DOUBLE_EQ(c.dwell.radius_m, 0.04);
  EXPECT_DOUBLE_EQ(c.keyboard.press_s, 1.0);
  EXPECT_DOUBLE_EQ(c.keyboard.linear_speed, 0.025);
  EXPECT_DOUBLE_EQ(c.keyboard.yaw_speed, 0.25);
  EXPECT_NEAR(c.keyboard.X_WK.translation().z(), 0.7505, 1e-12);
  EXPECT_EQ(c.planner, "RRTConnect");
  ASSERT_EQ(c.boxes.size(), 2u);
  EXPECT_EQ(c.boxes[1].name, "user");
  EXPECT_DOUBLE_EQ(c.octomap_resolution_m, 0.02);
}

void ExpectError(const std::filesystem::path& path, const std::string& field, const std::string& what) {
  try {
    LoadAssistiveConfig(path);
    FAIL() << "no error for " << field;
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path.string() + ":"), std::string::npos) << m;
    EXPECT_NE(m.find(field), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(AssistiveConfig, BadValuesNameTheField) {
  ExpectError(WriteVariant("a1.yaml", "time_s: 3.0", "time_s: -3"), "dwell.time_s", "> 0");
  ExpectError(WriteVariant("a2.yaml", "velocity_scale: 0.5", "velocity_scale: 2"), "planning.velocity_scale", "<= 1");
  ExpectError(WriteVariant("a3.yaml", "half_size: [0.6, 0.4, 0.385]", "half_size: [0.6, 0, 0.385]"),
              "restricted_boxes[0].half_size[1]", "> 0");
  ExpectError(WriteVariant("a4.yaml", "{name: user,", "{name: table,"), "restricted_boxes[1].name", "twice");
  ExpectError(WriteVariant("a5.yaml", "pixel_stride: 4", "pixel_stride: 2.5"), "octomap.pixel_stride", "whole number");
  ExpectError(WriteVariant("a6.yaml", "crop_max: [0.7, 0.5, 1.70]", "crop_max: [0.7, 0.5, 0.6]"), "octomap.crop_max", "crop_min");
  ExpectError(WriteVariant("a7.yaml", "dwell:", "dwel:"), "assistive.yaml", "unknown key 'dwel'");
  ExpectError(WriteVariant("a8.yaml", "radius_m: 0.04", "radius_m: abc"), "dwell.radius_m", "not a number");
}

}  // namespace
}  // namespace marionette
