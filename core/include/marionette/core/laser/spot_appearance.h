#pragma once
// How a camera sees a red (650 nm) laser spot: the compositing model shared by the simulator
// (laser_sim draws spots into rendered images), the dataset's 2D backgrounds and the detector's
// training (spots pasted onto negative patches). Pure arithmetic on an RGB buffer.
//
// Additive light, clipped at full scale: a Gaussian core of intensity `peak` (1 = sensor full
// scale) and sigma `sigma_px`, inside a wider, dimmer halo (lens glare, scattering in the
// surface). Red dominates; where the core clips, light spills into green and blue (Bayer
// cross-talk), so a bright core turns white or pinkish-white; a small green share in the halo
// gives the orange-red some cameras show.

#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace marionette {

struct SpotAppearance {
  double exposure = 1.0;            // camera exposure/gain multiplier (1 = the default look)
  double min_sigma_px = 0.7;        // optical blur of the core, pixels (1280x720 scale)
  double halo_scale = 2.5;          // halo sigma / core sigma
  double halo_fraction = 0.25;      // halo peak / core peak
  double whitening = 0.9;           // how much clipped red spills into green and blue
  double halo_green = 0.04;         // green share of the halo (orange tint)
  double brightness_jitter = 0.15;  // relative, per image (laser and auto-exposure flicker)
};

// A spot that raises no channel of any pixel by at least this many levels over its background
// is too faint for anyone to see: the simulator, the datasets and the training neither draw
// nor label it (CompositeSpot's return value is compared with it).
inline constexpr int kMinVisibleSpotContrast = 40;

// The look of a random pointer/camera pair, as datasets and training draw it: halo size and
// strength, orange tint, clipping spill (four uniform draws from `rng`, in that order); exposure,
// blur and jitter keep their defaults.
SpotAppearance RandomSpotAppearance(std::mt19937_64& rng);

// Adds the spot at sub-pixel `uv` (u = column, v = row, row 0 at the top) to an interleaved
// 8-bit RGB image. Returns the largest increase of any channel of any pixel, in levels (0..255):
// the spot's visible contrast against this background (0 when nothing was drawn).
int CompositeSpot(std::uint8_t* rgb, int width, int height, const Eigen::Vector2d& uv, double sigma_px, double peak,
                  const SpotAppearance& appearance);

// How much a spot at sub-pixel `uv` stands out in an image as it is (after blur, noise,
// compression): the largest channel excess of the disc within 2 sigma (at least 2 px) over the
// median of a ring just outside it, in levels. Needs no image without the spot (tests check
// written images with it), but a wide halo lifts the ring too: datasets and training decide a
// spot's visibility with SpotLightAdded instead.
int LocalSpotContrast(const std::uint8_t* rgb, int width, int height, const Eigen::Vector2d& uv, double sigma_px);

// How much light a spot adds in an image as it is, measured against the same image without the
// spot put through the same camera effects (blur, noise with the same draws, compression): the
// largest increase of any channel of any pixel within `radius_px` of `uv`, in levels. Unlike
// LocalSpotContrast it needs no local background estimate, so a large spot whose halo covers any
// ring around it (a near pointer on a light wall: red clipped everywhere, a white core in a pink
// glow) is measured as seen. Datasets and training label a spot only where this reaches
// kMinVisibleSpotContrast, and otherwise keep the image without it: the pixels always agree with
// the label.
int SpotLightAdded(const std::uint8_t* with_spot, const std::uint8_t* without_spot, int width, int height,
                   const Eigen::Vector2d& uv, double radius_px);

}  // namespace marionette
