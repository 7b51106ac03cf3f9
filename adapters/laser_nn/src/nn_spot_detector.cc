#include "marionette/laser_nn/nn_spot_detector.h"

#include <algorithm>
#include <stdexcept>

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
  d.detected = d.confidence >= threshold_;
  return d;
}

}  // namespace marionette
