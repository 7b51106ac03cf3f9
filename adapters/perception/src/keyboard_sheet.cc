#include "marionette/perception/keyboard_sheet.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace marionette {

void WriteKeyboardSheetPng(const PaperKeyboardParams& params, double pixels_per_m, const std::filesystem::path& path) {
  ValidatePaperKeyboardParams(params);
  if (!(pixels_per_m >= 500.0 && pixels_per_m <= 20000.0))
    throw std::invalid_argument("keyboard sheet: " + std::to_string(pixels_per_m) + " px/m (expected 500..20000)");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  for (const KeyboardButton& k : params.buttons) {
    lo = lo.cwiseMin(k.centre_K - 0.5 * params.button_size);
    hi = hi.cwiseMax(k.centre_K + 0.5 * params.button_size);
  }
  const int width = static_cast<int>(std::lround((hi.x() - lo.x()) * pixels_per_m));
  const int height = static_cast<int>(std::lround((hi.y() - lo.y()) * pixels_per_m));
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const Eigen::Vector2d& p) {  // sheet -> image (rows along -y)
    return cv::Point(static_cast<int>(std::lround((p.x() - lo.x()) * pixels_per_m)),
                     static_cast<int>(std::lround((hi.y() - p.y()) * pixels_per_m)));
  };
  const int line = std::max(2, static_cast<int>(0.003 * pixels_per_m));
  for (const KeyboardButton& k : params.buttons) {
    const cv::Scalar colour = k.action == KeyAction::kLinear ? cv::Scalar(180, 80, 20)   // BGR: blue
                              : k.action == KeyAction::kYaw  ? cv::Scalar(30, 130, 30)   // green
                                                             : cv::Scalar(20, 20, 180);  // red
    const Eigen::Vector2d half = 0.5 * params.button_size - Eigen::Vector2d::Constant(0.004);
    cv::rectangle(image, px(k.centre_K + Eigen::Vector2d(-half.x(), half.y())), px(k.centre_K + Eigen::Vector2d(half.x(), -half.y())),
                  colour, line);
    const double scale = 0.0009 * pixels_per_m * params.button_size.y() / 0.099;  // ~3 cm letters
    const int stroke = std::max(1, static_cast<int>(0.6 * line));
    int baseline = 0;
    const cv::Size size = cv::getTextSize(k.name, cv::FONT_HERSHEY_SIMPLEX, scale, stroke, &baseline);
    const cv::Point c = px(k.centre_K);
    cv::putText(image, k.name, cv::Point(c.x - size.width / 2, c.y + size.height / 2), cv::FONT_HERSHEY_SIMPLEX, scale,
                colour, stroke, cv::LINE_AA);
  }
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error(path.string() + ": cannot write the keyboard sheet");
}

}  // namespace marionette
