#include "marionette/report/png_file.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

// The one definition of stb_image_write in Marionette, kept private to this file (static) so
// that it cannot clash with another copy, e.g. Debian's libstb.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace marionette {
namespace {

void CheckImage(const std::filesystem::path& path, int width, int height, int channels,
                const void* data) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535 || channels < 1 ||
      channels > 4 || data == nullptr) {
    throw std::invalid_argument("WritePng " + path.string() + ": bad image " +
                                std::to_string(width) + "x" + std::to_string(height) + "x" +
                                std::to_string(channels) + (data == nullptr ? " (no data)" : "") +
                                "; expected 1..65535 pixels a side, 1..4 channels");
  }
  if (path.has_parent_path()) {
    std::error_code ignored;
    std::filesystem::create_directories(path.parent_path(), ignored);
  }
}

// PNG chunk CRC-32 (ISO 3309, as zlib's crc32).
std::uint32_t Crc32(const std::uint8_t* bytes, std::size_t size, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ bytes[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void AppendBigEndian32(std::vector<std::uint8_t>* out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back((value >> shift) & 0xFF);
}

void AppendChunk(std::vector<std::uint8_t>* png, const char type[4], const std::uint8_t* data,
                 std::size_t size) {
  AppendBigEndian32(png, static_cast<std::uint32_t>(size));
  const std::size_t type_start = png->size();
  png->insert(png->end(), type, type + 4);
  png->insert(png->end(), data, data + size);
  AppendBigEndian32(png, Crc32(png->data() + type_start, size + 4));
}

// A 16-bit greyscale PNG (stb_image_write only writes 8 bits): rows with the "Sub" filter,
// compressed with stb's zlib.
void Write16BitGreyPng(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::uint16_t>& samples) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 2;
  std::vector<std::uint8_t> filtered((row_bytes + 1) * height);
  std::vector<std::uint8_t> raw(row_bytes);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::uint16_t sample = samples[static_cast<std::size_t>(v) * width + u];
      raw[2 * u] = sample >> 8;
      raw[2 * u + 1] = sample & 0xFF;
    }
    std::uint8_t* out = filtered.data() + (row_bytes + 1) * v;
    out[0] = 1;  // Sub: each byte minus the byte one pixel (2 bytes) to the left
    for (std::size_t i = 0; i < row_bytes; ++i) {
      out[1 + i] = static_cast<std::uint8_t>(raw[i] - (i >= 2 ? raw[i - 2] : 0));
    }
  }
  int compressed_size = 0;
  unsigned char* compressed =
      stbi_zlib_compress(filtered.data(), static_cast<int>(filtered.size()), &compressed_size, 8);
  if (compressed == nullptr)
    throw std::runtime_error("WriteDepthPng " + path.string() + ": zlib failed");

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> header;
  AppendBigEndian32(&header, static_cast<std::uint32_t>(width));
  AppendBigEndian32(&header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {16, 0, 0, 0, 0});  // bit depth 16, greyscale, deflate, no interlace
  AppendChunk(&png, "IHDR", header.data(), header.size());
  AppendChunk(&png, "IDAT", compressed, static_cast<std::size_t>(compressed_size));
  AppendChunk(&png, "IEND", nullptr, 0);
  std::free(compressed);

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("WriteDepthPng: cannot open " + path.string() + ": " +
                             std::strerror(errno));
  }
  const bool written = std::fwrite(png.data(), 1, png.size(), file) == png.size();
  if (std::fclose(file) != 0 || !written) {
    throw std::runtime_error("WriteDepthPng: error writing " + path.string());
  }
}

// Google's polynomial approximation of the Turbo colour map, x in [0, 1] (0 = dark blue).
std::array<std::uint8_t, 3> Turbo(double x) {
  x = std::clamp(x, 0.0, 1.0);
  const double x2 = x * x, x3 = x2 * x, x4 = x2 * x2, x5 = x4 * x;
  const double r = 0.13572138 + 4.61539260 * x - 42.66032258 * x2 + 132.13108234 * x3 -
                   152.94239396 * x4 + 59.28637943 * x5;
  const double g = 0.09140261 + 2.19418839 * x + 4.84296658 * x2 - 14.18503333 * x3 +
                   4.27729857 * x4 + 2.82956604 * x5;
  const double b = 0.10667330 + 12.64194608 * x - 60.58204836 * x2 + 110.36276771 * x3 -
                   89.90310912 * x4 + 27.34824973 * x5;
  auto to_byte = [](double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
  };
  return {to_byte(r), to_byte(g), to_byte(b)};
}

bool IsValidDepth(float depth) { return std::isfinite(depth) && depth > 0.0f; }

}  // namespace

void WritePng(const std::filesystem::path& path, int width, int height, int channels,
              const std::uint8_t* data) {
  CheckImage(path, width, height, channels, data);
  if (stbi_write_png(path.c_str(), width, height, channels, data, width * channels) == 0) {
    throw std::runtime_error("WritePng: cannot write " + path.string() + ": " +
                             std::strerror(errno));
  }
}

void WriteDepthPng(const std::filesystem::path& path, int width, int height, const float* depth_m,
                   DepthPngEncoding encoding, float min_depth_m, float max_depth_m) {
  CheckImage(path, width, height, 1, depth_m);
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  if (encoding == DepthPngEncoding::kMillimetres16) {
    std::vector<std::uint16_t> millimetres(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      millimetres[i] = IsValidDepth(depth_m[i])
                           ? static_cast<std::uint16_t>(std::min(
                                 65535.0, std::round(static_cast<double>(depth_m[i]) * 1000.0)))
                           : 0;
    }
    Write16BitGreyPng(path, width, height, millimetres);
    return;
  }

  // Colour map over the requested range, or over the valid pixels.
  double low = min_depth_m, high = max_depth_m;
  if (!(high > low)) {
    low = INFINITY;
    high = -INFINITY;
    for (std::size_t i = 0; i < pixels; ++i) {
      if (!IsValidDepth(depth_m[i])) continue;
      low = std::min(low, static_cast<double>(depth_m[i]));
      high = std::max(high, static_cast<double>(depth_m[i]));
    }
    if (!(high > low)) high = low + 1.0;  // flat or empty image
  }
  std::vector<std::uint8_t> rgb(pixels * 3, 0);
  for (std::size_t i = 0; i < pixels; ++i) {
    if (!IsValidDepth(depth_m[i])) continue;
    // Turbo's darkest ends (x < 0.1, x > 0.95) are left out so that no depth stays distinct.
    const double nearness = 1.0 - std::clamp((depth_m[i] - low) / (high - low), 0.0, 1.0);
    const auto colour = Turbo(0.1 + 0.85 * nearness);
    std::copy(colour.begin(), colour.end(), rgb.begin() + 3 * i);
  }
  WritePng(path, width, height, 3, rgb.data());
}

}  // namespace marionette
