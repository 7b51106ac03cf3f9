#include "marionette/perception/aruco_marker.h"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace marionette {
namespace {

struct NamedDictionary {
  const char* name;
  int id;
  int size;  // markers in it
};
constexpr NamedDictionary kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50, 50},       {"DICT_4X4_100", cv::aruco::DICT_4X4_100, 100},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50, 50},       {"DICT_5X5_100", cv::aruco::DICT_5X5_100, 100},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50, 50},       {"DICT_6X6_250", cv::aruco::DICT_6X6_250, 250},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL, 1024},
};

const NamedDictionary* FindDictionary(const std::string& name) {
  for (const NamedDictionary& d : kDictionaries)
    if (name == d.name) return &d;
  return nullptr;
}

}  // namespace

void ValidateArucoMarkerParams(const ArucoMarkerParams& p) {
  const NamedDictionary* d = FindDictionary(p.dictionary);
  if (!d) {
    std::string names;
    for (const NamedDictionary& k : kDictionaries) names += (names.empty() ? "" : ", ") + std::string(k.name);
    throw std::invalid_argument("marker.dictionary: '" + p.dictionary + "' is not a known ArUco dictionary (expected " +
                                names + ")");
  }
  if (p.id < 0 || p.id >= d->size)
    throw std::invalid_argument("marker.id: " + std::to_string(p.id) + " is not in " + p.dictionary + " (expected 0.." +
                                std::to_string(d->size - 1) + ")");
  if (!std::isfinite(p.size_m) || !(p.size_m > 0.0) || p.size_m > 2.0)
    throw std::invalid_argument("marker.size_m: " + std::to_string(p.size_m) +
                                " is not a marker side (expected metres, > 0 and <= 2)");
}

ArucoMarkerDetector::ArucoMarkerDetector(ArucoMarkerParams params) : params_(std::move(params)) {
  ValidateArucoMarkerParams(params_);
  dictionary_ = FindDictionary(params_.dictionary)->id;
}

std::optional<MarkerObservation> ArucoMarkerDetector::Detect(const RgbImageView& image,
                                                             const CameraIntrinsics& in) const {
  if (image.rgb == nullptr || image.width <= 0 || image.height <= 0) return std::nullopt;
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(dictionary_);
  cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  // A marker on a small plate: the plate's outline and the marker's black square are close
  // nested candidates, and the default spacing filter (0.05 of the perimeter) drops the marker.
  parameters->minMarkerDistanceRate = 0.01;
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners, rejected;
  cv::aruco::detectMarkers(grey, dictionary, corners, ids, parameters, rejected);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] != params_.id) continue;
    const double h = 0.5 * params_.size_m;
    const std::vector<cv::Point3d> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    std::vector<cv::Point2d> pixels;
    for (const cv::Point2f& c : corners[i]) pixels.emplace_back(c.x, c.y);
    const cv::Matx33d K(in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1);
    cv::Vec3d rvec, tvec;
    if (!cv::solvePnP(object, pixels, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE)) return std::nullopt;
    cv::solvePnPRefineLM(object, pixels, K, cv::noArray(), rvec, tvec);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(object, rvec, tvec, K, cv::noArray(), projected);
    MarkerObservation o;
    o.id = ids[i];
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      o.corners_px[k] = Eigen::Vector2d(pixels[k].x, pixels[k].y);
      sum += std::pow(projected[k].x - pixels[k].x, 2) + std::pow(projected[k].y - pixels[k].y, 2);
    }
    o.reprojection_error_px = std::sqrt(sum / 4.0);
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    Eigen::Matrix3d R_CM;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_CM(r, c) = R(r, c);
    o.X_CM.linear() = R_CM;
    o.X_CM.translation() = Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
    return o;
  }
  return std::nullopt;
}

void WriteArucoMarkerPng(const ArucoMarkerParams& params, int marker_px, int margin_px,
                         const std::filesystem::path& path, bool transposed) {
  ValidateArucoMarkerParams(params);
  if (marker_px < 16 || marker_px > 4096 || margin_px < 0 || margin_px > 4096)
    throw std::invalid_argument("marker image: marker_px " + std::to_string(marker_px) + ", margin_px " +
                                std::to_string(margin_px) + " (expected 16..4096 and 0..4096)");
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(FindDictionary(params.dictionary)->id), params.id, marker_px,
                        marker, 1);
  cv::Mat image(marker_px + 2 * margin_px, marker_px + 2 * margin_px, CV_8UC1, cv::Scalar(255));
  if (transposed) marker = marker.t();
  marker.copyTo(image(cv::Rect(margin_px, margin_px, marker_px, marker_px)));
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error(path.string() + ": cannot write the marker image");
}

}  // namespace marionette
