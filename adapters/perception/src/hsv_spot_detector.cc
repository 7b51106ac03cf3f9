#include "marionette/perception/hsv_spot_detector.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {

HsvSpotDetector::HsvSpotDetector(const HsvSpotDetectorParams& params) : params_(params) {
  if (params.min_area_px < 1 || params.max_area_px < params.min_area_px)
    throw std::invalid_argument("hsv detector: need 1 <= min_area_px <= max_area_px");
  if (!(params.threshold >= 0 && params.threshold <= 1)) throw std::invalid_argument("hsv detector: threshold in [0, 1]");
  if (params.num_threads > 0) cv::setNumThreads(params.num_threads);
}

SpotDetection HsvSpotDetector::Detect(const RgbImageView& image) {
  if (!image.rgb || image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("hsv detector: empty image");
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::Mat low, high, red;
  cv::inRange(hsv, cv::Scalar(0, params_.saturation_min, params_.value_min),
              cv::Scalar(params_.hue_low_max, 255, 255), low);
  cv::inRange(hsv, cv::Scalar(params_.hue_high_min, params_.saturation_min, params_.value_min),
              cv::Scalar(180, 255, 255), high);
  cv::bitwise_or(low, high, red);
  // The clipped core: nearly white, right next to red.
  cv::Mat white, near_red;
  cv::inRange(hsv, cv::Scalar(0, 0, params_.white_value_min), cv::Scalar(180, 255, 255), white);
  cv::dilate(red, near_red, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  cv::Mat mask = red | (white & near_red);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  SpotDetection best;
  double best_score = 0.0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < params_.min_area_px || area > params_.max_area_px) continue;
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const double compact = static_cast<double>(area) / (w * h);  // a disc fills ~0.785
    const double aspect = static_cast<double>(std::min(w, h)) / std::max(w, h);
    // Brightness and redness over the blob.
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), w, h);
    const cv::Mat blob = labels(box) == i;
    const cv::Scalar mean_hsv = cv::mean(hsv(box), blob);
    const cv::Scalar mean_rgb = cv::mean(rgb(box), blob);
    const double value = mean_hsv[2] / 255.0;
    const double redness = std::clamp((mean_rgb[0] - 0.5 * (mean_rgb[1] + mean_rgb[2])) / 128.0 + 0.3, 0.0, 1.0);
    const double size = area <= 200 ? 1.0 : 200.0 / area;  // spots are small
    const double score = value * redness * std::min(1.0, compact / 0.6) * std::min(1.0, aspect / 0.5) * size;
    if (score > best_score) {
      best_score = score;
      best.u = centroids.at<double>(i, 0);
      best.v = centroids.at<double>(i, 1);
    }
  }
  best.confidence = std::clamp(best_score, 0.0, 1.0);
  best.detected = best.confidence >= params_.threshold;
  return best;
}

}  // namespace marionette
