// Specification of WritePng / WriteDepthPng, read back with stb_image as a second decoder.

#include "marionette/report/png_file.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace marionette {
namespace {

std::filesystem::path FreshDirectory(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("marionette_png_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(WritePng, RoundTripsRgbWithRowZeroAtTop) {
  // 3 x 2 image: top row red green blue, bottom row white grey black.
  const std::vector<std::uint8_t> rgb = {255, 0,   0,   0,   255, 0,   0, 0, 255,
                                         255, 255, 255, 128, 128, 128, 0, 0, 0};
  const auto png = FreshDirectory("rgb") / "image.png";
  WritePng(png, 3, 2, 3, rgb.data());
  int width = 0, height = 0, channels = 0;
  stbi_uc* read = stbi_load(png.c_str(), &width, &height, &channels, 0);
  ASSERT_NE(read, nullptr) << stbi_failure_reason();
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  EXPECT_EQ(channels, 3);
  EXPECT_EQ(std::vector<std::uint8_t>(read, read + rgb.size()), rgb);
  stbi_image_free(read);
}

TEST(WriteDepthPng, MillimetresSixteenBitRoundTrip) {
  const std::vector<float> depth = {0.0f, 1.2344f, 0.001f, 70.0f, -1.0f, 0.5f};
  const auto png = FreshDirectory("depth16") / "depth.png";
  WriteDepthPng(png, 3, 2, depth.data(), DepthPngEncoding::kMillimetres16);
  int width = 0, height = 0, channels = 0;
  ASSERT_TRUE(stbi_is_16_bit(png.c_str()));
  stbi_us* read = stbi_load_16(png.c_str(), &width, &height, &channels, 0);
  ASSERT_NE(read, nullptr) << stbi_failure_reason();
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  EXPECT_EQ(channels, 1);
  // No depth -> 0, millimetres rounded, saturated at 65535, negative -> 0.
  EXPECT_EQ(std::vector<std::uint16_t>(read, read + 6),
            (std::vector<std::uint16_t>{0, 1234, 1, 65535, 0, 500}));
  stbi_image_free(read);
}

TEST(WriteDepthPng, ColourMapIsBlackWithoutDepthAndRedNear) {
  const std::vector<float> depth = {0.0f, 1.0f, 2.0f, 3.0f};
  const auto png = FreshDirectory("depth_colour") / "depth.png";
  WriteDepthPng(png, 4, 1, depth.data());
  int width = 0, height = 0, channels = 0;
  stbi_uc* read = stbi_load(png.c_str(), &width, &height, &channels, 3);
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(read[0] + read[1] + read[2], 0);  // no depth: black
  EXPECT_GT(read[3], read[5]);                // nearest: red over blue
  EXPECT_GT(read[11], read[9]);               // farthest: blue over red
  stbi_image_free(read);
}

TEST(WritePng, RejectsBadChannelCountNamingPath) {
  const std::vector<std::uint8_t> data(100);
  try {
    WritePng("/tmp/x.png", 5, 5, 5, data.data());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/x.png: bad image 5x5x5"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(WritePng("/proc/marionette/x.png", 2, 2, 1, data.data()), std::runtime_error);
}

}  // namespace
}  // namespace marionette
