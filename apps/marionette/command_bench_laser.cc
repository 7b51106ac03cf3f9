// `marionette bench laser`: laser-spot detector speed at 1280x720 on one CPU core, SpotNet and
// the HSV baseline side by side on the same images (JSON).

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <random>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/core/laser/spot_appearance.h"
#include "marionette/perception/hsv_spot_detector.h"
#include "marionette/perception/image_augment.h"
#include "marionette/perception/image_io.h"

namespace marionette::cli {

int RunBenchLaserCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--data", "--weights", "--images", "--width", "--height"}, {});
  if (args.help) {
    std::cout << "usage: marionette bench laser [--images N] [--width W --height H] [--weights FILE] [--data DIR]\n\n"
                 "Times SpotNet (1 thread) and the HSV baseline on the same N procedural images with a spot\n"
                 "(default 40 at 1280x720): ms per frame p50/p99, frames per second, and the ratio.\n";
    return 0;
  }
  const int n = static_cast<int>(args.GetInt("--images", 40));
  const int w = static_cast<int>(args.GetInt("--width", 1280)), h = static_cast<int>(args.GetInt("--height", 720));
  if (n < 1 || w < 128 || h < 96) throw std::invalid_argument("bench laser: need --images >= 1 and images >= 128x96");
  const std::filesystem::path weights =
      args.Has("--weights") ? std::filesystem::path(args.Get("--weights")) : ResolveDataDir(args.Get("--data")) / "models" / "spotnet.pt";
  std::mt19937_64 rng(12);
  std::vector<RgbImage> images;
  for (int i = 0; i < n; ++i) {
    RgbImage image = ProceduralBackground(w, h, &rng);
    CompositeSpot(image.rgb.data(), w, h, Eigen::Vector2d(37.0 + (i * 131) % (w - 80), 23.0 + (i * 71) % (h - 50)), 1.5,
                  2.0, SpotAppearance{});
    images.push_back(std::move(image));
  }
  NnSpotDetectorParams nn_params;
  nn_params.num_threads = 1;
  NnSpotDetector nn(weights, nn_params);
  HsvSpotDetector hsv;
  auto time = [&](SpotDetector& d) {
    for (int i = 0; i < std::min(n, 3); ++i) d.Detect(images[i].view());  // warm-up
    std::vector<double> ms;
    for (const RgbImage& image : images) {
      const auto t0 = std::chrono::steady_clock::now();
      d.Detect(image.view());
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    const double p50 = ms[ms.size() / 2], p99 = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
    return nlohmann::json{{"ms_p50", p50}, {"ms_p99", p99}, {"fps_p50", 1000.0 / p50}};
  };
  const nlohmann::json t_nn = time(nn), t_hsv = time(hsv);
  const nlohmann::json out = {{"image", std::to_string(w) + "x" + std::to_string(h)},
                              {"images", n},
                              {"threads", 1},
                              {"nn", t_nn},
                              {"hsv", t_hsv},
                              {"nn_over_hsv_time", t_nn["ms_p50"].get<double>() / t_hsv["ms_p50"].get<double>()},
                              {"target_fps", 30},
                              {"thesis", "YOLOv5-S needed a laptop GPU for 30 Hz"}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace marionette::cli
