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
  if (!std::filesystem::is_regular_file(weights))
    throw std::runtime_error(weights.string() + ": no such weights file (train with `marionette laser train`)");
  try {
    torch::serialize::InputArchive root, a, b;
    root.load_from(weights.string());
    root.read("proposal", a);
    root.read("verifier", b);
    impl_->proposal->load(a);
    impl_->verifier->load(b);
    // The threshold calibrated at training time (older weights have none: 0.5).
    threshold_ = 0.5;
    try {
      torch::Tensor t;
      root.read("threshold", t);
      threshold_ = t.item<double>();
    } catch (const std::exception&) {
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(weights.string() + ": not SpotNet weights (" + std::string(e.what()).substr(0, 200) + ")");
  }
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
