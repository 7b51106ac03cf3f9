// The HSV baseline detector and image I/O.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "marionette/perception/hsv_spot_detector.h"
#include "marionette/perception/image_io.h"

namespace marionette {
namespace {

RgbImage Grey(int w, int h, std::uint8_t level) {
  RgbImage img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<std::size_t>(w) * h * 3, level);
  return img;
}

// A laser-like spot: saturated red disc with a clipped white centre.
void DrawSpot(RgbImage* img, double cu, double cv, double radius) {
  for (int v = 0; v < img->height; ++v)
    for (int u = 0; u < img->width; ++u) {
      const double r = std::hypot(u - cu, v - cv);
      std::uint8_t* p = &img->rgb[(static_cast<std::size_t>(v) * img->width + u) * 3];
      if (r < 0.4 * radius) p[0] = p[1] = p[2] = 255;
      else if (r < radius) p[0] = 255, p[1] = 40, p[2] = 30;
    }
}

TEST(HsvSpotDetector, FindsTheSpotAndIgnoresLargeRedObjects) {
  HsvSpotDetector detector;
  RgbImage img = Grey(320, 240, 90);
  EXPECT_FALSE(detector.Detect(img.view()).detected);
  // A red object: 60x60 px, too large to be a spot.
  for (int v = 20; v < 80; ++v)
    for (int u = 20; u < 80; ++u) {
      std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(v) * 320 + u) * 3];
      p[0] = 220, p[1] = 20, p[2] = 20;
    }
  EXPECT_FALSE(detector.Detect(img.view()).detected);
  DrawSpot(&img, 200.3, 150.6, 3.0);
  const SpotDetection d = detector.Detect(img.view());
  EXPECT_TRUE(d.detected);
  EXPECT_NEAR(d.u, 200.3, 1.0);
  EXPECT_NEAR(d.v, 150.6, 1.0);
  EXPECT_GE(d.confidence, detector.threshold());
  EXPECT_THROW(detector.Detect(RgbImageView{}), std::invalid_argument);
}

TEST(ImageIo, RoundTripsAndExplainsBadFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "marionette_image_io_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_TRUE(ListImages(dir).empty());
  RgbImage img = Grey(64, 48, 10);
  img.rgb[0] = 200;  // R of pixel (0, 0)
  WriteRgbImage(dir / "a.png", img);
  const RgbImage back = ReadRgbImage(dir / "a.png");
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.rgb, img.rgb);  // channel order kept (RGB, not BGR)

  std::ofstream(dir / "corrupt.jpg") << "this is not a jpeg";
  try {
    ReadRgbImage(dir / "corrupt.jpg");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt.jpg"), std::string::npos) << e.what();
  }
  cv::imwrite((dir / "grey.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(100)));
  try {
    ReadRgbImage(dir / "grey.png");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("grey-scale"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "notes.txt") << "ignored";
  const auto listed = ListImages(dir);
  ASSERT_EQ(listed.size(), 3u);  // a.png, corrupt.jpg, grey.png (sorted); not notes.txt
  EXPECT_EQ(listed[0].filename(), "a.png");
  EXPECT_THROW(ListImages(dir / "missing"), std::runtime_error);
}

}  // namespace
}  // namespace marionette
