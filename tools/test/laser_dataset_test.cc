// Laser-spot datasets (COCO labels, contract on images without a spot) and the evaluation's
// arithmetic, checked with a detector that answers from a script.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "marionette/core/laser/spot_appearance.h"
#include "marionette/tools/laser_dataset.h"
#include "marionette/tools/laser_evaluation.h"
#include "marionette/perception/image_io.h"

namespace marionette {
namespace {

namespace fs = std::filesystem;

// Answers from the labels: right on every spot image, and a false alarm on the first image
// without a spot.
class ScriptedDetector final : public SpotDetector {
 public:
  explicit ScriptedDetector(std::vector<LaserLabel> labels) : labels_(std::move(labels)) {}
  std::string name() const override { return "scripted"; }
  double threshold() const override { return 0.5; }
  SpotDetection Detect(const RgbImageView&) override {
    const LaserLabel& l = labels_.at(next_++);
    SpotDetection d;
    if (l.has_spot) {
      d.detected = true;
      d.u = l.u + 1.0;  // 1 px off
      d.v = l.v;
    } else if (!false_alarm_done_) {
      false_alarm_done_ = true;
      d.detected = true;
    }
    d.confidence = d.detected ? 0.9 : 0.1;
    return d;
  }

 private:
  std::vector<LaserLabel> labels_;
  std::size_t next_ = 0;
  bool false_alarm_done_ = false;
};

TEST(LaserDataset, WritesCocoLabelsAndReadsThemBack) {
  const fs::path dir = fs::temp_directory_path() / "marionette_laser_dataset_test";
  fs::remove_all(dir);
  LaserDatasetOptions o;
  o.out_dir = dir;
  o.count = 16;
  o.seed = 3;
  o.width = 320;
  o.height = 180;
  o.no_spot_fraction = 0.3;
  const LaserDatasetSummary s = GenerateLaserDataset(o);
  EXPECT_EQ(s.images, 16);
  EXPECT_EQ(s.with_spot + s.without_spot, 16);
  EXPECT_GE(s.without_spot, 2);
  EXPECT_GE(s.with_spot, 4);

  std::ifstream in(dir / "annotations.json");
  const nlohmann::json coco = nlohmann::json::parse(in);
  ASSERT_EQ(coco["images"].size(), 16u);
  EXPECT_EQ(coco["annotations"].size(), static_cast<std::size_t>(s.with_spot));
  EXPECT_EQ(coco["categories"][0]["name"], "laser_spot");
  const auto& a = coco["annotations"][0];
  // COCO keypoint = pixel-centre u + 0.5, inside the bbox.
  EXPECT_GE(a["keypoints"][0].get<double>(), a["bbox"][0].get<double>());
  EXPECT_LE(a["keypoints"][0].get<double>(), a["bbox"][0].get<double>() + a["bbox"][2].get<double>());

  // Every labelled spot stands out in the image as written (after blur, noise, compression)
  // from the ring around it. (The generator's own measure, the light the spot adds, needs the
  // image without it; a large halo can lift the ring too, hence half the threshold here.)
  for (const auto& ann : coco["annotations"]) {
    const nlohmann::json& image = coco["images"][ann["image_id"].get<std::size_t>()];
    const RgbImage rgb = ReadRgbImage(dir / image["file_name"].get<std::string>());
    const Eigen::Vector2d uv(ann["keypoints"][0].get<double>() - 0.5, ann["keypoints"][1].get<double>() - 0.5);
    EXPECT_GE(LocalSpotContrast(rgb.rgb.data(), rgb.width, rgb.height, uv, ann["bbox"][2].get<double>() / 5.0),
              kMinVisibleSpotContrast / 2)
        << image["file_name"];
  }

  const std::vector<LaserLabel> labels = ReadLaserDataset(dir);
  ASSERT_EQ(labels.size(), 16u);
  for (const LaserLabel& l : labels) {
    EXPECT_TRUE(fs::exists(dir / l.file)) << l.file;
    EXPECT_EQ(l.width, 320);
  }
  // The same seed gives the same dataset.
  const fs::path again = fs::temp_directory_path() / "marionette_laser_dataset_test_again";
  fs::remove_all(again);
  o.out_dir = again;
  GenerateLaserDataset(o);
  std::ifstream a1(dir / "annotations.json"), a2(again / "annotations.json");
  nlohmann::json j1 = nlohmann::json::parse(a1), j2 = nlohmann::json::parse(a2);
  EXPECT_EQ(j1["images"], j2["images"]);

  // Evaluation arithmetic.
  ScriptedDetector scripted(labels);
  const nlohmann::json e = EvaluateSpotDetectors(dir, {&scripted});
  const auto& r = e["detectors"]["scripted"];
  EXPECT_EQ(r["true_positives"].get<int>(), s.with_spot);
  EXPECT_EQ(r["false_positives"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(r["recall"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["precision"].get<double>(), static_cast<double>(s.with_spot) / (s.with_spot + 1));
  EXPECT_DOUBLE_EQ(r["false_positive_rate_no_spot"].get<double>(), 1.0 / s.without_spot);
  EXPECT_NEAR(r["median_error_px"].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(r["by_surface"].contains("no_spot"));
  // By source: every image counted once, under how it was made.
  int by_source_images = 0;
  for (const auto& [source, t] : r["by_source"].items()) {
    EXPECT_TRUE(source == "rendered" || source == "procedural" || source == "photo") << source;
    by_source_images += t["images_with_spot"].get<int>() + t["images_without_spot"].get<int>();
  }
  EXPECT_EQ(by_source_images, s.with_spot + s.without_spot);
}

// A dataset of `count` width x height images, all on crops of the photographs in `photos`.
LaserDatasetOptions PhotosOnly(const fs::path& out, const fs::path& photos, int count, std::uint64_t seed, int width, int height) {
  LaserDatasetOptions o;
  o.out_dir = out;
  o.count = count;
  o.seed = seed;
  o.width = width;
  o.height = height;
  o.backgrounds = photos;
  o.photo_fraction = 1.0;
  o.procedural_fraction = 0.0;
  return o;
}

// Photographs as backgrounds: every image from them is a crop of one of them, named in its label
// (its pixels are the photo's colours, here a blue-green texture), unusable files are skipped
// and named.
TEST(LaserDataset, UsesPhotographsAsBackgroundsAndSkipsUnusableOnes) {
  const fs::path photos = fs::temp_directory_path() / "marionette_laser_dataset_photos";
  const fs::path dir = fs::temp_directory_path() / "marionette_laser_dataset_photo_test";
  fs::remove_all(photos);
  fs::remove_all(dir);
  fs::create_directories(photos);
  RgbImage photo;
  photo.width = 400;
  photo.height = 300;
  photo.rgb.resize(400 * 300 * 3);
  for (int v = 0; v < 300; ++v)
    for (int u = 0; u < 400; ++u) {
      std::uint8_t* p = &photo.rgb[(v * 400 + u) * 3];
      p[0] = 20;
      p[1] = static_cast<std::uint8_t>(60 + (u * 7 + v * 3) % 90);
      p[2] = static_cast<std::uint8_t>(90 + (u * 5 + v * 11) % 100);
    }
  WriteRgbImage(photos / "room.png", photo);
  std::ofstream(photos / "broken.jpg") << "not a jpeg";
  LaserDatasetOptions o = PhotosOnly(dir, photos, 12, 5, 320, 180);
  const LaserDatasetSummary s = GenerateLaserDataset(o);
  EXPECT_EQ(s.photos, 1);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_NE(s.skipped[0].find("broken.jpg"), std::string::npos) << s.skipped[0];
  EXPECT_GE(s.with_spot, 3);
  for (const LaserLabel& l : ReadLaserDataset(dir)) {
    EXPECT_EQ(l.source, "photo");
    EXPECT_EQ(l.background, "room.png");
    const RgbImage image = ReadRgbImage(dir / l.file);
    // Away from the spot, the photo's colours (exposure and white balance vary): red stays low.
    long red = 0, pixels = 0;
    for (int v = 0; v < image.height; ++v)
      for (int u = 0; u < image.width; ++u) {
        if (l.has_spot && std::hypot(u - l.u, v - l.v) < 40) continue;
        red += image.rgb[(v * image.width + u) * 3];
        ++pixels;
      }
    EXPECT_LT(static_cast<double>(red) / pixels, 45.0) << l.file;
  }
  // Evaluation by photograph: all 12 images under the one photo's name, spot or not.
  ScriptedDetector scripted(ReadLaserDataset(dir));
  const nlohmann::json evaluation = EvaluateSpotDetectors(dir, {&scripted});
  const auto& per_photo = evaluation["detectors"]["scripted"]["by_background"];
  ASSERT_TRUE(per_photo.contains("room.png")) << per_photo.dump();
  EXPECT_EQ(per_photo.size(), 1u);
  EXPECT_EQ(per_photo["room.png"]["images_with_spot"].get<int>() + per_photo["room.png"]["images_without_spot"].get<int>(), 12)
      << per_photo.dump();
  // A directory without a usable photograph is an error naming it.
  fs::remove(photos / "room.png");
  try {
    GenerateLaserDataset(o);
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(photos.string()), std::string::npos) << e.what();
  }
  o.backgrounds = photos;
  o.photo_fraction = 0.8;
  o.procedural_fraction = 0.5;  // more than all images
  EXPECT_THROW(GenerateLaserDataset(o), std::invalid_argument);
}

// Object pictures pasted into the photo images: each label says how many; about 40 % of the spots
// lie on one (surface "object", the disc's red under them); a picture without transparency is
// skipped and named; a directory without any usable one is an error naming it.
TEST(LaserDataset, PastesObjectPicturesAndAimsSomeSpotsAtThem) {
  const fs::path photos = fs::temp_directory_path() / "marionette_laser_dataset_obj_photos";
  const fs::path objects = fs::temp_directory_path() / "marionette_laser_dataset_objects";
  const fs::path dir = fs::temp_directory_path() / "marionette_laser_dataset_obj_test";
  for (const fs::path& p : {photos, objects, dir}) fs::remove_all(p);
  fs::create_directories(photos);
  fs::create_directories(objects);
  RgbImage photo;
  photo.width = 400;
  photo.height = 300;
  photo.rgb.assign(400 * 300 * 3, 0);
  for (std::size_t i = 0; i < photo.rgb.size(); i += 3) photo.rgb[i] = 20, photo.rgb[i + 1] = 110, photo.rgb[i + 2] = 140;
  WriteRgbImage(photos / "room.png", photo);
  RgbaImage disc;  // a dark red disc, 300 px, on transparency
  disc.width = disc.height = 300;
  disc.rgba.assign(300 * 300 * 4, 0);
  for (int v = 0; v < 300; ++v)
    for (int u = 0; u < 300; ++u)
      if (std::hypot(u - 150, v - 150) < 148) {
        std::uint8_t* p = &disc.rgba[(v * 300 + u) * 4];
        p[0] = 120, p[1] = 10, p[2] = 10, p[3] = 255;
      }
  WriteRgbaImage(objects / "disc.png", disc);
  WriteRgbImage(objects / "opaque.png", photo);
  LaserDatasetOptions o = PhotosOnly(dir, photos, 40, 9, 640, 360);
  o.objects = objects;
  const LaserDatasetSummary s = GenerateLaserDataset(o);
  EXPECT_EQ(s.objects, 1);
  ASSERT_EQ(s.skipped_objects.size(), 1u);
  EXPECT_NE(s.skipped_objects[0].find("opaque.png"), std::string::npos) << s.skipped_objects[0];
  nlohmann::json coco;
  std::ifstream(dir / "annotations.json") >> coco;
  int with_objects = 0;
  for (const auto& e : coco["images"]) {
    ASSERT_TRUE(e.contains("objects")) << e.dump();
    with_objects += e["objects"].get<int>() > 0;
  }
  EXPECT_GT(with_objects, 20);
  int on_object = 0;
  for (const LaserLabel& l : ReadLaserDataset(dir)) {
    if (l.surface != "object") continue;
    ++on_object;
    // Around the spot (a bright one can wash out a few px), the disc: dark red, little blue,
    // where the photo has much (light a spot adds cannot take blue away).
    const RgbImage image = ReadRgbImage(dir / l.file);
    int disc_beside = 0;
    for (int r = 3; r <= 40; r += 2)
      for (int k = 0; k < 8; ++k) {
        const int u = static_cast<int>(std::lround(l.u + r * std::cos(k * M_PI / 4)));
        const int v = static_cast<int>(std::lround(l.v + r * std::sin(k * M_PI / 4)));
        if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
        const std::uint8_t* p = &image.rgb[(v * image.width + u) * 3];
        disc_beside += p[2] < 45 && p[0] > 50;
      }
    EXPECT_GE(disc_beside, 1) << l.file;
  }
  EXPECT_GE(on_object, 3);
  EXPECT_LT(on_object, s.with_spot);
  // Without usable pictures: an error naming the directory.
  fs::remove(objects / "disc.png");
  try {
    GenerateLaserDataset(o);
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(objects.string()), std::string::npos) << e.what();
  }
  o.objects = objects / "missing";
  EXPECT_THROW(GenerateLaserDataset(o), std::runtime_error);
}

// The share of a dataset's spots whose centre is clipped in red (the brightest channel of its
// 3x3 pixels at full scale), read from the written images.
double ClippedSpotShare(const fs::path& dir) {
  int spots = 0, clipped = 0;
  for (const LaserLabel& l : ReadLaserDataset(dir)) {
    if (!l.has_spot) continue;
    ++spots;
    const RgbImage image = ReadRgbImage(dir / l.file);
    int red = 0;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        const int u = std::clamp(static_cast<int>(std::lround(l.u)) + du, 0, image.width - 1);
        const int v = std::clamp(static_cast<int>(std::lround(l.v)) + dv, 0, image.height - 1);
        red = std::max(red, static_cast<int>(image.rgb[(static_cast<std::size_t>(v) * image.width + u) * 3]));
      }
    clipped += red >= 250;
  }
  return spots ? static_cast<double>(clipped) / spots : 0.0;
}

TEST(LaserDataset, SpotBrightnessScalesEverySpotsLight) {
  const fs::path root = fs::temp_directory_path() / "marionette_laser_dataset_brightness";
  fs::remove_all(root);
  LaserDatasetOptions o;
  o.count = 24;
  o.seed = 12;
  o.width = 320;
  o.height = 180;
  o.procedural_fraction = 0.5;  // both kinds: rendered scenes and 2D backgrounds
  o.out_dir = root / "dim";
  o.spot_brightness = 0.3;
  GenerateLaserDataset(o);
  o.out_dir = root / "bright";
  o.spot_brightness = 20;
  const LaserDatasetSummary bright = GenerateLaserDataset(o);
  EXPECT_GT(bright.with_spot, 8);
  const double dim_share = ClippedSpotShare(root / "dim"), bright_share = ClippedSpotShare(root / "bright");
  EXPECT_GT(bright_share, 0.8);
  EXPECT_GT(bright_share, dim_share + 0.3) << "dim " << dim_share << ", bright " << bright_share;
  for (const double bad : {0.0, 0.05, 101.0, std::nan("")}) {
    o.spot_brightness = bad;
    EXPECT_THROW(GenerateLaserDataset(o), std::invalid_argument) << bad;
  }
  fs::remove_all(root);
}

TEST(LaserDataset, RejectsBadOptionsAndMissingLabels) {
  LaserDatasetOptions o;
  o.out_dir = fs::temp_directory_path() / "marionette_laser_dataset_bad";
  o.count = 0;
  EXPECT_THROW(GenerateLaserDataset(o), std::invalid_argument);
  o.count = 5;
  o.no_spot_fraction = 0.1;  // the contract: at least 25 % without a spot
  EXPECT_THROW(GenerateLaserDataset(o), std::invalid_argument);
  EXPECT_THROW(ReadLaserDataset(fs::temp_directory_path() / "marionette_no_such_dataset"), std::runtime_error);
}

}  // namespace
}  // namespace marionette
