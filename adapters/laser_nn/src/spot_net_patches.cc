#include "spot_net_patches.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "marionette/core/laser/spot_appearance.h"
#include "marionette/perception/image_augment.h"

namespace marionette::spotnet {
namespace {


double U(std::mt19937_64* rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); }

RgbImage ToImage(const RawPatch& p) {
  RgbImage image;
  image.width = image.height = kRawPatch;
  image.rgb.assign(p.begin(), p.end());
  return image;
}

void FromImage(const RgbImage& image, RawPatch* p) { std::memcpy(p->data(), image.rgb.data(), p->size()); }

// Opaque disc with anti-aliased edge (coverage by 4x4 supersampling).
void DrawDisc(RawPatch* p, double cu, double cv, double radius, const double colour[3]) {
  for (int y = 0; y < kRawPatch; ++y)
    for (int x = 0; x < kRawPatch; ++x) {
      int inside = 0;
      for (int s = 0; s < 16; ++s) {
        const double dx = x + (s % 4 + 0.5) / 4 - 0.5 - cu, dy = y + (s / 4 + 0.5) / 4 - 0.5 - cv;
        inside += dx * dx + dy * dy <= radius * radius;
      }
      if (!inside) continue;
      const double a = inside / 16.0;
      std::uint8_t* px = p->data() + (y * kRawPatch + x) * 3;
      for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::lround((1 - a) * px[c] + a * colour[c]));
    }
}

// Additive white light (a specular glint), slightly tinted, Gaussian.
void AddGlint(RawPatch* p, double cu, double cv, double sigma, double peak, const double tint[3]) {
  for (int y = 0; y < kRawPatch; ++y)
    for (int x = 0; x < kRawPatch; ++x) {
      const double r2 = (x - cu) * (x - cu) + (y - cv) * (y - cv);
      const double light = 255.0 * peak * std::exp(-0.5 * r2 / (sigma * sigma));
      std::uint8_t* px = p->data() + (y * kRawPatch + x) * 3;
      for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::min(255.0, px[c] + light * tint[c]));
    }
}

}  // namespace

RawPatch BrightSurface(std::mt19937_64* rng) {
  RawPatch p;
  const double level = U(rng, 170, 245);
  const double tint[3] = {U(rng, 0.93, 1.0), U(rng, 0.93, 1.0), U(rng, 0.9, 1.0)};
  const double gx = U(rng, -0.4, 0.4), gy = U(rng, -0.4, 0.4);
  std::normal_distribution<double> texture(0.0, U(rng, 0.0, 3.0));
  for (int y = 0; y < kRawPatch; ++y)
    for (int x = 0; x < kRawPatch; ++x) {
      const double shade = level + gx * (x - kRawPatch / 2) + gy * (y - kRawPatch / 2) + texture(*rng);
      for (int c = 0; c < 3; ++c)
        p[(y * kRawPatch + x) * 3 + c] = static_cast<std::uint8_t>(std::clamp(shade * tint[c], 0.0, 255.0));
    }
  return p;
}

void Degrade(RawPatch* patch, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  RgbImage image = ToImage(*patch);
  const double kind = U(&rng, 0, 1);
  if (kind < 0.15) {
    MotionBlur(&image, U(&rng, 2.0, 6.0), U(&rng, 0, M_PI));
  } else if (kind < 0.4) {
    // Optical blur: a small separable kernel [a, 1, a].
    const double a = U(&rng, 0.1, 0.5);
    RgbImage out = image;
    for (int pass = 0; pass < 2; ++pass) {
      const int du = pass == 0 ? 1 : 0, dv = 1 - du;
      const RgbImage in = out;
      for (int y = 0; y < kRawPatch; ++y)
        for (int x = 0; x < kRawPatch; ++x)
          for (int c = 0; c < 3; ++c) {
            const int xa = std::max(0, x - du), xb = std::min(kRawPatch - 1, x + du);
            const int ya = std::max(0, y - dv), yb = std::min(kRawPatch - 1, y + dv);
            const double s = in.rgb[(y * kRawPatch + x) * 3 + c] + a * (in.rgb[(ya * kRawPatch + xa) * 3 + c] + in.rgb[(yb * kRawPatch + xb) * 3 + c]);
            out.rgb[(y * kRawPatch + x) * 3 + c] = static_cast<std::uint8_t>(std::lround(s / (1 + 2 * a)));
          }
    }
    image = out;
  }
  // Some patches stay clean (a rendered or raw camera frame has no JPEG artefacts; the verifier
  // must not take them for a cue).
  if (U(&rng, 0, 1) < 0.75) AddSensorNoise(&image, U(&rng, 0.0, 4.0), U(&rng, 0.0, 0.4), &rng);
  if (U(&rng, 0, 1) < 0.5) JpegRoundTrip(&image, static_cast<int>(U(&rng, 55, 96)));
  FromImage(image, patch);
}

std::vector<std::pair<double, double>> PasteSpots(RgbImage* image, double clear_u, double clear_v, double keep_clear_px,
                                                  std::mt19937_64* rng) {
  std::vector<std::pair<double, double>> spots;
  std::vector<double> sigmas;
  const RgbImage plain = *image;
  const int count = 1 + static_cast<int>((*rng)() % 3);
  const double scale = image->width / 1280.0;
  for (int i = 0; i < 3 * count && static_cast<int>(spots.size()) < count; ++i) {
    const double u = U(rng, 2, image->width - 3), v = U(rng, 2, image->height - 3);
    if (std::hypot(u - clear_u, v - clear_v) < keep_clear_px) continue;
    bool near = false;
    for (const auto& [su, sv] : spots) near |= std::hypot(u - su, v - sv) < 40;
    if (near) continue;
    RgbImage drawn = *image;  // a spot too faint on this background is not drawn
    const double sigma = std::max(0.6, std::exp(U(rng, std::log(0.6), std::log(7.0))) * scale);
    const double peak = std::exp(U(rng, std::log(0.3), std::log(6.0)));
    if (CompositeSpot(drawn.rgb.data(), drawn.width, drawn.height, Eigen::Vector2d(u, v), sigma, peak, RandomSpotAppearance(*rng)) <
        kMinVisibleSpotContrast)
      continue;
    *image = std::move(drawn);
    spots.emplace_back(u, v);
    sigmas.push_back(sigma);
  }
  if (spots.empty()) return {};
  // The same noise and compression on the image without the spots: what each spot still adds.
  const double noise = U(rng, 0.0, 3.0), noise_per_level = U(rng, 0.0, 0.3);
  const int quality = static_cast<int>(U(rng, 70, 96));
  const std::uint64_t seed = (*rng)();
  auto camera = [&](RgbImage* im) {
    std::mt19937_64 draws(seed);
    AddSensorNoise(im, noise, noise_per_level, &draws);
    JpegRoundTrip(im, quality);
  };
  RgbImage without = plain;
  camera(image);
  camera(&without);
  // The ones the noise and compression left visible; the others are taken out again (the
  // pixels around them from the image without spots), so no unlabelled spot remains.
  std::vector<std::pair<double, double>> visible;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const auto [u, v] = spots[i];
    if (SpotLightAdded(image->rgb.data(), without.rgb.data(), image->width, image->height, Eigen::Vector2d(u, v),
                       std::max(3.0, 3.0 * sigmas[i])) >= kMinVisibleSpotContrast) {
      visible.push_back(spots[i]);
      continue;
    }
    const int reach = static_cast<int>(std::ceil(10.0 * sigmas[i])) + 2;  // past the widest halo (3 x 3.2 sigma)
    for (int y = std::max(0, static_cast<int>(v) - reach); y <= std::min(image->height - 1, static_cast<int>(v) + reach); ++y) {
      const int x0 = std::max(0, static_cast<int>(u) - reach), x1 = std::min(image->width - 1, static_cast<int>(u) + reach);
      const std::size_t at = (static_cast<std::size_t>(y) * image->width + x0) * 3;
      std::memcpy(image->rgb.data() + at, without.rgb.data() + at, static_cast<std::size_t>(x1 - x0 + 1) * 3);
    }
  }
  return visible;
}

bool AddMatchedPair(const RawPatch& background, std::mt19937_64* rng, PatchSet* out) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    RawPatch spot = background;
    const SpotAppearance a = RandomSpotAppearance(*rng);
    const double sigma = std::exp(U(rng, std::log(0.6), std::log(7.0)));  // far to 0.3 m away
    const double peak = std::exp(U(rng, std::log(0.3), std::log(6.0)));
    const Eigen::Vector2d uv(kRawPatch / 2 + U(rng, -0.7, 0.7), kRawPatch / 2 + U(rng, -0.7, 0.7));
    if (CompositeSpot(spot.data(), kRawPatch, kRawPatch, uv, sigma, peak, a) < kMinVisibleSpotContrast) continue;
    RawPatch plain = background;
    const std::uint64_t seed = (*rng)();
    Degrade(&spot, seed);
    Degrade(&plain, seed);
    // Blur, noise or compression may have hidden it: then it is no spot to learn from.
    if (SpotLightAdded(spot.data(), plain.data(), kRawPatch, kRawPatch, uv, std::max(3.0, 3.0 * sigma)) < kMinVisibleSpotContrast)
      continue;
    out->Add(spot, 1.0f);
    out->Add(plain, 0.0f);
    return true;
  }
  return false;
}

void AddDistractor(const RawPatch& background, std::mt19937_64* rng, PatchSet* out, bool glints) {
  RawPatch p = background;
  const double cu = kRawPatch / 2 + U(rng, -0.7, 0.7), cv = kRawPatch / 2 + U(rng, -0.7, 0.7);
  if (!glints || U(rng, 0, 1) < 0.6) {
    // An LED: red most often, saturated, opaque; sometimes a bright ring of glare around it.
    double colour[3] = {255, U(rng, 0, 90), U(rng, 0, 60)};
    if (U(rng, 0, 1) < 0.3) colour[0] = U(rng, 0, 255), colour[1] = U(rng, 120, 255), colour[2] = U(rng, 0, 255);
    DrawDisc(&p, cu, cv, U(rng, 1.5, 4.0), colour);  // smaller ones look like a dim spot
  } else {
    // Neutral or cool (a reflected lamp), or warm (a tungsten or sodium lamp: yellow, green as
    // strong as red), never red-dominated: a red-cored glint is a spot.
    double tint[3];
    if (U(rng, 0, 1) < 0.3) {
      const double g = U(rng, 0.8, 1.0);
      tint[0] = g, tint[1] = g, tint[2] = U(rng, 0.35, 0.85) * g;
    } else {
      const double g = U(rng, 0.85, 1.0), b = U(rng, 0.85, 1.0);
      tint[0] = std::min(g, b) * U(rng, 0.9, 1.0), tint[1] = g, tint[2] = b;
    }
    AddGlint(&p, cu, cv, U(rng, 0.6, 2.5), std::exp(U(rng, std::log(0.4), std::log(4.0))), tint);
  }
  Degrade(&p, (*rng)());
  out->Add(p, 0.0f);
}

}  // namespace marionette::spotnet
