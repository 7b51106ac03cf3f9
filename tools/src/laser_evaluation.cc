#include "marionette/tools/laser_evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>

#include "marionette/perception/image_io.h"

namespace marionette {
namespace {

struct Tally {
  int tp = 0, fp = 0, fn = 0, empty_images = 0, fp_on_empty = 0, spot_images = 0;
  std::vector<double> errors;
  nlohmann::json Json() const {
    const double precision = tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 0.0;
    const double recall = spot_images > 0 ? static_cast<double>(tp) / spot_images : 0.0;
    std::vector<double> e = errors;
    std::sort(e.begin(), e.end());
    auto quantile = [&](double q) { return e.empty() ? nlohmann::json(nullptr) : nlohmann::json(e[std::min(e.size() - 1, static_cast<std::size_t>(q * e.size()))]); };
    return {{"images_with_spot", spot_images},
            {"images_without_spot", empty_images},
            {"true_positives", tp},
            {"false_positives", fp},
            {"false_negatives", fn},
            {"precision", precision},
            {"recall", recall},
            {"f1", precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0},
            {"false_positive_rate_no_spot", empty_images > 0 ? static_cast<double>(fp_on_empty) / empty_images : 0.0},
            {"median_error_px", quantile(0.5)},
            {"p95_error_px", quantile(0.95)}};
  }
};

std::string DistanceBand(double d) {
  if (d <= 0) return "unknown";
  if (d < 0.75) return "0.3-0.75m";
  if (d < 1.5) return "0.75-1.5m";
  return "1.5-3m+";
}

// Calls fn(label, image, radius) for each labelled image of `dir` that can be read and has the
// labelled size (radius: the match radius scaled to its width); the others are listed in
// `skipped` with the reason (naming the file).
template <typename Fn>
int ForEachLabelledImage(const std::filesystem::path& dir, const LaserEvaluationOptions& options, nlohmann::json& skipped,
                         const Fn& fn) {
  std::vector<LaserLabel> labels = ReadLaserDataset(dir);
  if (options.max_images > 0 && static_cast<int>(labels.size()) > options.max_images) labels.resize(options.max_images);
  int evaluated = 0;
  for (const LaserLabel& label : labels) {
    RgbImage image;
    try {
      image = ReadRgbImage(dir / label.file);
    } catch (const std::exception& e) {
      skipped.push_back({{"image", label.file}, {"reason", e.what()}});
      continue;
    }
    if (label.width > 0 && label.height > 0 && (image.width != label.width || image.height != label.height)) {
      skipped.push_back({{"image", label.file},
                         {"reason", (dir / label.file).string() + ": " + std::to_string(image.width) + "x" +
                                        std::to_string(image.height) + " pixels, annotations.json says " +
                                        std::to_string(label.width) + "x" + std::to_string(label.height)}});
      continue;
    }
    ++evaluated;
    fn(label, image, options.match_radius_px * image.width / 1280.0);
  }
  return evaluated;
}

}  // namespace

nlohmann::json EvaluateSpotDetectors(const std::filesystem::path& dir, const std::vector<SpotDetector*>& detectors,
                                     const LaserEvaluationOptions& options) {
  struct PerDetector {
    Tally all;
    // by_source: how the image was made (rendered, procedural, photo; a compositing model);
    // by_background: per photograph.
    std::map<std::string, Tally> by_distance, by_surface, by_source, by_background;
    double seconds = 0;
  };
  std::vector<PerDetector> results(detectors.size());
  nlohmann::json skipped = nlohmann::json::array();
  const int evaluated = ForEachLabelledImage(dir, options, skipped, [&](const LaserLabel& label, const RgbImage& image, double radius) {
    for (std::size_t k = 0; k < detectors.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const SpotDetection d = detectors[k]->Detect(image.view());
      results[k].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      auto count = [&](Tally& t) {
        if (label.has_spot) {
          ++t.spot_images;
          const double error = std::hypot(d.u - label.u, d.v - label.v);
          if (d.detected && error <= radius) {
            ++t.tp;
            t.errors.push_back(error);
          } else {
            ++t.fn;
            if (d.detected) ++t.fp;
          }
        } else {
          ++t.empty_images;
          if (d.detected) ++t.fp, ++t.fp_on_empty;
        }
      };
      count(results[k].all);
      count(results[k].by_distance[label.has_spot ? DistanceBand(label.distance_m) : "no_spot"]);
      count(results[k].by_surface[label.has_spot ? label.surface : "no_spot"]);
      count(results[k].by_source[label.source]);
      if (!label.background.empty()) count(results[k].by_background[label.background]);
    }
  });
  nlohmann::json out = {{"dataset", dir.string()},     {"images", evaluated},
                         {"skipped", skipped},          {"match_radius_px_at_1280", options.match_radius_px}};
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t k = 0; k < detectors.size(); ++k) {
    nlohmann::json j = results[k].all.Json();
    j["threshold"] = detectors[k]->threshold();
    j["ms_per_frame"] = evaluated == 0 ? 0.0 : 1000.0 * results[k].seconds / evaluated;
    for (auto& [band, t] : results[k].by_distance) j["by_distance"][band] = t.Json();
    for (auto& [surface, t] : results[k].by_surface) j["by_surface"][surface] = t.Json();
    for (auto& [source, t] : results[k].by_source) j["by_source"][source] = t.Json();
    for (auto& [photo, t] : results[k].by_background) j["by_background"][photo] = t.Json();
    per[detectors[k]->name()] = j;
  }
  out["detectors"] = per;
  return out;
}

std::vector<ScoredImage> ScoreSpotDetector(const std::filesystem::path& dir, SpotDetector& detector,
                                           const LaserEvaluationOptions& options, nlohmann::json* skipped) {
  std::vector<ScoredImage> scored;
  nlohmann::json skips = nlohmann::json::array();
  ForEachLabelledImage(dir, options, skips, [&](const LaserLabel& label, const RgbImage& image, double radius) {
    const SpotDetection d = detector.Detect(image.view());
    scored.push_back({d.confidence, label.has_spot, label.has_spot && std::hypot(d.u - label.u, d.v - label.v) <= radius});
  });
  if (skipped) *skipped = skips;
  return scored;
}

}  // namespace marionette
