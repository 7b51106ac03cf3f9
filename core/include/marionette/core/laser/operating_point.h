#pragma once
// A detector's operating point: which confidence threshold to call "detected", chosen on
// labelled images (a held-out part of the training data, or a user's own validation set).
//
// Each image contributes one scored detection: its confidence, whether the image has a spot,
// and — for one that has — whether the detection lies on it (within the evaluation's match
// radius). At threshold t an image with a spot counts as found when its detection is on the
// spot and confidence >= t; a spot-free image is a false positive when confidence >= t (the
// issue's false-positive rate: on images without a spot).

#include <vector>

namespace marionette {

struct ScoredImage {
  double confidence = 0.0;  // the detector's best candidate, 0..1
  bool has_spot = false;
  bool on_spot = false;  // the detection is within the match radius of the labelled spot
};

struct OperatingPoint {
  double threshold = 0.5;
  double recall = 0.0;               // of the images with a spot (0 where there are none)
  double false_positive_rate = 0.0;  // of the spot-free images (0 where there are none)
  int spots = 0, spot_free = 0;      // how many images of each kind were scored
};

// Recall and false-positive rate at threshold t.
OperatingPoint EvaluateThreshold(const std::vector<ScoredImage>& images, double threshold);

// The lowest threshold in [floor, ceiling] at which at most floor(max_false_positive_rate x
// spot-free images) of the spot-free images reach it (just above the confidence of the next
// one), i.e. the most recall the false-positive budget allows. Without spot-free images: floor.
// Expects 0 <= max_false_positive_rate < 1 and floor <= ceiling (std::invalid_argument).
OperatingPoint ChooseThreshold(const std::vector<ScoredImage>& images, double max_false_positive_rate,
                               double floor = 0.5, double ceiling = 0.999);

}  // namespace marionette
