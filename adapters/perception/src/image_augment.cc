#include "marionette/perception/image_augment.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

cv::Mat Wrap(RgbImage* image) { return cv::Mat(image->height, image->width, CV_8UC3, image->rgb.data()); }
// A read-only view of `image` (not to be written through).
cv::Mat WrapConst(const RgbImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
}
// A copy of a continuous CV_8UC3 matrix.
RgbImage FromMat(const cv::Mat& m) {
  RgbImage out;
  out.width = m.cols;
  out.height = m.rows;
  out.rgb.assign(m.data, m.data + m.total() * 3);
  return out;
}

// The scale at which a width x height image just fits within max_width x max_height.
double FitFactor(int width, int height, int max_width, int max_height) {
  return std::min(static_cast<double>(max_width) / std::max(1, width), static_cast<double>(max_height) / std::max(1, height));
}

}  // namespace

void MotionBlur(RgbImage* image, double length, double angle) {
  if (!image || image->rgb.empty() || !(length > 1.0)) return;
  const int size = static_cast<int>(std::ceil(length)) | 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const cv::Point2f c(0.5f * (size - 1), 0.5f * (size - 1));
  const cv::Point2f d(static_cast<float>(0.5 * length * std::cos(angle)), static_cast<float>(0.5 * length * std::sin(angle)));
  cv::line(kernel, c - d, c + d, cv::Scalar(1.0), 1, cv::LINE_AA);
  const double sum = cv::sum(kernel)[0];
  if (sum <= 0) return;
  kernel /= sum;
  cv::Mat m = Wrap(image);
  cv::Mat out;
  cv::filter2D(m, out, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  out.copyTo(m);
}

void AddSensorNoise(RgbImage* image, double read_sigma, double shot_scale, std::mt19937_64* rng) {
  if (!image || !rng) return;
  std::normal_distribution<double> n(0.0, 1.0);
  for (std::uint8_t& c : image->rgb) {
    const double sigma = std::sqrt(read_sigma * read_sigma + shot_scale * shot_scale * c);
    c = static_cast<std::uint8_t>(std::clamp(c + sigma * n(*rng), 0.0, 255.0));
  }
}

void JpegRoundTrip(RgbImage* image, int quality) {
  if (!image || image->rgb.empty()) return;
  std::vector<std::uint8_t> bytes;
  cv::Mat m = Wrap(image);
  cv::imencode(".jpg", m, bytes, {cv::IMWRITE_JPEG_QUALITY, std::clamp(quality, 1, 100)});
  const cv::Mat back = cv::imdecode(bytes, cv::IMREAD_COLOR);  // channel order is kept as given
  if (back.size() == m.size()) back.copyTo(m);
}

RgbImage ProceduralBackground(int width, int height, std::mt19937_64* rng) {
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); };
  auto I = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*rng); };
  auto colour = [&](double lo, double hi) { return cv::Scalar(U(lo, hi), U(lo, hi), U(lo, hi)); };
  cv::Mat img(height, width, CV_8UC3);
  // A smooth base: a linear gradient between two colours.
  const cv::Scalar a = colour(20, 235), b = colour(20, 235);
  const double gx = U(-1, 1), gy = U(-1, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double t = std::clamp(0.5 + 0.5 * (gx * (u / double(width) - 0.5) + gy * (v / double(height) - 0.5)) * 2, 0.0, 1.0);
      cv::Vec3b& p = img.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k) p[k] = cv::saturate_cast<std::uint8_t>(a[k] * (1 - t) + b[k] * t);
    }
  // Large blurred noise (texture, shading).
  cv::Mat noise(std::max(2, height / I(8, 64)), std::max(2, width / I(8, 64)), CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::resize(noise, noise, img.size(), 0, 0, cv::INTER_CUBIC);
  cv::addWeighted(img, 1.0 - U(0.0, 0.5), noise, U(0.0, 0.4), 0, img);
  // Shapes: rectangles, circles, lines; some red, some bright.
  const int shapes = I(5, 40);
  for (int i = 0; i < shapes; ++i) {
    cv::Scalar c = colour(0, 255);
    if (U(0, 1) < 0.2) c = cv::Scalar(U(150, 255), U(0, 60), U(0, 60));  // red things (RGB order)
    const cv::Point p(I(0, width), I(0, height));
    const int s = I(3, std::max(4, width / 4));
    switch (I(0, 2)) {
      case 0: cv::rectangle(img, p, p + cv::Point(I(-s, s), I(-s, s)), c, U(0, 1) < 0.7 ? cv::FILLED : I(1, 6)); break;
      case 1: cv::circle(img, p, I(2, s / 2 + 2), c, U(0, 1) < 0.7 ? cv::FILLED : I(1, 6), cv::LINE_AA); break;
      default: cv::line(img, p, p + cv::Point(I(-s, s), I(-s, s)), c, I(1, 8), cv::LINE_AA); break;
    }
  }
  // Small bright distractors: LEDs (red, green, white) and specular glints.
  const int dots = I(0, 6);
  for (int i = 0; i < dots; ++i) {
    const double r = U(0.8, 4.0);
    const cv::Scalar c = U(0, 1) < 0.5 ? cv::Scalar(255, U(0, 90), U(0, 60)) : cv::Scalar(U(200, 255), U(200, 255), U(200, 255));
    cv::circle(img, cv::Point(I(0, width), I(0, height)), static_cast<int>(std::ceil(r)), c, cv::FILLED, cv::LINE_AA);
  }
  const int blur = I(0, 3) * 2 + 1;
  if (blur > 1) cv::GaussianBlur(img, img, cv::Size(blur, blur), 0);
  return FromMat(img);
}

RgbImage ResizeImage(const RgbImageView& image, int width, int height) {
  if (!image.rgb || image.width < 1 || image.height < 1 || width < 1 || height < 1)
    throw std::invalid_argument("ResizeImage: empty image or size");
  const cv::Mat in(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb));
  const bool shrinks = static_cast<long>(width) * height < static_cast<long>(image.width) * image.height;
  cv::Mat out;
  cv::resize(in, out, cv::Size(width, height), 0, 0, shrinks ? cv::INTER_AREA : cv::INTER_LINEAR);
  return FromMat(out);
}

RgbImage ShrinkToFit(const RgbImage& image, int max_width, int max_height) {
  const double f = FitFactor(image.width, image.height, max_width, max_height);
  if (f >= 1.0 || image.rgb.empty()) return image;
  return ResizeImage(image.view(), std::max(1, static_cast<int>(image.width * f)), std::max(1, static_cast<int>(image.height * f)));
}

RgbaImage ShrinkToFit(const RgbaImage& image, int max_width, int max_height) {
  const double f = FitFactor(image.width, image.height, max_width, max_height);
  if (f >= 1.0 || image.rgba.empty()) return image;
  const cv::Mat in(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat out;
  cv::resize(in, out, cv::Size(std::max(1, static_cast<int>(image.width * f)), std::max(1, static_cast<int>(image.height * f))), 0, 0,
             cv::INTER_AREA);
  RgbaImage r;
  r.width = out.cols;
  r.height = out.rows;
  r.rgba.assign(out.data, out.data + out.total() * 4);
  return r;
}

RgbImage PhotoBackground(const RgbImage& photo, int width, int height, std::mt19937_64* rng) {
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); };
  if (photo.width < 1 || photo.height < 1 || width < 1 || height < 1) {
    RgbImage empty;
    empty.width = width;
    empty.height = height;
    return empty;
  }
  const cv::Mat in = WrapConst(photo);
  // The largest crop of the output's aspect ratio, then a random fraction of it.
  const double aspect = static_cast<double>(width) / height;
  double cw = photo.width, ch = photo.width / aspect;
  if (ch > photo.height) ch = photo.height, cw = photo.height * aspect;
  const double f = std::sqrt(U(1.0 / 9.0, 1.0));
  cw = std::max(1.0, cw * f), ch = std::max(1.0, ch * f);
  const cv::Rect crop(static_cast<int>(U(0, photo.width - cw)), static_cast<int>(U(0, photo.height - ch)),
                      std::max(1, static_cast<int>(cw)), std::max(1, static_cast<int>(ch)));
  cv::Mat img;
  cv::resize(in(crop & cv::Rect(0, 0, photo.width, photo.height)), img, cv::Size(width, height), 0, 0,
             cw > width ? cv::INTER_AREA : cv::INTER_LINEAR);
  if (U(0, 1) < 0.5) cv::flip(img, img, 1);
  const double gain = U(0.6, 1.3);
  const cv::Scalar balance(gain * U(0.9, 1.1), gain * U(0.9, 1.1), gain * U(0.9, 1.1));
  cv::multiply(img, balance, img);
  return FromMat(img);
}

bool PasteObject(RgbImage* image, const RgbaImage& object, const ObjectPlacement& p, std::pair<int, int>* opaque_pixel,
                 std::uint64_t pick_seed) {
  if (opaque_pixel) *opaque_pixel = {-1, -1};
  if (!image || image->rgb.empty() || object.width < 1 || object.height < 1 || !(p.size_px >= 1) || !std::isfinite(p.u) ||
      !std::isfinite(p.v))
    return false;
  cv::Mat m = cv::Mat(object.height, object.width, CV_8UC4, const_cast<std::uint8_t*>(object.rgba.data())).clone();
  if (p.mirror) cv::flip(m, m, 1);
  for (int t = 0; t < ((p.quarter_turns % 4) + 4) % 4; ++t) cv::rotate(m, m, cv::ROTATE_90_CLOCKWISE);
  const double f = p.size_px / std::max(m.cols, m.rows);
  const int w = std::max(1, static_cast<int>(std::lround(m.cols * f))), h = std::max(1, static_cast<int>(std::lround(m.rows * f)));
  cv::resize(m, m, cv::Size(w, h), 0, 0, f < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const int x0 = static_cast<int>(std::lround(p.u - 0.5 * w)), y0 = static_cast<int>(std::lround(p.v - 0.5 * h));
  const cv::Rect inside = cv::Rect(x0, y0, w, h) & cv::Rect(0, 0, image->width, image->height);
  if (inside.empty()) return false;
  std::mt19937_64 pick(pick_seed);
  long opaque = 0;
  for (int y = inside.y; y < inside.y + inside.height; ++y)
    for (int x = inside.x; x < inside.x + inside.width; ++x) {
      const std::uint8_t* o = m.ptr<std::uint8_t>(y - y0) + 4 * (x - x0);
      const double a = o[3] / 255.0;
      if (a <= 0) continue;
      std::uint8_t* px = image->rgb.data() + (static_cast<long>(y) * image->width + x) * 3;
      for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::clamp(std::lround((1 - a) * px[c] + a * p.gain * o[c]), 0L, 255L));
      // Reservoir sampling: each fully covered pixel is kept with equal chance.
      if (opaque_pixel && o[3] >= 230 && pick() % static_cast<std::uint64_t>(++opaque) == 0) *opaque_pixel = {x, y};
    }
  return true;
}

}  // namespace marionette
