#pragma once
// The classical laser-spot detector of the thesis (§7.3, the baseline the network is compared
// with): threshold the image in HSV for bright red, add the clipped white core next to red
// pixels, find the blobs (connected components), keep those of plausible size, and take the
// one with the best score (brightness × redness × compactness). OpenCV inside.

#include "marionette/core/laser/spot_detector.h"

namespace marionette {

struct HsvSpotDetectorParams {
  int hue_low_max = 10;      // red hue: [0, hue_low_max] or [hue_high_min, 180) (OpenCV 0..180)
  int hue_high_min = 165;
  int saturation_min = 90;   // 0..255
  int value_min = 170;       // 0..255
  int white_value_min = 245;  // clipped core: V >= this and next to red
  int min_area_px = 1;
  int max_area_px = 900;     // larger red blobs are objects, not a spot (at 1280x720)
  double threshold = 0.35;   // confidence to call it a detection
  // OpenCV worker threads (process-wide setting, applied at construction; 0 = leave as is).
  // 1 matches the one-core benchmark contract.
  int num_threads = 1;
};

class HsvSpotDetector final : public SpotDetector {
 public:
  explicit HsvSpotDetector(const HsvSpotDetectorParams& params = {});
  std::string name() const override { return "hsv"; }
  SpotDetection Detect(const RgbImageView& image) override;
  double threshold() const override { return params_.threshold; }

 private:
  HsvSpotDetectorParams params_;
};

}  // namespace marionette
