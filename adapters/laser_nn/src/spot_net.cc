#include "spot_net.h"

#include <algorithm>
#include <cmath>

namespace marionette::spotnet {

namespace nn = torch::nn;

ProposalNetImpl::ProposalNetImpl() {
  c1 = register_module("c1", nn::Conv2d(nn::Conv2dOptions(kFeatures, 16, 3).padding(1)));
  c2 = register_module("c2", nn::Conv2d(nn::Conv2dOptions(16, 16, 3).padding(2).dilation(2)));
  c3 = register_module("c3", nn::Conv2d(nn::Conv2dOptions(16, 16, 3).padding(1)));
  c4 = register_module("c4", nn::Conv2d(nn::Conv2dOptions(16, 1, 1)));
}

torch::Tensor ProposalNetImpl::forward(torch::Tensor x) {
  x = torch::relu(c1->forward(x));
  x = torch::relu(c2->forward(x));
  x = torch::relu(c3->forward(x));
  return c4->forward(x);
}

VerifierNetImpl::VerifierNetImpl() {
  c1 = register_module("c1", nn::Conv2d(nn::Conv2dOptions(4, 16, 3).padding(1)));
  c2 = register_module("c2", nn::Conv2d(nn::Conv2dOptions(16, 32, 3).padding(1)));
  c3 = register_module("c3", nn::Conv2d(nn::Conv2dOptions(32, 32, 3).padding(1)));
  f1 = register_module("f1", nn::Linear(32 * 4 * 4, 64));
  f2 = register_module("f2", nn::Linear(64, 1));
}

torch::Tensor VerifierNetImpl::forward(torch::Tensor x) {
  x = torch::max_pool2d(torch::relu(c1->forward(x)), 2);
  x = torch::max_pool2d(torch::relu(c2->forward(x)), 2);
  x = torch::max_pool2d(torch::relu(c3->forward(x)), 2);
  x = torch::relu(f1->forward(x.flatten(1)));
  return f2->forward(x).squeeze(1);
}

torch::Tensor CellFeatures(const RgbImageView& img) {
  const int gw = (img.width + kCell - 1) / kCell, gh = (img.height + kCell - 1) / kCell;
  torch::Tensor f = torch::zeros({kFeatures, gh, gw});
  auto a = f.accessor<float, 3>();
  for (int cy = 0; cy < gh; ++cy) {
    for (int cx = 0; cx < gw; ++cx) {
      float mx[3] = {0, 0, 0}, sum[3] = {0, 0, 0}, red = 0, white = 0;
      int n = 0;
      for (int v = cy * kCell; v < std::min(img.height, (cy + 1) * kCell); ++v) {
        const std::uint8_t* p = img.rgb + (static_cast<long>(v) * img.width + cx * kCell) * 3;
        for (int u = cx * kCell; u < std::min(img.width, (cx + 1) * kCell); ++u, p += 3) {
          for (int c = 0; c < 3; ++c) {
            mx[c] = std::max(mx[c], static_cast<float>(p[c]));
            sum[c] += p[c];
          }
          red = std::max(red, p[0] - 0.5f * (p[1] + p[2]));
          white = std::max(white, static_cast<float>(std::min(p[0], std::min(p[1], p[2]))));
          ++n;
        }
      }
      for (int c = 0; c < 3; ++c) {
        a[c][cy][cx] = mx[c] / 255.f;
        a[3 + c][cy][cx] = sum[c] / (255.f * n);
      }
      a[6][cy][cx] = std::max(0.f, red) / 255.f;
      a[7][cy][cx] = white / 255.f;
    }
  }
  return f;
}

void CellCentre(const RgbImageView& img, int cx, int cy, int* bu, int* bv) {
  float best = -1;
  *bu = std::min(img.width - 1, cx * kCell + kCell / 2);
  *bv = std::min(img.height - 1, cy * kCell + kCell / 2);
  for (int v = cy * kCell; v < std::min(img.height, (cy + 1) * kCell); ++v)
    for (int u = cx * kCell; u < std::min(img.width, (cx + 1) * kCell); ++u) {
      const float s = SpotLikeness(img.rgb + (static_cast<long>(v) * img.width + u) * 3);
      if (s > best) best = s, *bu = u, *bv = v;
    }
}

torch::Tensor Patch(const RgbImageView& img, int cu, int cv) {
  torch::Tensor t = torch::zeros({4, kPatch, kPatch});
  auto a = t.accessor<float, 3>();
  for (int y = 0; y < kPatch; ++y) {
    const int v = cv - kPatch / 2 + y;
    if (v < 0 || v >= img.height) continue;
    for (int x = 0; x < kPatch; ++x) {
      const int u = cu - kPatch / 2 + x;
      if (u < 0 || u >= img.width) continue;
      const std::uint8_t* p = img.rgb + (static_cast<long>(v) * img.width + u) * 3;
      for (int c = 0; c < 3; ++c) a[c][y][x] = p[c] / 255.f;
      a[3][y][x] = SpotLikeness(p) / 255.f;
    }
  }
  return t;
}

void Centroid(const RgbImageView& img, int u0, int v0, double* cu, double* cv) {
  float lo = 1e9f;
  for (int v = std::max(0, v0 - 3); v <= std::min(img.height - 1, v0 + 3); ++v)
    for (int u = std::max(0, u0 - 3); u <= std::min(img.width - 1, u0 + 3); ++u)
      lo = std::min(lo, SpotLikeness(img.rgb + (static_cast<long>(v) * img.width + u) * 3));
  double sw = 0, su = 0, sv = 0;
  for (int v = std::max(0, v0 - 3); v <= std::min(img.height - 1, v0 + 3); ++v)
    for (int u = std::max(0, u0 - 3); u <= std::min(img.width - 1, u0 + 3); ++u) {
      const double w = SpotLikeness(img.rgb + (static_cast<long>(v) * img.width + u) * 3) - lo;
      sw += w, su += w * u, sv += w * v;
    }
  *cu = sw > 0 ? su / sw : u0;
  *cv = sw > 0 ? sv / sw : v0;
}

SpotDetection Run(ProposalNet& proposal, VerifierNet& verifier, const RgbImageView& image, int top_k) {
  const torch::Tensor heat = torch::sigmoid(proposal->forward(CellFeatures(image).unsqueeze(0))).flatten();
  const int gw = (image.width + kCell - 1) / kCell;
  const int k = std::min<int>(top_k, static_cast<int>(heat.numel()));
  const torch::Tensor idx = std::get<1>(heat.topk(k));
  std::vector<torch::Tensor> patches;
  std::vector<std::pair<int, int>> centres;
  for (int i = 0; i < k; ++i) {
    const long cell = idx[i].item<long>();
    int u, v;
    CellCentre(image, static_cast<int>(cell % gw), static_cast<int>(cell / gw), &u, &v);
    centres.emplace_back(u, v);
    patches.push_back(Patch(image, u, v));
  }
  const torch::Tensor p = torch::sigmoid(verifier->forward(torch::stack(patches)));
  const int best = static_cast<int>(p.argmax().item<long>());
  SpotDetection d;
  d.confidence = p[best].item<float>();
  Centroid(image, centres[best].first, centres[best].second, &d.u, &d.v);
  return d;
}

}  // namespace marionette::spotnet
