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
  } catch (const std::exception& e) {
    throw std::runtime_error(weights.string() + ": not SpotNet weights (" + std::string(e.what()).substr(0, 200) + ")");
  }
  impl_->proposal->eval();
  impl_->verifier->eval();
  if (params.num_threads > 0) torch::set_num_threads(params.num_threads);
}

NnSpotDetector::~NnSpotDetector() = default;

SpotDetection NnSpotDetector::Detect(const RgbImageView& image) {
  if (!image.rgb || image.width < kCell || image.height < kCell) throw std::invalid_argument("nn detector: empty or tiny image");
  torch::NoGradGuard no_grad;
  const torch::Tensor heat = torch::sigmoid(impl_->proposal->forward(CellFeatures(image).unsqueeze(0))).flatten();
  const int gw = (image.width + kCell - 1) / kCell;
  const int k = std::min<int>(params_.top_k, static_cast<int>(heat.numel()));
  const auto top = heat.topk(k);
  const torch::Tensor idx = std::get<1>(top);
  std::vector<torch::Tensor> patches;
  std::vector<std::pair<int, int>> centres;
  for (int i = 0; i < k; ++i) {
    const long cell = idx[i].item<long>();
    int u, v;
    CellCentre(image, static_cast<int>(cell % gw), static_cast<int>(cell / gw), &u, &v);
    centres.emplace_back(u, v);
    patches.push_back(Patch(image, u, v));
  }
  const torch::Tensor p = torch::sigmoid(impl_->verifier->forward(torch::stack(patches)));
  const int best = static_cast<int>(p.argmax().item<long>());
  SpotDetection d;
  d.confidence = p[best].item<float>();
  Centroid(image, centres[best].first, centres[best].second, &d.u, &d.v);
  d.detected = d.confidence >= params_.threshold;
  return d;
}

}  // namespace marionette
