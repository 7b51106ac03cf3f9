// Training SpotNet from laser datasets (nn_spot_detector.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/perception/image_io.h"
#include "marionette/perception/laser_labels.h"
#include "spot_net.h"

namespace marionette {

using namespace spotnet;

namespace {

struct Example {
  torch::Tensor features;  // [8, gh, gw]
  torch::Tensor target;    // [1, gh, gw]
};

}  // namespace

std::string TrainSpotNet(const SpotNetTrainingOptions& o, const std::function<void(const std::string&)>& log) {
  if (o.datasets.empty()) throw std::invalid_argument("laser train: at least one --dataset DIR");
  if (o.out.empty()) throw std::invalid_argument("laser train: --out FILE is required");
  torch::manual_seed(o.seed);
  torch::set_num_threads(std::max(1, o.num_threads));
  std::mt19937_64 rng(o.seed);
  auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  // Load every image once: stage-A examples and stage-B patches (positives at the spot, hard
  // negatives where the proposal heuristics would look: the most spot-like cells elsewhere).
  std::vector<Example> examples;
  std::vector<torch::Tensor> patches;
  std::vector<float> patch_labels;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<std::filesystem::path, LaserLabel>> held_out;  // for the threshold
  long index = 0;
  for (const auto& dir : o.datasets) {
    for (const LaserLabel& label : ReadLaserDataset(dir)) {
      if (index++ % 7 == 3) {
        held_out.emplace_back(dir, label);
        continue;
      }
      const RgbImage image = ReadRgbImage(dir / label.file);
      const RgbImageView view = image.view();
      Example e;
      e.features = CellFeatures(view);
      const int gh = static_cast<int>(e.features.size(1)), gw = static_cast<int>(e.features.size(2));
      e.target = torch::zeros({1, gh, gw});
      int spot_cx = -100, spot_cy = -100;
      if (label.has_spot) {
        spot_cx = std::clamp(static_cast<int>(std::lround(label.u)) / kCell, 0, gw - 1);
        spot_cy = std::clamp(static_cast<int>(std::lround(label.v)) / kCell, 0, gh - 1);
        e.target[0][spot_cy][spot_cx] = 1.0f;
        int u, v;
        CellCentre(view, spot_cx, spot_cy, &u, &v);
        patches.push_back(Patch(view, u, v));
        patch_labels.push_back(1.0f);
        // Also from the neighbouring cells (the proposal may pick one of them).
        for (int k = 0; k < 2; ++k) {
          const int cx = std::clamp(spot_cx + static_cast<int>(rng() % 3) - 1, 0, gw - 1);
          const int cy = std::clamp(spot_cy + static_cast<int>(rng() % 3) - 1, 0, gh - 1);
          CellCentre(view, cx, cy, &u, &v);
          if (std::hypot(u - label.u, v - label.v) <= 4.0) {
            patches.push_back(Patch(view, u, v));
            patch_labels.push_back(1.0f);
          }
        }
      }
      // Hard negatives: cells with the highest redness/whiteness away from the spot; a few random.
      const torch::Tensor score = (e.features[6] + 0.5 * e.features[7] + 0.3 * e.features[0]).flatten();
      const auto top = score.topk(std::min<long>(12, score.numel()));
      int negatives = 0;
      for (int i = 0; i < 12 && negatives < 6; ++i) {
        const long cell = std::get<1>(top)[i].item<long>();
        const int cx = static_cast<int>(cell % gw), cy = static_cast<int>(cell / gw);
        if (std::abs(cx - spot_cx) <= 2 && std::abs(cy - spot_cy) <= 2) continue;
        int u, v;
        CellCentre(view, cx, cy, &u, &v);
        patches.push_back(Patch(view, u, v));
        patch_labels.push_back(0.0f);
        ++negatives;
      }
      for (int i = 0; i < 2; ++i) {
        const int cx = static_cast<int>(rng() % gw), cy = static_cast<int>(rng() % gh);
        if (std::abs(cx - spot_cx) <= 2 && std::abs(cy - spot_cy) <= 2) continue;
        int u, v;
        CellCentre(view, cx, cy, &u, &v);
        patches.push_back(Patch(view, u, v));
        patch_labels.push_back(0.0f);
      }
      examples.push_back(std::move(e));
    }
  }
  if (examples.empty()) throw std::invalid_argument("laser train: the datasets hold no images");
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    std::ostringstream s;
    s << "loaded " << examples.size() << " images, " << patches.size() << " patches in " << load_s << " s";
    say(s.str());
  }

  // Stage A: per-cell binary cross-entropy, positives weighted up (one cell per image). Images
  // of one size are batched together.
  ProposalNet proposal;
  torch::optim::Adam opt_a(proposal->parameters(), torch::optim::AdamOptions(2e-3));
  const torch::Tensor pos_weight = torch::full({1}, 50.0);
  double loss_a = 0;
  std::vector<std::size_t> order(examples.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (int epoch = 0; epoch < o.epochs_a; ++epoch) {
    // Shuffled, then grouped by image size (stable), so a batch holds one size and no image of
    // a mixed-size dataset is left out.
    std::shuffle(order.begin(), order.end(), rng);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto& fa = examples[a].features;
      const auto& fb = examples[b].features;
      return std::make_pair(fa.size(1), fa.size(2)) < std::make_pair(fb.size(1), fb.size(2));
    });
    double sum = 0;
    int batches = 0;
    for (std::size_t i = 0; i < order.size();) {
      std::vector<torch::Tensor> x, y;
      for (; i < order.size() && x.size() < 8; ++i) {
        if (!x.empty() && examples[order[i]].features.sizes() != x.front().sizes()) break;
        x.push_back(examples[order[i]].features);
        y.push_back(examples[order[i]].target);
      }
      const torch::Tensor logits = proposal->forward(torch::stack(x));
      const torch::Tensor loss = torch::binary_cross_entropy_with_logits(
          logits, torch::stack(y), {}, pos_weight, at::Reduction::Mean);
      opt_a.zero_grad();
      loss.backward();
      opt_a.step();
      sum += loss.item<double>();
      ++batches;
    }
    loss_a = sum / std::max(1, batches);
    say("stage A epoch " + std::to_string(epoch + 1) + "/" + std::to_string(o.epochs_a) + " loss " + std::to_string(loss_a));
  }

  // Stage B: spot vs distractor on 32x32 patches, with flips (a spot has no orientation).
  VerifierNet verifier;
  torch::optim::Adam opt_b(verifier->parameters(), torch::optim::AdamOptions(1e-3));
  const torch::Tensor all_patches = torch::stack(patches);
  const torch::Tensor all_labels = torch::tensor(patch_labels);
  patches = {};  // the stacked copy is all that is needed now
  const long n = all_patches.size(0);
  double loss_b = 0;
  for (int epoch = 0; epoch < o.epochs_b; ++epoch) {
    const torch::Tensor perm = torch::randperm(n);
    double sum = 0;
    int batches = 0;
    for (long i = 0; i < n; i += 64) {
      const torch::Tensor idx = perm.slice(0, i, std::min(n, i + 64));
      torch::Tensor x = all_patches.index_select(0, idx);
      if (rng() % 2) x = x.flip({3});
      if (rng() % 2) x = x.flip({2});
      const torch::Tensor loss = torch::binary_cross_entropy_with_logits(verifier->forward(x), all_labels.index_select(0, idx));
      opt_b.zero_grad();
      loss.backward();
      opt_b.step();
      sum += loss.item<double>();
      ++batches;
    }
    loss_b = sum / std::max(1, batches);
    say("stage B epoch " + std::to_string(epoch + 1) + "/" + std::to_string(o.epochs_b) + " loss " + std::to_string(loss_b));
  }

  // Threshold calibration on the held-out images: the confidence below which ~98 % of the
  // spot-free ones stay, at least 0.5.
  proposal->eval();
  verifier->eval();
  std::vector<double> empty_conf;
  std::vector<std::pair<double, bool>> spot_conf;  // confidence, within 8 px (at 1280 px width)
  {
    torch::NoGradGuard no_grad;
    for (const auto& [dir, label] : held_out) {
      const RgbImage image = ReadRgbImage(dir / label.file);
      const SpotDetection d = Run(proposal, verifier, image.view(), 4);
      if (label.has_spot)
        spot_conf.emplace_back(d.confidence, std::hypot(d.u - label.u, d.v - label.v) <= 8.0 * image.width / 1280.0);
      else
        empty_conf.push_back(d.confidence);
    }
  }
  std::sort(empty_conf.begin(), empty_conf.end());
  double threshold = 0.5;
  if (!empty_conf.empty())
    threshold = std::max(0.5, std::min(0.999, empty_conf[std::min(empty_conf.size() - 1, empty_conf.size() * 98 / 100)] + 1e-4));
  int hits = 0, false_alarms = 0;
  for (const auto& [c, near] : spot_conf) hits += c >= threshold && near;
  for (double c : empty_conf) false_alarms += c >= threshold;
  const double recall = spot_conf.empty() ? 0.0 : static_cast<double>(hits) / spot_conf.size();
  const double fpr = empty_conf.empty() ? 0.0 : static_cast<double>(false_alarms) / empty_conf.size();
  say("held-out " + std::to_string(held_out.size()) + " images: threshold " + std::to_string(threshold) + ", recall " +
      std::to_string(recall) + ", false-positive rate " + std::to_string(fpr));

  torch::serialize::OutputArchive root, a, b;
  proposal->save(a);
  verifier->save(b);
  root.write("proposal", a);
  root.write("verifier", b);
  root.write("threshold", torch::tensor(threshold, torch::kFloat64));
  std::filesystem::create_directories(o.out.parent_path().empty() ? "." : o.out.parent_path());
  root.save_to(o.out.string());
  std::ostringstream s;
  s << "{\"images\": " << examples.size() << ", \"held_out\": " << held_out.size() << ", \"threshold\": " << threshold
    << ", \"held_out_recall\": " << recall << ", \"held_out_false_positive_rate\": " << fpr << ", \"patches\": " << n
    << ", \"loss_a\": " << loss_a << ", \"loss_b\": " << loss_b
    << ", \"seconds\": " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << "}";
  return s.str();
}

}  // namespace marionette
