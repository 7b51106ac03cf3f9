#pragma once
// Evaluation of laser-spot detectors on a labelled dataset (laser_dataset.h), several detectors
// side by side on the same images.
//
// A detection is correct when it is within match_radius_px (scaled by image width / 1280) of
// the labelled centre. Per detector: precision, recall, F1, the false-positive rate on images
// without a spot, median and 95th-percentile pixel error of the correct detections, ms per
// frame (detection only, not decoding), and the same split by distance band, by surface, by
// source (how the image was made: its labels' "source") and, for photographs, by photograph.

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "marionette/core/laser/operating_point.h"
#include "marionette/core/laser/spot_detector.h"
#include "marionette/tools/laser_dataset.h"

namespace marionette {

struct LaserEvaluationOptions {
  double match_radius_px = 8.0;  // at 1280 px image width
  int max_images = 0;            // 0 = all
};

// Images that cannot be read, or whose size is not the labelled one, are skipped and listed
// under "skipped" with the reason (naming the file). Throws std::runtime_error for a missing
// or malformed annotations.json.
nlohmann::json EvaluateSpotDetectors(const std::filesystem::path& dataset_dir, const std::vector<SpotDetector*>& detectors,
                                     const LaserEvaluationOptions& options = {});

// The detector's best candidate in every image of the dataset, scored for choosing an operating
// point (operating_point.h): its confidence whatever the detector's threshold, and whether it
// lies on the labelled spot (match_radius_px). Images skipped as above are listed in `skipped`
// when given.
std::vector<ScoredImage> ScoreSpotDetector(const std::filesystem::path& dataset_dir, SpotDetector& detector,
                                           const LaserEvaluationOptions& options = {}, nlohmann::json* skipped = nullptr);

}  // namespace marionette
