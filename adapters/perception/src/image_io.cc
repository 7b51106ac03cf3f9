#include "marionette/perception/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

namespace marionette {

namespace {

// The file as 8-bit channels, as stored (OpenCV's BGR/BGRA order); grey-scale rejected.
cv::Mat ReadColour8(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(name + ": no such file");
  if (std::filesystem::file_size(path) == 0) throw std::runtime_error(name + ": empty file, expected a PNG or JPEG image");
  cv::Mat m = cv::imread(name, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw std::runtime_error(name + ": not a readable PNG/JPEG image (corrupt or unsupported format)");
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 257.0);
  if (m.depth() != CV_8U) throw std::runtime_error(name + ": expected 8 or 16 bits per channel");
  if (m.channels() <= 2)
    throw std::runtime_error(name + ": grey-scale image; the laser detector needs a colour (RGB) image");
  return m;
}

}  // namespace

RgbImage ReadRgbImage(const std::filesystem::path& path) {
  const std::string name = path.string();
  const cv::Mat m = ReadColour8(path);
  cv::Mat rgb;
  if (m.channels() == 3) cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  else if (m.channels() == 4) cv::cvtColor(m, rgb, cv::COLOR_BGRA2RGB);
  else throw std::runtime_error(name + ": " + std::to_string(m.channels()) + " channels, expected 3 (RGB) or 4 (RGBA)");
  RgbImage out;
  out.width = rgb.cols;
  out.height = rgb.rows;
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return out;
}

RgbaImage ReadRgbaImage(const std::filesystem::path& path) {
  const std::string name = path.string();
  const cv::Mat m = ReadColour8(path);
  if (m.channels() != 4)
    throw std::runtime_error(name + ": no alpha channel; an object picture must be a PNG with the object cut out (the rest transparent)");
  cv::Mat rgba;
  cv::cvtColor(m, rgba, cv::COLOR_BGRA2RGBA);
  double max_alpha = 0;
  cv::Mat alpha;
  cv::extractChannel(rgba, alpha, 3);
  cv::minMaxLoc(alpha, nullptr, &max_alpha);
  if (max_alpha <= 0) throw std::runtime_error(name + ": fully transparent, no object in it");
  RgbaImage out;
  out.width = rgba.cols;
  out.height = rgba.rows;
  out.rgba.assign(rgba.data, rgba.data + rgba.total() * 4);
  return out;
}

void WriteRgbImage(const std::filesystem::path& path, const RgbImage& image, int jpeg_quality) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::runtime_error(path.string() + ": image buffer does not match its size");
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<int> options;
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".jpg" || ext == ".jpeg") options = {cv::IMWRITE_JPEG_QUALITY, std::clamp(jpeg_quality, 0, 100)};
  if (!cv::imwrite(path.string(), bgr, options)) throw std::runtime_error(path.string() + ": could not write the image");
}

void WriteRgbaImage(const std::filesystem::path& path, const RgbaImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::runtime_error(path.string() + ": image buffer does not match its size");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png") throw std::runtime_error(path.string() + ": a picture with transparency is written as .png");
  const cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  if (!cv::imwrite(path.string(), bgra)) throw std::runtime_error(path.string() + ": could not write the image");
}

std::vector<std::filesystem::path> ListImages(const std::filesystem::path& directory) {
  if (!std::filesystem::is_directory(directory)) throw std::runtime_error(directory.string() + ": no such directory");
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace marionette
