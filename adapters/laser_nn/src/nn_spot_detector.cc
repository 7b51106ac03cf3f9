#include "marionette/laser_nn/nn_spot_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "marionette/perception/image_augment.h"
#include "spot_net.h"

namespace marionette {

using namespace spotnet;

struct NnSpotDetector::Impl {
  ProposalNet proposal;
  VerifierNet verifier;
};

NnSpotDetector::NnSpotDetector(const std::filesystem::path& weights, const NnSpotDetectorParams& params)
    : impl_(std::make_unique<Impl>()), params_(params) {
  if (params.top_k < 1) throw std::invalid_argument("nn detector: top_k must be >= 1");
  if (params.multiscale_above_pixels < 0 || (params.multiscale_above_pixels > 0 && params.reference_pixels < kCell * kCell))
    throw std::invalid_argument("nn detector: multiscale_above_pixels must be >= 0 and reference_pixels >= 64");
  threshold_ = LoadWeights(weights, impl_->proposal, impl_->verifier);
  impl_->proposal->eval();
  impl_->verifier->eval();
  if (params.num_threads > 0) torch::set_num_threads(params.num_threads);
  if (params.threshold >= 0) threshold_ = params.threshold;
}

NnSpotDetector::~NnSpotDetector() = default;

SpotDetection NnSpotDetector::Detect(const RgbImageView& image) {
  if (!image.rgb || image.width < kCell || image.height < kCell) throw std::invalid_argument("nn detector: empty image or smaller than 8x8 pixels");
  torch::NoGradGuard no_grad;
  const FlushDenormals fast_floats;
  SpotDetection d = Run(impl_->proposal, impl_->verifier, image, params_.top_k);
  const double pixels = static_cast<double>(image.width) * image.height;
  if (params_.multiscale_above_pixels > 0 && pixels > params_.multiscale_above_pixels) {
    const double to_reference = std::sqrt(params_.reference_pixels / pixels);
    std::vector<double> scales{to_reference};
    if (to_reference < 1.0 / 3.0) scales.push_back(std::sqrt(to_reference));
    for (const double s : scales) {
      const int w = std::max(kCell, static_cast<int>(std::lround(image.width * s)));
      const int h = std::max(kCell, static_cast<int>(std::lround(image.height * s)));
      const RgbImage small = ResizeImage(image, w, h);
      const SpotDetection ds = Run(impl_->proposal, impl_->verifier, small.view(), params_.top_k);
      if (!(ds.confidence > d.confidence)) continue;
      // Back to this image's pixels (pixel centres scale about the corner, u + 0.5).
      d = ds;
      d.u = (ds.u + 0.5) * image.width / w - 0.5;
      d.v = (ds.v + 0.5) * image.height / h - 0.5;
    }
  }
  d.detected = d.confidence >= threshold_;
  return d;
}

void WriteSpotNetThreshold(const std::filesystem::path& weights, double threshold, const std::filesystem::path& out) {
  if (!(threshold >= 0.0 && threshold <= 1.0))
    throw std::invalid_argument("SpotNet threshold " + std::to_string(threshold) + ": expected a confidence in [0, 1]");
  ProposalNet proposal;
  VerifierNet verifier;
  LoadWeights(weights, proposal, verifier);
  SaveWeights(out, proposal, verifier, threshold);
}

}  // namespace marionette
