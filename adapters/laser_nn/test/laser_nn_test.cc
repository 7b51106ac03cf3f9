// SpotNet plumbing: training writes weights the detector loads; the detector's contract on
// any image size; clear errors for bad weight files. (Accuracy is measured by `marionette
// laser eval` on datasets, see the README.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/core/laser/spot_appearance.h"
#include "marionette/perception/image_augment.h"
#include "marionette/perception/image_io.h"
#include "../src/spot_net.h"

namespace marionette {
namespace {

namespace fs = std::filesystem;

// A tiny dataset on procedural backgrounds, written in the dataset layout.
fs::path TinyDataset() {
  const fs::path dir = fs::temp_directory_path() / "marionette_laser_nn_tiny";
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  std::mt19937_64 rng(4);
  std::ofstream coco(dir / "annotations.json");
  coco << "{\"images\": [";
  for (int i = 0; i < 24; ++i) {
    RgbImage image = ProceduralBackground(160, 96, &rng);
    const bool spot = i % 3 != 0;
    const double u = 20 + (i * 37) % 120, v = 10 + (i * 23) % 70;
    if (spot) CompositeSpot(image.rgb.data(), 160, 96, Eigen::Vector2d(u, v), 1.2, 2.5, SpotAppearance{});
    const std::string name = "images/" + std::to_string(i) + ".png";
    WriteRgbImage(dir / name, image);
    coco << (i ? "," : "") << "{\"id\": " << i << ", \"file_name\": \"" << name << "\", \"width\": 160, \"height\": 96, "
         << "\"has_spot\": " << (spot ? "true" : "false") << ", \"center_uv\": "
         << (spot ? "[" + std::to_string(u) + ", " + std::to_string(v) + "]" : std::string("null"))
         << ", \"surface\": \"procedural\", \"source\": \"procedural\"}";
  }
  coco << "], \"annotations\": [], \"categories\": []}\n";
  return dir;
}

// Training options for the tiny dataset at `data`: weights to data/out, `epochs` per stage.
SpotNetTrainingOptions TinyTraining(const fs::path& data, const std::string& out, int epochs, int threads) {
  SpotNetTrainingOptions o;
  o.datasets = {data};
  o.out = data / out;
  o.epochs_a = o.epochs_b = epochs;
  o.num_threads = threads;
  return o;
}

TEST(SpotNet, TrainsSavesLoadsAndDetects) {
  const fs::path data = TinyDataset();
  const SpotNetTrainingOptions o = TinyTraining(data, "spotnet.pt", 2, 1);
  int lines = 0;
  const std::string summary = TrainSpotNet(o, [&](const std::string&) { ++lines; });
  EXPECT_NE(summary.find("\"images\": 21"), std::string::npos) << summary;  // 24, every 7th held out
  EXPECT_NE(summary.find("\"held_out\": 3"), std::string::npos) << summary;
  EXPECT_GE(lines, 5);
  ASSERT_TRUE(fs::exists(o.out));
  NnSpotDetector detector(o.out);
  EXPECT_EQ(detector.name(), "nn");
  EXPECT_GE(detector.threshold(), 0.5);  // calibrated, stored with the weights
  NnSpotDetectorParams fixed;
  fixed.threshold = 0.3;
  EXPECT_EQ(NnSpotDetector(o.out, fixed).threshold(), 0.3);
  for (const auto& [w, h] : {std::pair{160, 96}, std::pair{333, 201}}) {  // any size
    std::mt19937_64 rng(9);
    RgbImage image = ProceduralBackground(w, h, &rng);
    const SpotDetection d = detector.Detect(image.view());
    EXPECT_GE(d.confidence, 0.0);
    EXPECT_LE(d.confidence, 1.0);
    EXPECT_EQ(d.detected, d.confidence >= detector.threshold());
    EXPECT_TRUE(std::isfinite(d.u) && std::isfinite(d.v));
  }
}

// Training with `o` fails with an E whose message names `name`, and writes no weights.
template <class E>
void ExpectTrainingErrorNaming(const SpotNetTrainingOptions& o, const std::string& name) {
  try {
    TrainSpotNet(o);
    FAIL() << "expected an error naming " << name;
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.out));
}

TEST(SpotNet, TrainingOnTwoThreadsNamesACorruptImageAndWritesNothing) {
  const fs::path data = TinyDataset();
  std::ofstream(data / "images/5.png", std::ios::trunc) << "not a png";
  // Images are read on both threads: the worker's error reaches the caller.
  ExpectTrainingErrorNaming<std::exception>(TinyTraining(data, "spotnet.pt", 1, 2), "5.png");
}

// Every parameter of a module, flattened into one vector.
torch::Tensor Flat(torch::nn::Module& m) {
  std::vector<torch::Tensor> all;
  for (const torch::Tensor& p : m.parameters()) all.push_back(p.detach().flatten());
  return torch::cat(all);
}

TEST(SpotNet, FineTunesGivenWeightsAndKeepsTheirStageAWithZeroStageAEpochs) {
  const fs::path data = TinyDataset();
  const SpotNetTrainingOptions o = TinyTraining(data, "first.pt", 1, 1);
  TrainSpotNet(o);
  SpotNetTrainingOptions tune = o;
  tune.init = o.out;
  tune.out = data / "tuned.pt";
  tune.epochs_a = 0;
  tune.seed = 2;
  std::vector<std::string> lines;
  TrainSpotNet(tune, [&](const std::string& line) { lines.push_back(line); });
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("first.pt"), std::string::npos) << lines.front();
  spotnet::ProposalNet p1, p2;
  spotnet::VerifierNet v1, v2;
  spotnet::LoadWeights(o.out, p1, v1);
  EXPECT_GE(spotnet::LoadWeights(tune.out, p2, v2), 0.5);  // calibrated again
  EXPECT_TRUE(torch::equal(Flat(*p1), Flat(*p2)));         // stage A kept
  const torch::Tensor a = Flat(*v1), b = Flat(*v2);
  EXPECT_FALSE(torch::equal(a, b));  // stage B trained further, from the given weights:
  EXPECT_LT((a - b).norm().item<double>(), 0.5 * a.norm().item<double>());  // near them, not afresh
  // Zero stage-A epochs need weights to start from; a missing start is named.
  SpotNetTrainingOptions bad = tune;
  bad.init.clear();
  EXPECT_THROW(TrainSpotNet(bad), std::invalid_argument);
  bad.init = data / "missing.pt";
  bad.out = data / "never.pt";
  ExpectTrainingErrorNaming<std::runtime_error>(bad, "missing.pt");
}

TEST(SpotNet, ProposalsAreCentredOnTheSpotNotOnTheRingOfALargeClippedOne) {
  // A near, bright spot: clipped white core, red ring; its most spot-like pixels lie on the ring.
  const int w = 200, h = 120;
  RgbImage image;
  image.width = w;
  image.height = h;
  image.rgb.assign(static_cast<std::size_t>(w) * h * 3, 110);
  const Eigen::Vector2d centre(100.3, 60.7);
  CompositeSpot(image.rgb.data(), w, h, centre, 5.0, 6.0, SpotAppearance{});
  int cells = 0;
  for (int cy = 0; cy < h / spotnet::kCell; ++cy)
    for (int cx = 0; cx < w / spotnet::kCell; ++cx) {
      const Eigen::Vector2d cell((cx + 0.5) * spotnet::kCell, (cy + 0.5) * spotnet::kCell);
      if ((cell - centre).norm() > 12.0) continue;  // the cells the spot lights
      int u, v;
      spotnet::ProposalCentre(image.view(), cx, cy, &u, &v);
      EXPECT_LE((Eigen::Vector2d(u, v) - centre).norm(), 1.5) << "cell " << cx << "," << cy;
      ++cells;
    }
  EXPECT_GE(cells, 4);
}

TEST(SpotNet, ASecondReadingFindsANearSpotInItsOwnRedGlow) {
  // A near pointer: the clipped core sits in a wide halo that is itself red to full scale, so
  // spot-likeness is flat over the glow and its centroid may land beside the core; brightness
  // still peaks on the core.
  const int w = 200, h = 120;
  RgbImage image;
  image.width = w;
  image.height = h;
  for (int i = 0; i < w * h; ++i) image.rgb.insert(image.rgb.end(), {185, 190, 205});
  const Eigen::Vector2d centre(97.6, 58.3);
  SpotAppearance look;
  look.halo_scale = 5.0;
  look.halo_fraction = 0.8;
  CompositeSpot(image.rgb.data(), w, h, centre, 3.0, 8.0, look);
  int cells = 0, beside = 0;
  for (int cy = 0; cy < h / spotnet::kCell; ++cy)
    for (int cx = 0; cx < w / spotnet::kCell; ++cx) {
      const Eigen::Vector2d cell((cx + 0.5) * spotnet::kCell, (cy + 0.5) * spotnet::kCell);
      if ((cell - centre).norm() > 12.0) continue;
      int u, v;
      spotnet::ProposalCentre(image.view(), cx, cy, &u, &v);
      beside += (Eigen::Vector2d(u, v) - centre).norm() > 4.0;
      ASSERT_TRUE(spotnet::BrightCentre(image.view(), cx, cy, &u, &v)) << "cell " << cx << "," << cy;
      EXPECT_LE((Eigen::Vector2d(u, v) - centre).norm(), 1.5) << "cell " << cx << "," << cy;
      ++cells;
    }
  EXPECT_GE(cells, 4);
  EXPECT_GE(beside, 1);  // the case this test is about: the first reading lands beside the spot
  // On a plain surface nothing stands out: no second reading.
  RgbImage plain = image;
  std::fill(plain.rgb.begin(), plain.rgb.end(), 120);
  int u, v;
  EXPECT_FALSE(spotnet::BrightCentre(plain.view(), 3, 3, &u, &v));
}

TEST(SpotNet, SeesAWhitishSpotOnAGreenSurfaceByTheLightItAdds) {
  // A small spot on a green surface, whitish but not clipped (as seen in the datasets): neither
  // red-dominant nor white, so SpotLikeness is zero on every pixel of it.
  const int w = 160, h = 96;
  RgbImage image;
  image.width = w;
  image.height = h;
  image.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  std::mt19937_64 rng(2);
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int n = static_cast<int>(rng() % 13) - 6;
    image.rgb[i] = static_cast<std::uint8_t>(35 + n), image.rgb[i + 1] = static_cast<std::uint8_t>(122 + n);
    image.rgb[i + 2] = static_cast<std::uint8_t>(86 + n);
  }
  const double su = 83.4, sv = 45.6;  // in cell (10, 5), 3.4 px and 5.6 px from its corner
  for (int v = 40; v < 52; ++v)
    for (int u = 78; u < 90; ++u) {
      const double a = std::exp(-0.5 * ((u - su) * (u - su) + (v - sv) * (v - sv)) / (1.1 * 1.1));
      std::uint8_t* p = image.rgb.data() + (static_cast<std::size_t>(v) * w + u) * 3;
      const double added[3] = {145, 115, 120};
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::min(255.0, p[c] + a * added[c]));
    }
  const std::uint8_t* core = image.rgb.data() + (static_cast<std::size_t>(46) * w + 83) * 3;
  ASSERT_EQ(spotnet::SpotLikeness(core), 0.0f);  // the case this test is about

  int u, v;
  spotnet::ProposalCentre(image.view(), 10, 5, &u, &v);
  EXPECT_LE(std::hypot(u - su, v - sv), 1.0);
  double cu, cv;
  spotnet::Centroid(image.view(), 84, 46, &cu, &cv);
  EXPECT_LE(std::hypot(cu - su, cv - sv), 0.5);
}

TEST(SpotNet, BadWeightFilesAreExplained) {
  try {
    NnSpotDetector detector(fs::temp_directory_path() / "marionette_no_weights.pt");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("marionette_no_weights.pt"), std::string::npos);
  }
  const fs::path junk = fs::temp_directory_path() / "marionette_junk_weights.pt";
  std::ofstream(junk) << "junk";
  EXPECT_THROW(NnSpotDetector detector(junk), std::runtime_error);
}

}  // namespace
}  // namespace marionette
