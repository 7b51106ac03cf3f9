#pragma once
// PNG files of images held in memory: 8-bit grey/RGB/RGBA images, and depth images either as
// 16-bit millimetres (lossless, for later processing) or colour-mapped for viewing.
//
// Images are row-major with row 0 at the top, channels interleaved. Parent directories are
// created. Throws std::invalid_argument for a bad size or channel count, std::runtime_error
// naming the path when the file cannot be written.

#include <cstdint>
#include <filesystem>

namespace marionette {

// channels: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA; `data` holds width * height * channels bytes.
void WritePng(const std::filesystem::path& path, int width, int height, int channels,
              const std::uint8_t* data);

enum class DepthPngEncoding {
  // 16-bit grey, value = depth in millimetres (rounded, saturating at 65535 = 65.5 m); 0 = no
  // depth. Readers: OpenCV imread(IMREAD_ANYDEPTH), ROS "16UC1" convention.
  kMillimetres16,
  // 8-bit RGB "turbo" colour map, near = red through yellow and green to far = blue, over
  // [min_depth_m, max_depth_m] (0, 0 = the range of the valid pixels); no depth = black.
  kColourMap,
};

// `depth_m`: width * height depths in metres, 0 (or NaN, or negative) = no depth.
void WriteDepthPng(const std::filesystem::path& path, int width, int height, const float* depth_m,
                   DepthPngEncoding encoding = DepthPngEncoding::kColourMap,
                   float min_depth_m = 0.0f, float max_depth_m = 0.0f);

}  // namespace marionette
