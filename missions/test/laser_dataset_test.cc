// Laser-spot datasets (COCO labels, contract on images without a spot) and the evaluation's
// arithmetic, checked with a detector that answers from a script.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "marionette/core/laser/spot_appearance.h"
#include "marionette/missions/laser_dataset.h"
#include "marionette/missions/laser_evaluation.h"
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

  // Every labelled spot is visible in the image as written (after blur, noise, compression).
  for (const auto& ann : coco["annotations"]) {
    const nlohmann::json& image = coco["images"][ann["image_id"].get<std::size_t>()];
    const RgbImage rgb = ReadRgbImage(dir / image["file_name"].get<std::string>());
    const Eigen::Vector2d uv(ann["keypoints"][0].get<double>() - 0.5, ann["keypoints"][1].get<double>() - 0.5);
    EXPECT_GE(LocalSpotContrast(rgb.rgb.data(), rgb.width, rgb.height, uv, ann["bbox"][2].get<double>() / 5.0),
              kMinVisibleSpotContrast)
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
