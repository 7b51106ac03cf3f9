#pragma once
// SpotNet: the neural-network laser-spot detector (libtorch inside), designed for this job.
//
// A laser spot is a few pixels in a 1280x720 image, so a generic detector (the thesis used
// YOLOv5 / Faster R-CNN) spends almost all of its work on nothing. SpotNet has two stages:
//   A. proposal: the image is summarised per 8x8 cell by max- and mean-pooled colour plus the
//      pooled maxima of redness (R − (G+B)/2) and of whiteness (min(R,G,B), the clipped core):
//      a bright 2-pixel spot survives max pooling. A 4-layer fully convolutional net (16
//      channels, one dilated layer for context) scores every cell; the best `top_k` cells, no
//      two adjacent, are proposed.
//   B. verification: around each proposal's most spot-like pixel — and, for the best two cells
//      where it differs, their brightest region's centroid (on a surface red to full scale, or in a near spot's own
//      pink glow, spot-likeness is flat and its centroid can land beside the spot) — a small
//      CNN (3 conv layers, 24-64 channels) looks at the 32x32 centre at full resolution and the
//      64x64 surroundings at half resolution (each as RGB + spot-likeness) and says whether it
//      is a laser spot or a distractor (LED, red object, glint).
// The location is the centroid of the spot's pixels around the best verified one (sub-pixel;
// a clipped white core in its red ring is taken whole). Confidence = stage B's probability;
// where that is not clear-cut (0.02-0.995), the mean logit of the best patch in all 8
// orientations (a spot has none): ~3 ms more in such frames, and on unseen photographs 35-70 %
// fewer false positives at the same recall.
// Single-threaded by default (the benchmark contract is one CPU core).
// Training (TrainSpotNet) is described in spot_net_training.cc: pasted spots for stage A,
// patches mined with the trained stage A, matched spot/no-spot pairs and pasted distractors for
// stage B, a threshold calibrated on held-out images.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "marionette/core/laser/spot_detector.h"

namespace marionette {

struct NnSpotDetectorParams {
  // < 0: the threshold stored with the weights: calibrated at training time (the lowest that
  // at most 1.5 % of the held-out spot-free images reach), or later by `marionette laser
  // calibrate` on validation images (WriteSpotNetThreshold).
  double threshold = -1.0;
  int top_k = 8;          // stage-A cells verified per image (one or two patches each)
  int num_threads = 1;    // libtorch intra-op threads
  // Images of more pixels than `multiscale_above_pixels` are also searched scaled down (area
  // averaging) to about `reference_pixels` (the 1280x720 it was trained at), and halfway there
  // when that is under a third of their size; the most confident level decides. A camera of
  // more pixels sees the same spot as many times larger than the images trained on, and its
  // surfaces smoother per pixel; the full-size level still finds spots that are small there.
  // 0 turns this off.
  long multiscale_above_pixels = 1382400;  // 1.5 x 1280 x 720
  long reference_pixels = 921600;          // 1280 x 720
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
  int epochs_a = 12, epochs_b = 12;  // stage A (proposal), stage B (verifier)
  // Fine-tuning: start both nets from these weights (e.g. the shipped ones, on images of your own
  // rooms) at a third of the learning rates (about those a training from scratch ends with).
  // epochs_a = 0 keeps stage A as it is (its images are then not even read for it); stage B's
  // patches are still mined with it.
  std::filesystem::path init;
  std::uint64_t seed = 1;
  int num_threads = 2;
};

// The false-positive budget training calibrates the threshold to: at most this fraction of the
// held-out spot-free images reach it (operating_point.h's ChooseThreshold, never below 0.5).
constexpr double kSpotNetCalibrationFalsePositives = 0.015;

// Copies SpotNet weights `weights` to `out` with `threshold` (in [0, 1]) stored as the one the
// detector uses by default; `out` may be `weights` itself (rewritten only once it has been read
// whole). Throws std::runtime_error naming the file when it is not SpotNet weights, and
// std::invalid_argument for a threshold outside [0, 1].
void WriteSpotNetThreshold(const std::filesystem::path& weights, double threshold, const std::filesystem::path& out);

// Trains both stages (or, from `init`, fine-tunes them) on every image but a held-out seventh,
// on which it then calibrates the detection threshold (kSpotNetCalibrationFalsePositives) and
// reports recall, false-positive rate and how often the spot is proposed. Reproducible from the
// seed (same data, same threads). Progress lines go to `log`. Returns a JSON summary.
std::string TrainSpotNet(const SpotNetTrainingOptions& options, const std::function<void(const std::string&)>& log = {});

}  // namespace marionette
