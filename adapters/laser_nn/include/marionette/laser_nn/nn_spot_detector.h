#pragma once
// SpotNet: the neural-network laser-spot detector (libtorch inside), designed for this job.
//
// A laser spot is a few pixels in a 1280x720 image, so a generic detector (the thesis used
// YOLOv5 / Faster R-CNN) spends almost all of its work on nothing. SpotNet has two stages:
//   A. proposal: the image is summarised per 8x8 cell by max- and mean-pooled colour plus the
//      pooled maxima of redness (R − (G+B)/2) and of whiteness (min(R,G,B), the clipped core):
//      a bright 2-pixel spot survives max pooling. A 4-layer fully convolutional net (16
//      channels, one dilated layer for context) scores every cell: ~1/8 of the pixels, tiny
//      filters.
//   B. verification: around the best K cells, the most spot-like pixel is taken as the centre
//      of a 32x32 full-resolution patch, and a small CNN (3 conv layers, 16-32 channels) says
//      whether it is a laser spot or a distractor (LED, red object, glint) — it sees the core,
//      the halo and their colours at full resolution.
// The location is the weighted centroid of spot-likeness in a 7x7 window around the centre
// (sub-pixel). Confidence = stage B's probability. Single-threaded by default (the benchmark
// contract is one CPU core).

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "marionette/core/laser/spot_detector.h"

namespace marionette {

struct NnSpotDetectorParams {
  // < 0: the threshold calibrated at training time and stored with the weights (the confidence
  // that keeps false positives on held-out spot-free images at about 2 %).
  double threshold = -1.0;
  int top_k = 4;          // stage-B candidates per image
  int num_threads = 1;    // libtorch intra-op threads
};

class NnSpotDetector final : public SpotDetector {
 public:
  // Loads weights written by TrainSpotNet; throws std::runtime_error naming the file when it is
  // missing or not SpotNet weights.
  explicit NnSpotDetector(const std::filesystem::path& weights, const NnSpotDetectorParams& params = {});
  ~NnSpotDetector() override;
  std::string name() const override { return "nn"; }
  double threshold() const override { return threshold_; }
  SpotDetection Detect(const RgbImageView& image) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  NnSpotDetectorParams params_;
  double threshold_ = 0.5;
};

struct SpotNetTrainingOptions {
  std::vector<std::filesystem::path> datasets;  // directories made by `marionette laser dataset`
  std::filesystem::path out;                    // weights file
  int epochs_a = 12, epochs_b = 12;
  std::uint64_t seed = 1;
  int num_threads = 2;
};

// Trains both stages on every image but a held-out seventh, on which it then calibrates the
// detection threshold (false positives on spot-free held-out images ≈ 2 %, never below 0.5) and
// reports recall and false-positive rate. Reproducible from the seed (same data, same
// threads). Progress lines go to `log`. Returns a JSON summary.
std::string TrainSpotNet(const SpotNetTrainingOptions& options, const std::function<void(const std::string&)>& log = {});

}  // namespace marionette
