#include "spot_net.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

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
  c1 = register_module("c1", nn::Conv2d(nn::Conv2dOptions(8, 24, 3).padding(1)));
  c2 = register_module("c2", nn::Conv2d(nn::Conv2dOptions(24, 48, 3).padding(1)));
  c3 = register_module("c3", nn::Conv2d(nn::Conv2dOptions(48, 64, 3).padding(1)));
  f1 = register_module("f1", nn::Linear(64 * 4 * 4, 64));
  f2 = register_module("f2", nn::Linear(64, 1));
}

torch::Tensor VerifierNetImpl::forward(torch::Tensor x) {
  x = torch::max_pool2d(torch::relu(c1->forward(x)), 2);
  x = torch::max_pool2d(torch::relu(c2->forward(x)), 2);
  x = torch::max_pool2d(torch::relu(c3->forward(x)), 2);
  x = torch::relu(f1->forward(x.flatten(1)));
  return f2->forward(x).squeeze(1);
}

double LoadWeights(const std::filesystem::path& file, ProposalNet& proposal, VerifierNet& verifier) {
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error(file.string() + ": no such weights file (train with `marionette laser train`)");
  try {
    torch::serialize::InputArchive root, a, b;
    root.load_from(file.string());
    root.read("proposal", a);
    root.read("verifier", b);
    proposal->load(a);
    verifier->load(b);
    double threshold = 0.5;  // older weights have none
    try {
      torch::Tensor t;
      root.read("threshold", t);
      threshold = t.item<double>();
    } catch (const std::exception&) {
    }
    return threshold;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not SpotNet weights (" + std::string(e.what()).substr(0, 200) + ")");
  }
}

void SaveWeights(const std::filesystem::path& file, ProposalNet& proposal, VerifierNet& verifier, double threshold) {
  torch::serialize::OutputArchive root, a, b;
  proposal->save(a);
  verifier->save(b);
  root.write("proposal", a);
  root.write("verifier", b);
  root.write("threshold", torch::tensor(threshold, torch::kFloat64));
  std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
  root.save_to(file.string());
}

namespace {

// The mean colour of cell (cx, cy).
void CellMean(const RgbImageView& img, int cx, int cy, float mean[3]) {
  float sum[3] = {0, 0, 0};
  int n = 0;
  for (int v = cy * kCell; v < std::min(img.height, (cy + 1) * kCell); ++v) {
    const std::uint8_t* p = img.rgb + (static_cast<long>(v) * img.width + cx * kCell) * 3;
    for (int u = cx * kCell; u < std::min(img.width, (cx + 1) * kCell); ++u, p += 3, ++n)
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
  }
  for (int c = 0; c < 3; ++c) mean[c] = n ? sum[c] / n : 0.f;
}

// The background colour around cell (cx, cy) (see CellCentre).
void CellBackground(const RgbImageView& img, int cx, int cy, float bg[3]) {
  const int gw = (img.width + kCell - 1) / kCell, gh = (img.height + kCell - 1) / kCell;
  float values[3][8];
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = cx + dx, ny = cy + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= gw || ny >= gh) continue;
      float m[3];
      CellMean(img, nx, ny, m);
      for (int c = 0; c < 3; ++c) values[c][n] = m[c];
      ++n;
    }
  if (n == 0) {  // a one-cell image: its own mean
    CellMean(img, cx, cy, bg);
    return;
  }
  for (int c = 0; c < 3; ++c) {
    std::sort(values[c], values[c] + n);
    bg[c] = n % 2 ? values[c][n / 2] : 0.5f * (values[c][n / 2 - 1] + values[c][n / 2]);
  }
}

}  // namespace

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
  float bg[3];
  CellBackground(img, cx, cy, bg);
  float best = -1;
  *bu = std::min(img.width - 1, cx * kCell + kCell / 2);
  *bv = std::min(img.height - 1, cy * kCell + kCell / 2);
  for (int v = cy * kCell; v < std::min(img.height, (cy + 1) * kCell); ++v)
    for (int u = cx * kCell; u < std::min(img.width, (cx + 1) * kCell); ++u) {
      const std::uint8_t* p = img.rgb + (static_cast<long>(v) * img.width + u) * 3;
      const float s = std::max(SpotLikeness(p), AddedLikeness(p, bg));
      if (s > best) best = s, *bu = u, *bv = v;
    }
}

RawPatch CutPatch(const RgbImageView& img, int cu, int cv) {
  RawPatch out{};
  constexpr int kHalf = kRawPatch / 2;
  for (int y = 0; y < kRawPatch; ++y) {
    const int v = cv - kHalf + y;
    if (v < 0 || v >= img.height) continue;
    const int x0 = std::max(0, kHalf - cu), x1 = std::min(kRawPatch, img.width - cu + kHalf);
    if (x1 <= x0) continue;
    std::memcpy(out.data() + (y * kRawPatch + x0) * 3, img.rgb + (static_cast<long>(v) * img.width + cu - kHalf + x0) * 3,
                static_cast<std::size_t>(x1 - x0) * 3);
  }
  return out;
}

namespace {

torch::Tensor WithLikeness(const torch::Tensor& x) {  // [N, 3, h, w] 0..255 -> [N, 4, h, w]
  const torch::Tensor r = x.select(1, 0), g = x.select(1, 1), b = x.select(1, 2);
  const torch::Tensor red = torch::relu(r - 0.5 * (g + b));
  const torch::Tensor white = torch::min(r, torch::min(g, b)) * (r > 200.0).to(torch::kFloat32);
  return torch::cat({x, (red + 0.5 * white).unsqueeze(1)}, 1);
}

}  // namespace

torch::Tensor PatchInput(const torch::Tensor& raw_u8) {
  const torch::Tensor x = raw_u8.permute({0, 3, 1, 2}).to(torch::kFloat32);  // [N, 3, 64, 64], 0..255
  constexpr int kLo = (kRawPatch - kPatch) / 2;
  const torch::Tensor fine = x.slice(2, kLo, kLo + kPatch).slice(3, kLo, kLo + kPatch);
  const torch::Tensor coarse = torch::avg_pool2d(x, 2);
  return torch::cat({WithLikeness(fine), WithLikeness(coarse)}, 1) / 255.0;
}

torch::Tensor PatchInput(const std::vector<RawPatch>& patches) {
  torch::Tensor raw = torch::empty({static_cast<long>(patches.size()), kRawPatch, kRawPatch, 3}, torch::kUInt8);
  for (std::size_t i = 0; i < patches.size(); ++i)
    std::memcpy(raw.data_ptr<std::uint8_t>() + i * patches[i].size(), patches[i].data(), patches[i].size());
  return PatchInput(raw);
}

namespace {

enum class Region { kSpot, kNone, kLeaks };

// What a centroid weighs a pixel by: its spot-likeness (the larger of SpotLikeness and
// AddedLikeness over the window's background), or its brightness (R + G + B).
enum class Weigh { kLikeness, kBrightness };

// One pass of Centroid() with the window centred at (wu, wv), flood-filled from (u0, v0), the
// pixels above `level` of the way from the background to (u0, v0)'s weight.
Region SpotCentroid(const RgbImageView& img, Weigh weigh, int u0, int v0, int wu, int wv, float level, double* cu,
                    double* cv) {
  constexpr int kHalf = 32;
  constexpr int kSide = 2 * kHalf + 1;
  const int ua = std::max(0, wu - kHalf), ub = std::min(img.width - 1, wu + kHalf);
  const int va = std::max(0, wv - kHalf), vb = std::min(img.height - 1, wv + kHalf);
  if (u0 < ua || u0 > ub || v0 < va || v0 > vb) return Region::kNone;
  // The median of f(u, v) over the window's border.
  std::vector<float> border;
  auto border_median = [&](const auto& f) {
    border.clear();
    for (int u = ua; u <= ub; ++u) border.push_back(f(u, va)), border.push_back(f(u, vb));
    for (int v = va + 1; v < vb; ++v) border.push_back(f(ua, v)), border.push_back(f(ub, v));
    std::nth_element(border.begin(), border.begin() + border.size() / 2, border.end());
    return border[border.size() / 2];
  };
  // The window's background colour: per channel, the median of its border (spot-likeness only).
  float bg[3] = {0, 0, 0};
  for (int c = 0; c < 3 && weigh == Weigh::kLikeness; ++c)
    bg[c] = border_median([&](int u, int v) { return static_cast<float>(img.rgb[(static_cast<long>(v) * img.width + u) * 3 + c]); });
  auto like = [&](int u, int v) {
    const std::uint8_t* p = img.rgb + (static_cast<long>(v) * img.width + u) * 3;
    if (weigh == Weigh::kBrightness) return static_cast<float>(p[0] + p[1] + p[2]);
    return std::max(SpotLikeness(p), AddedLikeness(p, bg));
  };
  const float background = border_median(like);
  const float peak = like(u0, v0);
  if (!(peak > background)) return Region::kNone;
  const float half = background + level * (peak - background);
  std::vector<char> seen(kSide * kSide, 0);
  auto mark = [&](int u, int v) -> char& { return seen[(v - wv + kHalf) * kSide + (u - wu + kHalf)]; };
  std::vector<std::pair<int, int>> stack{{u0, v0}};
  mark(u0, v0) = 1;
  double sw = 0, su = 0, sv = 0;
  while (!stack.empty()) {
    const auto [u, v] = stack.back();
    stack.pop_back();
    const double w = like(u, v) - half;
    sw += w, su += w * u, sv += w * v;
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nu = u + du[k], nv = v + dv[k];
      if (nu < ua || nu > ub || nv < va || nv > vb) {
        // The region reaches the window's edge (and not only the image's): a larger structure
        // (a red object, a lit area) the seed lies on or next to, not a spot by itself.
        if (nu >= 0 && nu < img.width && nv >= 0 && nv < img.height && like(nu, nv) >= half) return Region::kLeaks;
        continue;
      }
      char& s = mark(nu, nv);
      if (s || like(nu, nv) < half) continue;
      s = 1;
      stack.emplace_back(nu, nv);
    }
  }
  if (!(sw > 0)) return Region::kNone;
  *cu = su / sw;
  *cv = sv / sw;
  return Region::kSpot;
}

// Centroid() weighing pixels by `weigh`; false where no region stood out ((u0, v0) kept).
bool WeighedCentroid(const RgbImageView& img, Weigh weigh, int u0, int v0, double* cu, double* cv) {
  *cu = u0;
  *cv = v0;
  for (const float level : {0.5f, 0.75f, 0.9f}) {
    double u1, v1;
    const Region first = SpotCentroid(img, weigh, u0, v0, u0, v0, level, &u1, &v1);
    if (first == Region::kLeaks) continue;
    if (first == Region::kNone) return false;
    *cu = u1;
    *cv = v1;
    double u2, v2;
    if (SpotCentroid(img, weigh, u0, v0, static_cast<int>(std::lround(u1)), static_cast<int>(std::lround(v1)), level, &u2,
                     &v2) == Region::kSpot)
      *cu = u2, *cv = v2;
    return true;
  }
  return false;
}

}  // namespace

void Centroid(const RgbImageView& img, int u0, int v0, double* cu, double* cv) {
  // The spot's pixels: those connected to (u0, v0) whose spot-likeness is above half-way from
  // the window's background (median of its border) to (u0, v0)'s; the centroid of their excess.
  // (u0, v0) may be on the red ring of a large clipped spot: a second pass with the window
  // centred on the first centroid takes the whole spot. A region that reaches the window's edge
  // is not the spot alone but a structure it lies on or touches (a red bar, a light wall the
  // white core blends into): then the pixels nearer the peak (3/4, 9/10 of the way) are taken.
  WeighedCentroid(img, Weigh::kLikeness, u0, v0, cu, cv);
}

void ProposalCentre(const RgbImageView& image, int cx, int cy, int* u, int* v) {
  CellCentre(image, cx, cy, u, v);
  double cu, cv;
  Centroid(image, *u, *v, &cu, &cv);
  *u = std::clamp(static_cast<int>(std::lround(cu)), 0, image.width - 1);
  *v = std::clamp(static_cast<int>(std::lround(cv)), 0, image.height - 1);
}

bool BrightCentre(const RgbImageView& image, int cx, int cy, int* u, int* v) {
  int bu = std::min(image.width - 1, cx * kCell), bv = std::min(image.height - 1, cy * kCell);
  int best = -1;
  for (int y = cy * kCell; y < std::min(image.height, (cy + 1) * kCell); ++y)
    for (int x = cx * kCell; x < std::min(image.width, (cx + 1) * kCell); ++x) {
      const std::uint8_t* p = image.rgb + (static_cast<long>(y) * image.width + x) * 3;
      if (p[0] + p[1] + p[2] > best) best = p[0] + p[1] + p[2], bu = x, bv = y;
    }
  double cu, cv;
  if (!WeighedCentroid(image, Weigh::kBrightness, bu, bv, &cu, &cv)) return false;
  *u = std::clamp(static_cast<int>(std::lround(cu)), 0, image.width - 1);
  *v = std::clamp(static_cast<int>(std::lround(cv)), 0, image.height - 1);
  return true;
}

std::vector<Proposal> Proposals(ProposalNet& proposal, const RgbImageView& image, int top_k, int second_readings) {
  const torch::Tensor heat = proposal->forward(CellFeatures(image).unsqueeze(0)).flatten();
  const int gw = (image.width + kCell - 1) / kCell;
  // The best cells, no two adjacent (a bright object lights several neighbouring cells; one
  // proposal for it leaves room for the others).
  const int pool = std::min<int>(8 * top_k, static_cast<int>(heat.numel()));
  const torch::Tensor idx = std::get<1>(heat.topk(pool)).contiguous();
  std::vector<long> picked;
  for (int i = 0; i < pool && static_cast<int>(picked.size()) < top_k; ++i) {
    const long cell = idx.data_ptr<long>()[i];
    bool adjacent = false;
    for (long p : picked) adjacent |= std::abs(p % gw - cell % gw) <= 1 && std::abs(p / gw - cell / gw) <= 1;
    if (!adjacent) picked.push_back(cell);
  }
  std::vector<Proposal> centres;
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const int cx = static_cast<int>(picked[i] % gw), cy = static_cast<int>(picked[i] / gw);
    Proposal p, b;
    ProposalCentre(image, cx, cy, &p.u, &p.v);
    centres.push_back(p);
    b.bright = true;
    if (static_cast<int>(i) < second_readings && BrightCentre(image, cx, cy, &b.u, &b.v) &&
        std::hypot(b.u - p.u, b.v - p.v) > kSecondReadingPx)
      centres.push_back(b);
  }
  return centres;
}

void ProposalCentroid(const RgbImageView& image, const Proposal& p, double* cu, double* cv) {
  if (p.bright)
    WeighedCentroid(image, Weigh::kBrightness, p.u, p.v, cu, cv);
  else
    Centroid(image, p.u, p.v, cu, cv);
}

SpotDetection Run(ProposalNet& proposal, VerifierNet& verifier, const RgbImageView& image, int top_k) {
  const std::vector<Proposal> centres = Proposals(proposal, image, top_k, kSecondReadings);
  std::vector<RawPatch> patches;
  patches.reserve(centres.size());
  for (const Proposal& c : centres) patches.push_back(CutPatch(image, c.u, c.v));
  const torch::Tensor input = PatchInput(patches);
  const torch::Tensor p = torch::sigmoid(verifier->forward(input));
  const int best = static_cast<int>(p.argmax().item<long>());
  SpotDetection d;
  d.confidence = p[best].item<float>();
  if (d.confidence > 0.02f && d.confidence < 0.995f) {
    // Not clear-cut: the verifier also sees the best patch in its 7 other orientations (a spot
    // has none, and training showed all 8), and the mean logit decides.
    const torch::Tensor x = input.slice(0, best, best + 1);
    const torch::Tensor t = x.transpose(2, 3);
    const torch::Tensor views = torch::cat({x, x.flip({3}), x.flip({2}), x.flip({2, 3}), t, t.flip({3}), t.flip({2}), t.flip({2, 3})});
    d.confidence = torch::sigmoid(verifier->forward(views.contiguous()).mean()).item<float>();
  }
  ProposalCentroid(image, centres[best], &d.u, &d.v);
  return d;
}

}  // namespace marionette::spotnet
