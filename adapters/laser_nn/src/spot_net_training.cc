// Training SpotNet from laser datasets (nn_spot_detector.h).
//   1. stage A (proposal) on the cell features of every training image;
//   2. stage-B patches, mined with the trained stage A where the detector will look: the best
//      proposals of every training image, each cell at both of its readings where they differ
//      (positives at the spot, hard negatives elsewhere),
//      plus matched spot/no-spot pairs and pasted distractors (spot_net_patches.h);
//   3. stage B (verifier) on the patches, with the 8 flips/rotations;
//   4. the threshold, calibrated on the held-out seventh of the images.
// Fine-tuning (options.init) starts both nets from given weights at a third of the learning
// rates; with no stage-A epochs, step 1 is skipped and the given stage A mines step 2.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include <ATen/Parallel.h>

#include "marionette/core/laser/operating_point.h"
#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/perception/image_io.h"
#include "marionette/perception/laser_labels.h"
#include "spot_net.h"
#include "spot_net_patches.h"

namespace marionette {

using namespace spotnet;

namespace {

struct LabelledImage {
  std::filesystem::path file;
  LaserLabel label;
};

struct CellExample {
  torch::Tensor features;  // [8, gh, gw] uint8 (features x 255: a fifth of the memory)
  std::vector<std::pair<int, int>> positives;  // cells (cx, cy) with a spot
};

constexpr int kMineProposals = 16;  // stage-A proposals per training image mined for stage B
constexpr int kHardNegatives = 14;  // of them, at most this many negatives per image
constexpr double kPositiveRadiusPx = 4.0;
// Each spot of a training image is cut this many times more, a pixel or two off centre: the
// image's own spot (the true look: geometry, surface, camera) is rarer than the hard negatives
// and the synthetic pairs, and the proposal centre can be off a pixel or two on a large spot.
constexpr int kPositiveJitterCopies = 5;
constexpr int kCropCellsX = 40, kCropCellsY = 24;  // stage-A training crops (320x192 px)

// While alive, every libtorch intra-op thread (and the caller, one of them) flushes denormals
// (FlushDenormals on each; the previous mode restored after). Without it, the second thread's
// convolutions slowed stage-B epochs from 95 s to 300 s as the weights shrank.
class FlushDenormalsOnAllThreads {
 public:
  FlushDenormalsOnAllThreads() { ForEachThread(true); }
  ~FlushDenormalsOnAllThreads() { ForEachThread(false); }
  FlushDenormalsOnAllThreads(const FlushDenormalsOnAllThreads&) = delete;
  FlushDenormalsOnAllThreads& operator=(const FlushDenormalsOnAllThreads&) = delete;

 private:
  static void ForEachThread(bool on) {
    // One index per thread, grain 1: each thread of the pool runs the body once.
    at::parallel_for(0, at::get_num_threads(), 1, [on](std::int64_t, std::int64_t) {
      thread_local std::optional<FlushDenormals> flush;
      if (on) flush.emplace();
      else flush.reset();
    });
  }
};

// Calls body(i, rng) for every i in [0, n) on `threads` threads (libtorch calls inside are
// fine: the tensors are the thread's own), each i with its own random stream drawn from (seed,
// i), so what is made does not depend on the thread count or on the order the threads run in.
// Each thread flushes denormals (the nets run inside). The first exception is rethrown.
template <class Body>
void ForEachImage(std::size_t n, int threads, std::uint64_t seed, const Body& body) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    const FlushDenormals flush;
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + i);
        body(i, rng);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// One optimiser step on `loss`; returns its value.
double Step(torch::optim::Optimizer& opt, const torch::Tensor& loss) {
  opt.zero_grad();
  loss.backward();
  opt.step();
  return loss.item<double>();
}

std::string EpochLine(char stage, int epoch, int epochs, double loss) {
  return std::string("stage ") + stage + " epoch " + std::to_string(epoch + 1) + "/" + std::to_string(epochs) + " loss " +
         std::to_string(loss);
}

// Stage-A example of one training image: its own spot, if any, and (most images) a few more
// pasted in.
CellExample MakeCellExample(RgbImage image, const LaserLabel& label, std::mt19937_64& rng) {
  std::vector<std::pair<double, double>> spots;
  if (label.has_spot) spots.emplace_back(label.u, label.v);
  if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.6)
    for (const auto& p : PasteSpots(&image, label.has_spot ? label.u : -1e9, label.has_spot ? label.v : -1e9, 60.0, &rng))
      spots.push_back(p);
  CellExample e;
  e.features = (CellFeatures(image.view()) * 255.0).round().to(torch::kUInt8);
  const int gh = static_cast<int>(e.features.size(1)), gw = static_cast<int>(e.features.size(2));
  for (const auto& [u, v] : spots)
    e.positives.emplace_back(std::clamp(static_cast<int>(std::lround(u)) / kCell, 0, gw - 1),
                             std::clamp(static_cast<int>(std::lround(v)) / kCell, 0, gh - 1));
  return e;
}

// Per-cell binary cross-entropy on crops: around each spot (at a random place in the crop) and
// one at random per image and epoch. The spot's cell is the target; its 8 neighbours are left
// out of the loss (a proposal next to the spot is not wrong, see Proposals()).
// `lr_scale` < 1 fine-tunes.
double TrainProposal(ProposalNet& proposal, const std::vector<CellExample>& examples, int epochs, double lr_scale,
                     std::mt19937_64& rng, const std::function<void(const std::string&)>& say) {
  torch::optim::Adam opt(proposal->parameters(), torch::optim::AdamOptions(2e-3 * lr_scale));
  const torch::Tensor pos_weight = torch::full({1}, 20.0);
  struct Crop {
    std::size_t example;
    int x0, y0, w, h;
  };
  double loss_mean = 0;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    if (epoch == (2 * epochs) / 3)
      for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(5e-4 * lr_scale);
    std::vector<Crop> crops;
    for (std::size_t i = 0; i < examples.size(); ++i) {
      const int gh = static_cast<int>(examples[i].features.size(1)), gw = static_cast<int>(examples[i].features.size(2));
      const int w = std::min(gw, kCropCellsX), h = std::min(gh, kCropCellsY);
      auto at = [&](int lo, int hi) { return hi > lo ? lo + static_cast<int>(rng() % (hi - lo + 1)) : lo; };
      for (const auto& [cx, cy] : examples[i].positives)
        crops.push_back({i, at(std::max(0, cx - w + 1), std::min(gw - w, cx)), at(std::max(0, cy - h + 1), std::min(gh - h, cy)), w, h});
      crops.push_back({i, at(0, gw - w), at(0, gh - h), w, h});
    }
    // Shuffled, then grouped by crop size (stable): a batch holds one size.
    std::shuffle(crops.begin(), crops.end(), rng);
    std::stable_sort(crops.begin(), crops.end(),
                     [](const Crop& a, const Crop& b) { return std::make_pair(a.w, a.h) < std::make_pair(b.w, b.h); });
    double sum = 0;
    int batches = 0;
    for (std::size_t i = 0; i < crops.size();) {
      std::vector<torch::Tensor> x, y, m;
      for (; i < crops.size() && x.size() < 16; ++i) {
        const Crop& c = crops[i];
        if (!x.empty() && (c.w != x.front().size(2) || c.h != x.front().size(1))) break;
        const CellExample& e = examples[c.example];
        x.push_back(e.features.slice(1, c.y0, c.y0 + c.h).slice(2, c.x0, c.x0 + c.w));
        torch::Tensor target = torch::zeros({1, c.h, c.w}), mask = torch::ones({1, c.h, c.w});
        auto t = target.accessor<float, 3>();
        auto k = mask.accessor<float, 3>();
        for (const auto& [cx, cy] : e.positives)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int px = cx + dx - c.x0, py = cy + dy - c.y0;
              if (px < 0 || py < 0 || px >= c.w || py >= c.h) continue;
              if (dx == 0 && dy == 0) t[0][py][px] = 1.0f;
              else k[0][py][px] = 0.0f;
            }
        for (const auto& [cx, cy] : e.positives)  // a spot's own cell always counts
          if (cx >= c.x0 && cy >= c.y0 && cx < c.x0 + c.w && cy < c.y0 + c.h) k[0][cy - c.y0][cx - c.x0] = 1.0f;
        y.push_back(target);
        m.push_back(mask);
      }
      const torch::Tensor input = torch::stack(x).to(torch::kFloat32) / 255.0;
      const torch::Tensor mask = torch::stack(m);
      const torch::Tensor loss =
          (torch::binary_cross_entropy_with_logits(proposal->forward(input), torch::stack(y), {}, pos_weight, at::Reduction::None) *
           mask).sum() / mask.sum();
      sum += Step(opt, loss);
      ++batches;
    }
    loss_mean = sum / std::max(1, batches);
    say(EpochLine('A', epoch, epochs, loss_mean));
  }
  return loss_mean;
}

// Patches of one training image, cut where the trained stage A looks, and synthetic ones on
// its backgrounds.
void MinePatches(ProposalNet& proposal, const RgbImageView& view, const LaserLabel& label, std::mt19937_64& rng,
                 PatchSet* out) {
  std::vector<Proposal> centres;
  {
    torch::NoGradGuard no_grad;
    centres = Proposals(proposal, view, kMineProposals, kMineProposals);  // every cell read twice: more hard negatives
  }
  std::vector<RawPatch> negatives;
  bool positive = false;
  auto add_positive = [&](int u, int v) {
    out->Add(CutPatch(view, u, v), 1.0f);
    for (int i = 0; i < kPositiveJitterCopies; ++i) {
      int du = 0, dv = 0;
      while (du == 0 && dv == 0) du = static_cast<int>(rng() % 5) - 2, dv = static_cast<int>(rng() % 5) - 2;
      out->Add(CutPatch(view, u + du, v + dv), 1.0f);
    }
  };
  for (const Proposal& c : centres) {
    const double d = label.has_spot ? std::hypot(c.u - label.u, c.v - label.v) : 1e9;
    if (d <= kPositiveRadiusPx) {
      add_positive(c.u, c.v);
      positive = true;
    } else if (d > 3.0 * kPositiveRadiusPx && static_cast<int>(negatives.size()) < kHardNegatives) {
      negatives.push_back(CutPatch(view, c.u, c.v));
      out->Add(negatives.back(), 0.0f);
    }
  }
  // The spot itself, even where stage A did not rank it (so stage B learns it anyway).
  if (label.has_spot && !positive) {
    const int cx = std::clamp(static_cast<int>(std::lround(label.u)) / kCell, 0, (view.width - 1) / kCell);
    const int cy = std::clamp(static_cast<int>(std::lround(label.v)) / kCell, 0, (view.height - 1) / kCell);
    int u, v;
    ProposalCentre(view, cx, cy, &u, &v);
    if (std::hypot(u - label.u, v - label.v) <= kPositiveRadiusPx)
      add_positive(u, v);
    else if (BrightCentre(view, cx, cy, &u, &v) && std::hypot(u - label.u, v - label.v) <= kPositiveRadiusPx)
      add_positive(u, v);
  }
  // Backgrounds for synthetic patches: random places away from the spot, and hard negatives.
  std::vector<RawPatch> backgrounds;
  for (int i = 0; i < 6 && backgrounds.size() < 2; ++i) {
    const int u = static_cast<int>(rng() % view.width), v = static_cast<int>(rng() % view.height);
    if (label.has_spot && std::hypot(u - label.u, v - label.v) < 24) continue;
    backgrounds.push_back(CutPatch(view, u, v));
  }
  for (std::size_t i = 0; i < negatives.size() && i < 2; ++i) backgrounds.push_back(negatives[i]);
  for (const RawPatch& b : backgrounds) AddMatchedPair(b, &rng, out);
  if (!backgrounds.empty()) AddDistractor(backgrounds[rng() % backgrounds.size()], &rng, out);
  // White on white: two pairs and an LED on plain bright surfaces (no glints there: a matte
  // board has none, and a clipped white core with a faint pink ring would be one).
  for (int i = 0; i < 2; ++i) AddMatchedPair(BrightSurface(&rng), &rng, out);
  AddDistractor(BrightSurface(&rng), &rng, out, /*glints=*/false);
}

double TrainVerifier(VerifierNet& verifier, const PatchSet& set, int epochs, double lr_scale, std::mt19937_64& rng,
                     const std::function<void(const std::string&)>& say) {
  const long n = static_cast<long>(set.patches.size());
  torch::Tensor raw = torch::empty({n, kRawPatch, kRawPatch, 3}, torch::kUInt8);
  for (long i = 0; i < n; ++i)
    std::memcpy(raw.data_ptr<std::uint8_t>() + i * static_cast<long>(sizeof(RawPatch)), set.patches[i].data(), sizeof(RawPatch));
  const torch::Tensor labels = torch::tensor(set.labels);
  torch::optim::Adam opt(verifier->parameters(), torch::optim::AdamOptions(1e-3 * lr_scale).weight_decay(1e-5));
  double loss_mean = 0;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    if (epoch == (2 * epochs) / 3)
      for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(3e-4 * lr_scale);
    const torch::Tensor perm = torch::randperm(n);
    double sum = 0;
    int batches = 0;
    for (long i = 0; i < n; i += 128) {
      const torch::Tensor idx = perm.slice(0, i, std::min(n, i + 128));
      torch::Tensor x = PatchInput(raw.index_select(0, idx));
      // A spot has no orientation: the 8 flips and rotations (centre pixel 16 stays near 16).
      if (rng() % 2) x = x.flip({3});
      if (rng() % 2) x = x.flip({2});
      if (rng() % 2) x = x.transpose(2, 3);
      const torch::Tensor loss = torch::binary_cross_entropy_with_logits(verifier->forward(x.contiguous()), labels.index_select(0, idx));
      sum += Step(opt, loss);
      ++batches;
    }
    loss_mean = sum / std::max(1, batches);
    say(EpochLine('B', epoch, epochs, loss_mean));
  }
  return loss_mean;
}

}  // namespace

std::string TrainSpotNet(const SpotNetTrainingOptions& o, const std::function<void(const std::string&)>& log) {
  if (o.datasets.empty()) throw std::invalid_argument("laser train: at least one --dataset DIR");
  if (o.out.empty()) throw std::invalid_argument("laser train: --out FILE is required");
  if (o.epochs_b < 1 || o.epochs_a < (o.init.empty() ? 1 : 0))
    throw std::invalid_argument(o.init.empty() ? "laser train: epochs must be >= 1"
                                               : "laser train: stage-B epochs must be >= 1, stage-A epochs >= 0");
  torch::manual_seed(o.seed);
  torch::set_num_threads(std::max(1, o.num_threads));
  const FlushDenormalsOnAllThreads fast_floats;
  std::mt19937_64 rng(o.seed);
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto say = [&](const std::string& s) {
    if (log) {
      std::ostringstream line;
      line.precision(0);
      line << std::fixed << "[" << seconds() << " s] " << s;
      log(line.str());
    }
  };
  std::vector<LabelledImage> train, held_out;
  long index = 0;
  for (const auto& dir : o.datasets)
    for (const LaserLabel& label : ReadLaserDataset(dir)) (index++ % 7 == 3 ? held_out : train).push_back({dir / label.file, label});
  if (train.empty()) throw std::invalid_argument("laser train: the datasets hold no images");

  // 1. Stage A. From `init`: both nets start from its weights, at a third of the learning rates.
  ProposalNet proposal;
  VerifierNet verifier;
  const double lr_scale = o.init.empty() ? 1.0 : 0.3;
  if (!o.init.empty()) {
    LoadWeights(o.init, proposal, verifier);
    say("starting from " + o.init.string());
  }
  double loss_a = 0;
  if (o.epochs_a > 0) {
    // Images are read (and mined below) on all threads: reading is most of the time otherwise.
    std::vector<CellExample> examples(train.size());
    ForEachImage(train.size(), o.num_threads, o.seed, [&](std::size_t i, std::mt19937_64& image_rng) {
      examples[i] = MakeCellExample(ReadRgbImage(train[i].file), train[i].label, image_rng);
    });
    say("loaded " + std::to_string(examples.size()) + " training images");
    loss_a = TrainProposal(proposal, examples, o.epochs_a, lr_scale, rng, say);
  }
  proposal->eval();

  // 2. Stage-B patches.
  std::vector<PatchSet> per_image(train.size());
  ForEachImage(train.size(), o.num_threads, o.seed + 1, [&](std::size_t i, std::mt19937_64& image_rng) {
    MinePatches(proposal, ReadRgbImage(train[i].file).view(), train[i].label, image_rng, &per_image[i]);
  });
  PatchSet patches;
  for (PatchSet& set : per_image) {
    patches.patches.insert(patches.patches.end(), set.patches.begin(), set.patches.end());
    patches.labels.insert(patches.labels.end(), set.labels.begin(), set.labels.end());
    set = {};
  }
  const long positives = std::count(patches.labels.begin(), patches.labels.end(), 1.0f);
  say("mined " + std::to_string(patches.patches.size()) + " patches, " + std::to_string(positives) + " with a spot");

  // 3. Stage B.
  const double loss_b = TrainVerifier(verifier, patches, o.epochs_b, lr_scale, rng, say);
  const long n_patches = static_cast<long>(patches.patches.size());
  patches = {};
  verifier->eval();

  // 4. Threshold on the held-out images: the lowest at which 1.5 % of the spot-free ones reach
  // it (ChooseThreshold), at least 0.5. Also how often the spot is among stage A's proposals.
  const NnSpotDetectorParams defaults;
  std::vector<ScoredImage> scored;
  int proposed = 0, with_spot = 0;
  {
    torch::NoGradGuard no_grad;
    for (const LabelledImage& item : held_out) {
      const RgbImage image = ReadRgbImage(item.file);
      const double radius = 8.0 * image.width / 1280.0;
      const SpotDetection d = Run(proposal, verifier, image.view(), defaults.top_k);
      const bool on_spot = item.label.has_spot && std::hypot(d.u - item.label.u, d.v - item.label.v) <= radius;
      scored.push_back({d.confidence, item.label.has_spot, on_spot});
      if (!item.label.has_spot) continue;
      ++with_spot;
      for (const Proposal& c : Proposals(proposal, image.view(), defaults.top_k, kSecondReadings))
        if (std::hypot(c.u - item.label.u, c.v - item.label.v) <= radius) {
          ++proposed;
          break;
        }
    }
  }
  const OperatingPoint point = ChooseThreshold(scored, kSpotNetCalibrationFalsePositives);
  const double threshold = point.threshold, recall = point.recall, fpr = point.false_positive_rate;
  const double proposal_recall = with_spot ? static_cast<double>(proposed) / with_spot : 0.0;
  say("held-out " + std::to_string(held_out.size()) + " images: threshold " + std::to_string(threshold) + ", recall " +
      std::to_string(recall) + ", false-positive rate " + std::to_string(fpr) + ", spot among the proposals " +
      std::to_string(proposal_recall));

  SaveWeights(o.out, proposal, verifier, threshold);
  std::ostringstream s;
  s << "{\"images\": " << train.size() << ", \"held_out\": " << held_out.size() << ", \"threshold\": " << threshold
    << ", \"held_out_recall\": " << recall << ", \"held_out_false_positive_rate\": " << fpr
    << ", \"held_out_proposal_recall\": " << proposal_recall << ", \"patches\": " << n_patches
    << ", \"patches_with_spot\": " << positives << ", \"loss_a\": " << loss_a << ", \"loss_b\": " << loss_b
    << ", \"seconds\": " << seconds() << "}";
  return s.str();
}

}  // namespace marionette
