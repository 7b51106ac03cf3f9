#include "marionette/missions/laser_dataset.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "marionette/laser_sim/laser_scene_generator.h"
#include "marionette/perception/image_augment.h"
#include "marionette/perception/image_io.h"

namespace marionette {
namespace {

constexpr int kSpotCategory = 1;

}  // namespace

LaserDatasetSummary GenerateLaserDataset(const LaserDatasetOptions& o, const std::function<void(int)>& progress) {
  if (o.out_dir.empty()) throw std::invalid_argument("laser dataset: --out DIR is required");
  if (o.count < 1) throw std::invalid_argument("laser dataset: --count must be >= 1");
  if (o.width < 64 || o.height < 64) throw std::invalid_argument("laser dataset: images must be at least 64x64");
  if (o.no_spot_fraction < 0.25 || o.no_spot_fraction > 0.9)
    throw std::invalid_argument("laser dataset: the fraction of images without a spot must be in [0.25, 0.9]");
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(o.out_dir / "images");
  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 1);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  LaserSceneParams scene;
  scene.width = o.width;
  scene.height = o.height;
  // The generator's own no-spot images plus the few where no visible spot could be placed.
  scene.no_spot_fraction = o.no_spot_fraction;
  LaserSceneGenerator generator(scene, o.seed);
  nlohmann::json images = nlohmann::json::array(), annotations = nlohmann::json::array();
  LaserDatasetSummary summary;
  const double scale = o.width / 1280.0;
  for (int i = 0; i < o.count; ++i) {
    RgbImage image;
    bool has_spot = false;
    double u = 0, v = 0, sigma = 1, distance = -1;
    std::string surface = "none", source;
    if (U(0, 1) < o.procedural_fraction) {
      source = "procedural";
      image = ProceduralBackground(o.width, o.height, &rng);
      if (U(0, 1) >= o.no_spot_fraction) {
        has_spot = true;
        u = U(2, o.width - 3);
        v = U(2, o.height - 3);
        sigma = std::max(0.6, U(0.6, 3.0) * scale);
        SpotAppearance appearance;
        appearance.halo_scale = U(1.8, 3.2);
        appearance.halo_fraction = U(0.1, 0.35);
        CompositeSpot(image.rgb.data(), image.width, image.height, Eigen::Vector2d(u, v), sigma,
                      std::exp(U(std::log(0.4), std::log(6.0))), appearance);
        surface = "procedural";
      }
    } else {
      source = "rendered";
      LaserSample s = generator.Next();
      image.width = s.frame.width();
      image.height = s.frame.height();
      image.rgb = std::move(s.frame.rgb);
      has_spot = s.has_spot;
      u = s.pixel.x();
      v = s.pixel.y();
      sigma = s.sigma_px;
      distance = s.distance_m;
      surface = s.surface;
    }
    // What a real camera adds.
    if (U(0, 1) < 0.3) MotionBlur(&image, U(2.0, 7.0) * std::max(0.5, scale), U(0, M_PI));
    AddSensorNoise(&image, U(0.5, 5.0), U(0.0, 0.5), &rng);
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.jpg", i);
    WriteRgbImage(o.out_dir / "images" / name, image, static_cast<int>(U(55, 96)));

    nlohmann::json entry = {{"id", i},
                            {"file_name", std::string("images/") + name},
                            {"width", image.width},
                            {"height", image.height},
                            {"has_spot", has_spot},
                            {"center_uv", has_spot ? nlohmann::json::array({u, v}) : nlohmann::json(nullptr)},
                            {"distance_m", distance > 0 ? nlohmann::json(distance) : nlohmann::json(nullptr)},
                            {"surface", surface},
                            {"source", source}};
    images.push_back(entry);
    if (has_spot) {
      const double r = std::max(2.0, 2.5 * sigma);
      annotations.push_back({{"id", static_cast<int>(annotations.size()) + 1},
                             {"image_id", i},
                             {"category_id", kSpotCategory},
                             {"bbox", {u + 0.5 - r, v + 0.5 - r, 2 * r, 2 * r}},
                             {"area", 4 * r * r},
                             {"iscrowd", 0},
                             {"keypoints", {u + 0.5, v + 0.5, 2}},
                             {"num_keypoints", 1}});
      ++summary.with_spot;
      ++summary.per_surface[surface];
    } else {
      ++summary.without_spot;
    }
    ++summary.images;
    if (progress) progress(i);
  }
  const nlohmann::json coco = {
      {"info", {{"description", "Marionette laser-spot dataset"}, {"seed", o.seed}, {"count", o.count}}},
      {"images", images},
      {"annotations", annotations},
      {"categories",
       {{{"id", kSpotCategory}, {"name", "laser_spot"}, {"supercategory", "laser"}, {"keypoints", {"center"}},
         {"skeleton", nlohmann::json::array()}}}}};
  std::ofstream out(o.out_dir / "annotations.json");
  if (!out) throw std::runtime_error((o.out_dir / "annotations.json").string() + ": cannot write");
  out << coco.dump(1) << "\n";
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace marionette
