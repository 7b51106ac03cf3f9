// `marionette laser dataset|train|eval|detect|calibrate`: laser-spot detector datasets,
// training, side-by-side evaluation, detection on a directory of images, and choosing SpotNet's
// operating point on validation images (wiring only).

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/tools/laser_dataset.h"
#include "marionette/tools/laser_evaluation.h"
#include "marionette/perception/hsv_spot_detector.h"
#include "marionette/perception/image_io.h"

namespace marionette::cli {
namespace {

constexpr const char* kUsage = R"(usage:
  marionette laser dataset --out DIR --count N [--seed S] [--width W --height H]
                           [--procedural F] [--no-spot F] [--backgrounds DIR [--photos F]] [--objects DIR]
                           [--spot-brightness B]
      rendered laser scenes (whiteboard, wood, fabric, dark, glossy, painted, walls, floor; table
      tops seen at grazing angles with small objects pointed at; lighting, exposure, distances
      0.3-3 m, red objects, LEDs, glints) and procedural 2D backgrounds; with --backgrounds,
      a fraction F (default 0.3) on crops of the photographs in DIR (your own room); with
      --objects, cut-out object pictures (PNGs with transparency) pasted into the photo and
      procedural images as clutter, the spot on one of them in ~40 % of those with a spot;
      with motion blur, sensor noise and JPEG artefacts; >= 25 % without a spot; labels in
      DIR/annotations.json (COCO). --spot-brightness B (0.1-100, default 1): every spot's light
      times B (a stronger pointer, a dimmer room: far spots become clipped white dots).
  marionette laser train --dataset DIR[,DIR...] [--out FILE] [--epochs N | --epochs-a A --epochs-b B]
                         [--seed S] [--threads T] [--init WEIGHTS]
      trains SpotNet (the NN detector) on CPU (defaults: 12 proposal and 12 verifier epochs, 2
      threads); default FILE: DATA/models/spotnet.pt (the weights the detector loads). With
      --init, fine-tunes those weights instead (e.g. the shipped ones on your own rooms;
      --epochs-a 0 keeps their proposal stage).
  marionette laser eval --dataset DIR [--detector nn|hsv|all] [--weights FILE] [--threshold T] [--max-images N]
      precision, recall, F1, false-positive rate on images without a spot, median/95 % pixel
      error, ms per frame; by distance and surface; detectors side by side (JSON).
  marionette laser detect --images DIR --out FILE.json [--detector nn|hsv] [--weights FILE] [--threshold T]
      one entry per .png/.jpg in DIR: {"image", "detected", "u", "v", "confidence"}.
      --threshold: SpotNet's confidence for "detected" (default: the one stored with its weights).
  marionette laser calibrate --dataset DIR[,DIR...] [--weights FILE] [--false-positives F] [--out FILE]
      chooses SpotNet's operating point on labelled images it was not trained on (your own
      validation set): the lowest threshold (at least 0.5) that at most a fraction F (default
      0.015) of the spot-free images reach; prints recall and false-positive rate there, at the
      stored threshold and at 0.3-0.95, overall and per dataset (JSON); with --out, writes the
      weights with that threshold stored (FILE may be the --weights file itself).
)";

// The directories of a comma-separated `--dataset` list (empty items dropped).
std::vector<std::filesystem::path> DatasetDirs(const Args& args) {
  std::vector<std::filesystem::path> dirs;
  std::stringstream list(args.Get("--dataset"));
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) dirs.push_back(item);
  return dirs;
}

std::filesystem::path WeightsPath(const Args& args) {
  if (args.Has("--weights")) return args.Get("--weights");
  return ResolveDataDir(args.Get("--data")) / "models" / "spotnet.pt";
}

// SpotNet's parameters: `--threshold T` (0..1) in place of the threshold stored with the weights.
NnSpotDetectorParams NnParams(const Args& args) {
  NnSpotDetectorParams params;
  if (args.Has("--threshold")) {
    params.threshold = args.GetDouble("--threshold", -1.0);
    if (!(params.threshold >= 0.0 && params.threshold <= 1.0))
      throw std::invalid_argument("--threshold " + args.Get("--threshold") + ": expected a confidence in [0, 1]");
  }
  return params;
}

std::unique_ptr<SpotDetector> MakeDetector(const std::string& name, const Args& args) {
  if (name == "hsv") return std::make_unique<HsvSpotDetector>();
  if (name == "nn") return std::make_unique<NnSpotDetector>(WeightsPath(args), NnParams(args));
  throw std::invalid_argument("--detector " + name + ": expected nn or hsv");
}

int Train(const Args& args) {
  SpotNetTrainingOptions o;
  o.datasets = DatasetDirs(args);
  o.out = WeightsPath(args);
  if (args.Has("--out")) o.out = args.Get("--out");
  if (args.Has("--epochs")) o.epochs_a = o.epochs_b = static_cast<int>(args.GetInt("--epochs", 1));
  o.epochs_a = static_cast<int>(args.GetInt("--epochs-a", o.epochs_a));
  o.epochs_b = static_cast<int>(args.GetInt("--epochs-b", o.epochs_b));
  if (args.Has("--init")) o.init = args.Get("--init");
  if (o.epochs_b < 1 || o.epochs_a < (o.init.empty() ? 1 : 0))
    throw std::invalid_argument(o.init.empty() ? "--epochs, --epochs-a, --epochs-b must be >= 1"
                                               : "--epochs-b must be >= 1 and --epochs-a >= 0 (0: keep stage A of --init)");
  o.seed = args.GetSeed();
  o.num_threads = static_cast<int>(args.GetInt("--threads", 2));
  const std::string summary = TrainSpotNet(o, [](const std::string& line) { std::cerr << "laser train: " << line << "\n"; });
  std::cout << summary << "\n";
  std::cerr << "laser train: weights -> " << o.out.string() << "\n";
  return 0;
}

int Dataset(const Args& args) {
  LaserDatasetOptions o;
  o.out_dir = args.Get("--out");
  o.count = static_cast<int>(args.GetInt("--count", 0));
  o.seed = args.GetSeed();
  o.width = static_cast<int>(args.GetInt("--width", 1280));
  o.height = static_cast<int>(args.GetInt("--height", 720));
  o.procedural_fraction = args.GetDouble("--procedural", 0.3);
  o.no_spot_fraction = args.GetDouble("--no-spot", 0.3);
  o.spot_brightness = args.GetDouble("--spot-brightness", 1.0);
  if (args.Has("--backgrounds")) o.backgrounds = args.Get("--backgrounds");
  o.photo_fraction = args.GetDouble("--photos", 0.3);
  if (args.Has("--objects")) o.objects = args.Get("--objects");
  const LaserDatasetSummary s = GenerateLaserDataset(o, [&](int i) {
    if ((i + 1) % 100 == 0) std::cerr << "laser dataset: " << i + 1 << "/" << o.count << " images\n";
  });
  nlohmann::json j = {{"out", o.out_dir.string()}, {"images", s.images}, {"with_spot", s.with_spot},
                      {"without_spot", s.without_spot}, {"per_surface", s.per_surface}, {"seconds", s.seconds}};
  if (!o.backgrounds.empty()) j["photos"] = s.photos, j["skipped_photos"] = s.skipped;
  if (!o.objects.empty()) j["objects"] = s.objects, j["skipped_objects"] = s.skipped_objects;
  for (const std::string& why : s.skipped) std::cerr << "laser dataset: skipped background " << why << "\n";
  for (const std::string& why : s.skipped_objects) std::cerr << "laser dataset: skipped object " << why << "\n";
  std::cout << j.dump(2) << "\n";
  return 0;
}

int Eval(const Args& args) {
  if (!args.Has("--dataset")) throw std::invalid_argument("laser eval: --dataset DIR is required");
  std::vector<std::unique_ptr<SpotDetector>> owned;
  const std::string which = args.Get("--detector", "all");
  if (which == "all") {
    owned.push_back(MakeDetector("nn", args));
    owned.push_back(MakeDetector("hsv", args));
  } else {
    owned.push_back(MakeDetector(which, args));
  }
  std::vector<SpotDetector*> detectors;
  for (auto& d : owned) detectors.push_back(d.get());
  LaserEvaluationOptions options;
  options.max_images = static_cast<int>(args.GetInt("--max-images", 0));
  const nlohmann::json result = EvaluateSpotDetectors(args.Get("--dataset"), detectors, options);
  for (const auto& s : result["skipped"]) std::cerr << "laser eval: skipped " << s["reason"].get<std::string>() << "\n";
  if (result["images"].get<int>() == 0) throw std::runtime_error("laser eval: " + args.Get("--dataset") + ": no image could be evaluated");
  std::cout << result.dump(2) << "\n";
  return 0;
}

int Detect(const Args& args) {
  if (!args.Has("--images") || !args.Has("--out")) throw std::invalid_argument("laser detect: --images DIR and --out FILE.json are required");
  const auto images = ListImages(args.Get("--images"));
  if (images.empty()) throw std::invalid_argument("laser detect: " + args.Get("--images") + ": no .png or .jpg images");
  auto detector = MakeDetector(args.Get("--detector", "nn"), args);
  nlohmann::json out = nlohmann::json::array();
  int skipped = 0;
  for (const auto& path : images) {
    RgbImage image;
    try {
      image = ReadRgbImage(path);
    } catch (const std::exception& e) {
      std::cerr << "laser detect: skipped " << e.what() << "\n";
      ++skipped;
      continue;
    }
    SpotDetection d;
    try {
      d = detector->Detect(image.view());
    } catch (const std::invalid_argument& e) {  // e.g. smaller than the detector can look at
      std::cerr << "laser detect: skipped " << path.string() << ": " << image.width << "x" << image.height << " pixels: " << e.what() << "\n";
      ++skipped;
      continue;
    }
    out.push_back({{"image", path.filename().string()}, {"detected", d.detected}, {"u", d.u}, {"v", d.v},
                   {"confidence", d.confidence}});
  }
  std::ofstream file(args.Get("--out"));
  if (!file) throw std::runtime_error(args.Get("--out") + ": cannot write");
  file << out.dump(2) << "\n";
  std::cerr << "laser detect: " << out.size() << " images, " << skipped << " skipped -> " << args.Get("--out") << "\n";
  return 0;
}

nlohmann::json PointJson(const OperatingPoint& p) {
  return {{"threshold", p.threshold}, {"recall", p.recall}, {"false_positive_rate", p.false_positive_rate},
          {"images_with_spot", p.spots}, {"images_without_spot", p.spot_free}};
}

int Calibrate(const Args& args) {
  if (!args.Has("--dataset")) throw std::invalid_argument("laser calibrate: --dataset DIR[,DIR...] is required");
  const double budget = args.GetDouble("--false-positives", kSpotNetCalibrationFalsePositives);
  if (!(budget >= 0.0 && budget < 1.0))
    throw std::invalid_argument("--false-positives " + args.Get("--false-positives") + ": expected a fraction in [0, 1)");
  const std::vector<std::filesystem::path> dirs = DatasetDirs(args);
  if (dirs.empty()) throw std::invalid_argument("laser calibrate: --dataset names no directory");
  const std::filesystem::path weights = WeightsPath(args);
  NnSpotDetector detector(weights);
  std::vector<ScoredImage> all;
  std::vector<std::pair<std::string, std::vector<ScoredImage>>> per_dataset;
  for (const std::filesystem::path& dir : dirs) {
    nlohmann::json skipped;
    std::vector<ScoredImage> scored = ScoreSpotDetector(dir, detector, {}, &skipped);
    for (const auto& s : skipped) std::cerr << "laser calibrate: skipped " << s["reason"].get<std::string>() << "\n";
    std::cerr << "laser calibrate: " << dir.string() << ": " << scored.size() << " images\n";
    all.insert(all.end(), scored.begin(), scored.end());
    per_dataset.emplace_back(dir.string(), std::move(scored));
  }
  if (all.empty()) throw std::runtime_error("laser calibrate: " + args.Get("--dataset") + ": no image could be scored");
  const OperatingPoint chosen = ChooseThreshold(all, budget);
  nlohmann::json j = {{"weights", weights.string()}, {"false_positive_budget", budget}, {"chosen", PointJson(chosen)},
                      {"stored", PointJson(EvaluateThreshold(all, detector.threshold()))}};
  if (chosen.spot_free == 0) std::cerr << "laser calibrate: no spot-free image: the threshold is the floor, 0.5\n";
  for (const auto& [dir, scored] : per_dataset) j["per_dataset"][dir] = PointJson(EvaluateThreshold(scored, chosen.threshold));
  for (const double t : {0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95}) j["operating_points"].push_back(PointJson(EvaluateThreshold(all, t)));
  if (args.Has("--out")) {
    WriteSpotNetThreshold(weights, chosen.threshold, args.Get("--out"));
    j["out"] = args.Get("--out");
    std::cerr << "laser calibrate: threshold " << chosen.threshold << " -> " << args.Get("--out") << "\n";
  }
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

int RunLaserCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--out", "--count", "--seed", "--width", "--height", "--procedural", "--no-spot", "--backgrounds", "--photos", "--objects", "--spot-brightness",
                                 "--dataset", "--detector", "--max-images", "--images", "--weights", "--data", "--threshold",
                                 "--epochs", "--epochs-a", "--epochs-b", "--threads", "--init", "--false-positives"},
                          {});
  if (args.help || args.positional.size() != 1) {
    std::cout << kUsage;
    return args.help ? 0 : 2;
  }
  const std::string& sub = args.positional[0];
  if (sub == "dataset") return Dataset(args);
  if (sub == "train") return Train(args);
  if (sub == "eval") return Eval(args);
  if (sub == "detect") return Detect(args);
  if (sub == "calibrate") return Calibrate(args);
  throw std::invalid_argument("laser: unknown subcommand '" + sub + "' (dataset, train, eval, detect, calibrate)");
}

}  // namespace marionette::cli
