#pragma once
// Reading and writing images for the perception commands (OpenCV inside). Errors name the file
// and what was wrong: not readable, not an image (corrupt), unexpected channel layout.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "marionette/core/laser/spot_detector.h"

namespace marionette {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // R G B interleaved, row 0 at the top
  RgbImageView view() const { return RgbImageView{width, height, rgb.data()}; }
};

// A picture with transparency: R G B A interleaved (A = 255 opaque), row 0 at the top.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// Reads a .png/.jpg (8-bit). Grey-scale images are rejected (a laser detector needs colour:
// the message says so); 4-channel images lose alpha; 16-bit images are scaled to 8 bits.
// Throws std::runtime_error "FILE: reason".
RgbImage ReadRgbImage(const std::filesystem::path& path);
// Reads a colour PNG with an alpha channel (an object photographed and cut out, the rest
// transparent); 16-bit images are scaled to 8 bits. Throws std::runtime_error "FILE: reason" when
// it is not readable, grey-scale, has no alpha channel, or is fully transparent.
RgbaImage ReadRgbaImage(const std::filesystem::path& path);
// Writes .png or .jpg (quality 0..100 for JPEG). Throws std::runtime_error on failure.
void WriteRgbImage(const std::filesystem::path& path, const RgbImage& image, int jpeg_quality = 90);
// Writes a PNG with its alpha channel (the extension must be .png: JPEG has no transparency).
// Throws std::runtime_error on failure.
void WriteRgbaImage(const std::filesystem::path& path, const RgbaImage& image);
// The .png/.jpg/.jpeg files of a directory (not recursive), sorted by name. Throws when the
// directory does not exist.
std::vector<std::filesystem::path> ListImages(const std::filesystem::path& directory);

}  // namespace marionette
