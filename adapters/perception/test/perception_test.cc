// The HSV baseline detector and image I/O.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "marionette/perception/hsv_spot_detector.h"
#include "marionette/perception/image_augment.h"
#include "marionette/perception/image_io.h"
#include "marionette/perception/keyboard_sheet.h"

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

// A red disc on a transparent square: the object picture `laser dataset --objects` pastes.
RgbaImage RedDiscObject(int side) {
  RgbaImage o;
  o.width = o.height = side;
  o.rgba.assign(static_cast<std::size_t>(side) * side * 4, 0);
  for (int v = 0; v < side; ++v)
    for (int u = 0; u < side; ++u)
      if (std::hypot(u + 0.5 - side / 2.0, v + 0.5 - side / 2.0) < side / 2.0 - 1) {
        std::uint8_t* p = &o.rgba[(static_cast<std::size_t>(v) * side + u) * 4];
        p[0] = 220, p[1] = 20, p[2] = 10, p[3] = 255;
      }
  return o;
}

TEST(ImageIo, ReadsObjectPicturesWithTransparencyAndRejectsOthers) {
  const auto dir = std::filesystem::temp_directory_path() / "marionette_image_io_rgba_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const RgbaImage disc = RedDiscObject(20);
  WriteRgbaImage(dir / "disc.png", disc);
  const RgbaImage back = ReadRgbaImage(dir / "disc.png");
  EXPECT_EQ(back.width, 20);
  EXPECT_EQ(back.rgba, disc.rgba);  // RGBA order kept
  EXPECT_THROW(WriteRgbaImage(dir / "disc.jpg", disc), std::runtime_error);
  auto expect_error = [&](const std::filesystem::path& file, const std::string& what) {
    try {
      ReadRgbaImage(file);
      ADD_FAILURE() << "no error for " << file;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  WriteRgbImage(dir / "opaque.png", Grey(8, 8, 50));
  expect_error(dir / "opaque.png", "no alpha channel");
  cv::imwrite((dir / "grey.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(100)));
  expect_error(dir / "grey.png", "grey-scale");
  WriteRgbaImage(dir / "empty.png", RgbaImage{4, 4, std::vector<std::uint8_t>(64, 0)});
  expect_error(dir / "empty.png", "fully transparent");
}

// Pasted objects cover what is under their opaque pixels, leave the rest, and name a pixel they
// cover; scaled, turned and outside the image as asked.
TEST(ImageAugment, PastesObjectsWithTheirTransparency) {
  RgbImage img = Grey(100, 80, 100);
  const RgbaImage disc = RedDiscObject(20);
  ObjectPlacement at;
  at.u = 30, at.v = 40, at.size_px = 40;  // scaled 2x: radius ~18 px
  std::pair<int, int> covered;
  ASSERT_TRUE(PasteObject(&img, disc, at, &covered, 7));
  auto px = [&](int u, int v) { return &img.rgb[(static_cast<std::size_t>(v) * img.width + u) * 3]; };
  EXPECT_GT(px(30, 40)[0], 200);
  EXPECT_LT(px(30, 40)[1], 40);
  EXPECT_EQ(px(30, 40 + 19)[0], 100);  // just outside the scaled disc: transparent there
  EXPECT_EQ(px(1, 1)[0], 100);         // corner of the square: transparent
  EXPECT_EQ(px(80, 40)[0], 100);       // far away: untouched
  ASSERT_GE(covered.first, 0);
  EXPECT_LT(std::hypot(covered.first - 30, covered.second - 40), 19.0);
  EXPECT_GT(px(covered.first, covered.second)[0], 200);
  // The same seed picks the same pixel.
  RgbImage again = Grey(100, 80, 100);
  std::pair<int, int> covered_again;
  PasteObject(&again, disc, at, &covered_again, 7);
  EXPECT_EQ(covered, covered_again);
  // Exposure: gain 0.5 halves its colour.
  RgbImage dim = Grey(100, 80, 100);
  at.gain = 0.5;
  PasteObject(&dim, disc, at);
  EXPECT_NEAR(dim.rgb[(40 * 100 + 30) * 3], 110, 2);
  // A half-disc object (left half opaque) mirrored covers the right half instead.
  RgbaImage half = disc;
  for (int v = 0; v < 20; ++v)
    for (int u = 10; u < 20; ++u) half.rgba[(v * 20 + u) * 4 + 3] = 0;
  RgbImage mirrored = Grey(100, 80, 100);
  ObjectPlacement m;
  m.u = 50, m.v = 40, m.size_px = 20, m.mirror = true;
  PasteObject(&mirrored, half, m);
  EXPECT_EQ(mirrored.rgb[(40 * 100 + 45) * 3], 100);
  EXPECT_GT(mirrored.rgb[(40 * 100 + 55) * 3], 200);
  RgbImage turned = Grey(100, 80, 100);  // a quarter turn clockwise: the left half goes to the top
  m.mirror = false, m.quarter_turns = 1;
  PasteObject(&turned, half, m);
  EXPECT_GT(turned.rgb[(35 * 100 + 50) * 3], 200);
  EXPECT_EQ(turned.rgb[(45 * 100 + 50) * 3], 100);
  // Entirely outside: nothing pasted, nothing covered.
  RgbImage untouched = Grey(100, 80, 100);
  ObjectPlacement away;
  away.u = -200, away.v = 40, away.size_px = 30;
  EXPECT_FALSE(PasteObject(&untouched, disc, away, &covered));
  EXPECT_EQ(covered.first, -1);
  EXPECT_EQ(untouched.rgb, Grey(100, 80, 100).rgb);
}

// The printed keyboard is the layout the code reads: to scale, each button outlined in its
// colour, white between them.
TEST(KeyboardSheet, IsDrawnToScaleFromTheLayout) {
  const auto path = std::filesystem::temp_directory_path() / ("marionette_keyboard_sheet_" + std::to_string(::getpid()) + ".png");
  const double px_per_m = 2000.0;
  PaperKeyboardParams params;
  WriteKeyboardSheetPng(params, px_per_m, path);
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, static_cast<int>(std::lround(5 * 0.105 * px_per_m)));
  EXPECT_EQ(image.rows, static_cast<int>(std::lround(2 * 0.099 * px_per_m)));
  // "+x" (top left): its outline 4 mm in from the edge is blue (BGR), its corner region white.
  const int inset = static_cast<int>(std::lround(0.004 * px_per_m));
  const cv::Vec3b outline = image.at<cv::Vec3b>(image.rows / 4, inset);
  EXPECT_GT(outline[0], 150);
  EXPECT_LT(outline[2], 60);
  EXPECT_EQ(image.at<cv::Vec3b>(1, 1), cv::Vec3b(255, 255, 255));
  // "close" (bottom right) is red.
  const cv::Vec3b red = image.at<cv::Vec3b>(3 * image.rows / 4, image.cols - 1 - inset);
  EXPECT_GT(red[2], 150);
  EXPECT_LT(red[0], 60);
  // The rows the right way up: "+z" (top row) has the plus sign's vertical stroke, "-z" (bottom
  // row) none: ink in the column through the sign's centre above and below its bar.
  auto ink_in_column = [&](int row_centre, int col_centre) {
    int ink = 0;
    for (int dy = -60; dy <= 60; ++dy) {
      const cv::Vec3b p = image.at<cv::Vec3b>(row_centre + dy, col_centre);
      ink += p[0] < 200 || p[2] < 200;
    }
    return ink;
  };
  auto sign_column = [&](const KeyboardButton& k) {  // the sign is the label's first glyph
    return static_cast<int>(std::lround((k.centre_K.x() + 2.5 * 0.105) * px_per_m)) - 42;
  };
  const KeyboardButton& plus_z = params.buttons[2];
  const KeyboardButton& minus_z = params.buttons[7];
  ASSERT_EQ(plus_z.name, "+z");
  ASSERT_EQ(minus_z.name, "-z");
  int best_plus = 0, best_minus = 0;
  for (int dx = -30; dx <= 30; ++dx) {
    best_plus = std::max(best_plus, ink_in_column(image.rows / 4, sign_column(plus_z) + dx));
    best_minus = std::max(best_minus, ink_in_column(3 * image.rows / 4, sign_column(minus_z) + dx));
  }
  EXPECT_GT(best_plus, 2 * best_minus + 20) << best_plus << " vs " << best_minus;
  EXPECT_THROW(WriteKeyboardSheetPng(params, 10.0, path), std::invalid_argument);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace marionette
