#pragma once
// SpotNet's two networks and the image summaries they read (see nn_spot_detector.h). Internal
// to the laser_nn adapter: torch types.

#include <torch/torch.h>

#include <vector>

#include "marionette/core/laser/spot_detector.h"

namespace marionette::spotnet {

constexpr int kCell = 8;     // stage-A cell size, pixels
constexpr int kPatch = 32;   // stage-B patch size, pixels
constexpr int kFeatures = 8;

struct ProposalNetImpl : torch::nn::Module {
  ProposalNetImpl();
  torch::Tensor forward(torch::Tensor x);  // [N, 8, H/8, W/8] -> logits [N, 1, H/8, W/8]
  torch::nn::Conv2d c1{nullptr}, c2{nullptr}, c3{nullptr}, c4{nullptr};
};
TORCH_MODULE(ProposalNet);

struct VerifierNetImpl : torch::nn::Module {
  VerifierNetImpl();
  torch::Tensor forward(torch::Tensor x);  // [N, 4, 32, 32] -> logits [N]
  torch::nn::Conv2d c1{nullptr}, c2{nullptr}, c3{nullptr};
  torch::nn::Linear f1{nullptr}, f2{nullptr};
};
TORCH_MODULE(VerifierNet);

// Per-pixel spot-likeness (for centres and centroids): redness + whiteness.
inline float SpotLikeness(const std::uint8_t* p) {
  const float r = p[0], g = p[1], b = p[2];
  const float red = r - 0.5f * (g + b);
  const float white = std::min(r, std::min(g, b));
  return std::max(0.0f, red) + 0.5f * white * (r > 200.f ? 1.f : 0.f);
}

// Stage-A input: [8, ceil(H/8), ceil(W/8)] floats in [0, 1].
torch::Tensor CellFeatures(const RgbImageView& image);
// The most spot-like pixel in cell (cx, cy).
void CellCentre(const RgbImageView& image, int cx, int cy, int* u, int* v);
// Stage-B input for a patch centred at (u, v): [4, 32, 32] (RGB and spot-likeness, / 255).
torch::Tensor Patch(const RgbImageView& image, int u, int v);
// Sub-pixel centre: weighted centroid of spot-likeness above the window's minimum, 7x7.
void Centroid(const RgbImageView& image, int u, int v, double* cu, double* cv);
// The whole detector: proposals, the best `top_k` cells verified, centroid of the best. Sets
// u, v, confidence (not `detected`). Call under torch::NoGradGuard with the nets in eval().
SpotDetection Run(ProposalNet& proposal, VerifierNet& verifier, const RgbImageView& image, int top_k);

}  // namespace marionette::spotnet
