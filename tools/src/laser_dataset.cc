#include "marionette/tools/laser_dataset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "marionette/core/laser/spot_appearance.h"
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
  if (!(o.procedural_fraction >= 0 && o.procedural_fraction <= 1))
    throw std::invalid_argument("laser dataset: the fraction of procedural images must be in [0, 1]");
  if (!(o.photo_fraction >= 0 && o.photo_fraction <= 1) || (!o.backgrounds.empty() && o.photo_fraction + o.procedural_fraction > 1))
    throw std::invalid_argument("laser dataset: the fraction of photo images must be in [0, 1], and with the procedural ones at most 1");
  if (o.no_spot_fraction < 0.25 || o.no_spot_fraction > 0.9)
    throw std::invalid_argument("laser dataset: the fraction of images without a spot must be in [0.25, 0.9]");
  if (!(o.spot_brightness >= 0.1 && o.spot_brightness <= 100))
    throw std::invalid_argument("laser dataset: the spot brightness must be in [0.1, 100] (1: the default pointer and room)");
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(o.out_dir / "images");
  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 1);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  LaserSceneParams scene;
  scene.width = o.width;
  scene.height = o.height;
  // The generator's own no-spot images plus the few where no visible spot could be placed.
  scene.no_spot_fraction = o.no_spot_fraction;
  scene.spot_brightness = o.spot_brightness;
  LaserSceneGenerator generator(scene, o.seed);
  LaserDatasetSummary summary;
  // Photographs: read once; those that cannot be used (not colour, corrupt) are skipped and
  // named in the summary.
  std::vector<RgbImage> photos;
  std::vector<std::string> photo_names;  // file names, for the labels
  if (!o.backgrounds.empty()) {
    for (const auto& file : ListImages(o.backgrounds)) {
      try {
        // Crops are a third to all of the photograph: twice the output size keeps every detail.
        photos.push_back(ShrinkToFit(ReadRgbImage(file), 2 * o.width, 2 * o.height));
        photo_names.push_back(file.filename().string());
      } catch (const std::exception& e) {
        summary.skipped.push_back(e.what());
      }
    }
    if (photos.empty())
      throw std::invalid_argument("laser dataset: --backgrounds " + o.backgrounds.string() + ": no usable colour photograph");
  }
  summary.photos = static_cast<int>(photos.size());
  // Object pictures: read once, kept at most 600 px on their longer side (they are pasted at
  // most 480 px large).
  std::vector<RgbaImage> objects;
  if (!o.objects.empty()) {
    for (const auto& file : ListImages(o.objects)) {
      try {
        objects.push_back(ShrinkToFit(ReadRgbaImage(file), 600, 600));
      } catch (const std::exception& e) {
        summary.skipped_objects.push_back(e.what());
      }
    }
    if (objects.empty())
      throw std::invalid_argument("laser dataset: --objects " + o.objects.string() +
                                  ": no usable object picture (expected PNGs with transparency)" +
                                  (summary.skipped_objects.empty() ? std::string() : "; " + summary.skipped_objects.front()));
  }
  summary.objects = static_cast<int>(objects.size());
  const double photo_share = photos.empty() ? 0.0 : o.photo_fraction;
  nlohmann::json images = nlohmann::json::array(), annotations = nlohmann::json::array();
  const double scale = o.width / 1280.0;
  for (int i = 0; i < o.count; ++i) {
    RgbImage image, background;  // the image, and (with a spot) the same without it
    bool has_spot = false;
    double u = 0, v = 0, sigma = 1, distance = -1;
    std::string surface = "none", source, photo_name;
    int pasted = -1;  // objects pasted into this image (-1: none were offered)
    const double pick = U(0, 1);
    const bool photo = pick < photo_share;
    if (photo || pick < photo_share + o.procedural_fraction) {
      source = photo ? "photo" : "procedural";
      if (photo) {
        const std::size_t which = rng() % photos.size();
        image = PhotoBackground(photos[which], o.width, o.height, &rng);
        photo_name = photo_names[which];
      } else {
        image = ProceduralBackground(o.width, o.height, &rng);
      }
      std::vector<std::pair<int, int>> on_objects;  // a fully covered pixel of each pasted object
      if (!objects.empty()) {
        pasted = 0;
        for (int k = static_cast<int>(rng() % 5); k > 0; --k) {
          const RgbaImage& object = objects[rng() % objects.size()];
          ObjectPlacement placement;
          placement.u = U(0, o.width);
          placement.v = U(0, o.height);
          const double native = 1.5 * std::max(object.width, object.height);
          placement.size_px = std::min(native, std::exp(U(std::log(24.0), std::log(480.0))) * scale);
          placement.mirror = rng() % 2;
          placement.quarter_turns = static_cast<int>(rng() % 4);
          placement.gain = U(0.6, 1.2);
          std::pair<int, int> opaque;
          if (!PasteObject(&image, object, placement, &opaque, rng())) continue;
          ++pasted;
          if (opaque.first >= 0) on_objects.push_back(opaque);
        }
      }
      background = image;
      if (U(0, 1) >= o.no_spot_fraction) {
        // A spot somewhere, drawn on a copy: too faint to see (kMinVisibleSpotContrast) means the
        // person tries again, up to a few times, else the image has no spot. With objects in the
        // image, the first try is on one of them 40 % of the time.
        const bool aim_at_object = !on_objects.empty() && U(0, 1) < 0.4;
        for (int attempt = 0; attempt < 4 && !has_spot; ++attempt) {
          RgbImage drawn = background;
          double su = U(2, o.width - 3), sv = U(2, o.height - 3);
          const bool on_object = aim_at_object && attempt == 0;
          if (on_object) {
            const auto [ou, ov] = on_objects[rng() % on_objects.size()];
            su = std::clamp(ou + U(-0.5, 0.5), 2.0, o.width - 3.0);
            sv = std::clamp(ov + U(-0.5, 0.5), 2.0, o.height - 3.0);
          }
          const double ssigma = std::max(0.6, std::exp(U(std::log(0.6), std::log(7.0))) * scale);
          const SpotAppearance appearance = RandomSpotAppearance(rng);
          const int contrast = CompositeSpot(drawn.rgb.data(), drawn.width, drawn.height, Eigen::Vector2d(su, sv), ssigma,
                                             o.spot_brightness * std::exp(U(std::log(0.4), std::log(6.0))), appearance);
          if (contrast < kMinVisibleSpotContrast) continue;
          image = std::move(drawn);
          has_spot = true;
          u = su, v = sv, sigma = ssigma;
          surface = on_object ? "object" : source;
        }
      }
    } else {
      source = "rendered";
      LaserSample s = generator.Next();
      image.width = background.width = s.frame.width();
      image.height = background.height = s.frame.height();
      image.rgb = std::move(s.frame.rgb);
      background.rgb = std::move(s.rgb_without_spot);  // empty without a spot: then not needed
      has_spot = s.has_spot;
      u = s.pixel.x();
      v = s.pixel.y();
      sigma = s.sigma_px;
      distance = s.distance_m;
      surface = s.surface;
    }
    // What a real camera adds: motion blur (30 %), sensor noise, compression (JPEG mostly, a
    // fifth lossless PNG, as raw frames). A spot must stay visible in the image as written: the
    // light it adds (SpotLightAdded: the decoded image against the same without the spot, both
    // through the same effects). Where this draw of the camera effects hides it, a milder one is
    // drawn (no blur, less noise, finer compression; the last is clean PNG), and where even that
    // does not show it, the image is written without the spot and labelled so.
    const RgbImage clean = std::move(image);
    char name[32];
    bool png = false;
    int quality = 90;
    for (int attempt = 0;; ++attempt) {
      const double severity = attempt == 0 ? 1.0 : attempt == 1 ? 0.5 : attempt == 2 ? 0.2 : 0.0;
      const bool blur = U(0, 1) < 0.3 * (attempt == 0);
      const double blur_px = U(2.0, 7.0) * std::max(0.5, scale), blur_angle = U(0, M_PI);
      const double noise = U(0.5, 5.0) * severity, noise_per_level = U(0.0, 0.5) * severity;
      const std::uint64_t noise_seed = rng();
      png = severity == 0 || U(0, 1) < 0.2;
      quality = std::min(97, static_cast<int>(U(55, 96) + (96 - 55) * (1 - severity)));
      auto camera = [&](const RgbImage& in) {
        RgbImage out = in;
        if (blur) MotionBlur(&out, blur_px, blur_angle);
        std::mt19937_64 draws(noise_seed);
        if (severity > 0) AddSensorNoise(&out, noise, noise_per_level, &draws);
        return out;
      };
      image = camera(clean);
      if (!has_spot) break;
      RgbImage decoded = image, decoded_without = camera(background);
      if (!png) JpegRoundTrip(&decoded, quality), JpegRoundTrip(&decoded_without, quality);
      if (SpotLightAdded(decoded.rgb.data(), decoded_without.rgb.data(), decoded.width, decoded.height, Eigen::Vector2d(u, v),
                         std::max(3.0, 3.0 * sigma)) >= kMinVisibleSpotContrast)
        break;
      if (severity == 0) {
        // Not even the clean image shows it (a red spot on a surface already at full scale):
        // the image has no visible spot, and is written without it.
        image = background;
        has_spot = false;
        surface = "none";
        break;
      }
    }
    std::snprintf(name, sizeof(name), png ? "%06d.png" : "%06d.jpg", i);
    WriteRgbImage(o.out_dir / "images" / name, image, quality);

    nlohmann::json entry = {{"id", i},
                            {"file_name", std::string("images/") + name},
                            {"width", image.width},
                            {"height", image.height},
                            {"has_spot", has_spot},
                            {"center_uv", has_spot ? nlohmann::json::array({u, v}) : nlohmann::json(nullptr)},
                            {"distance_m", distance > 0 ? nlohmann::json(distance) : nlohmann::json(nullptr)},
                            {"surface", surface},
                            {"source", source}};
    if (!photo_name.empty()) entry["background"] = photo_name;  // which photograph
    if (pasted >= 0) entry["objects"] = pasted;                 // object pictures pasted in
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
