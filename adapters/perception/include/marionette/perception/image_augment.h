#pragma once
// Image degradations for detector datasets, applied after rendering: what real cameras add.
// And procedural 2D backgrounds (gradients, shapes, noise, red things, glints) so a detector
// trained on them does not learn our renderer's look. OpenCV inside; deterministic for an rng.

#include <cstdint>
#include <random>
#include <utility>

#include "marionette/perception/image_io.h"

namespace marionette {

// Linear motion blur: a line kernel `length_px` long at `angle_rad` (camera shake, a moving
// hand). length <= 1 leaves the image unchanged.
void MotionBlur(RgbImage* image, double length_px, double angle_rad);
// Sensor noise: Gaussian read noise (sigma, 0..255 levels) plus shot noise (∝ sqrt(level)).
void AddSensorNoise(RgbImage* image, double read_sigma, double shot_scale, std::mt19937_64* rng);
// JPEG compression artefacts: encode at `quality` (0..100) and decode.
void JpegRoundTrip(RgbImage* image, int quality);
// A random cluttered 2D background, width x height.
RgbImage ProceduralBackground(int width, int height, std::mt19937_64* rng);
// A width x height background from a photograph: a random crop (a third to all of the largest
// crop of that aspect ratio), scaled, mirrored at random, with a random exposure and white
// balance (gain 0.6-1.3, per-channel 0.9-1.1) — a camera looking at a part of that scene.
RgbImage PhotoBackground(const RgbImage& photo, int width, int height, std::mt19937_64* rng);
// Where and how PasteObject puts an object picture.
struct ObjectPlacement {
  double u = 0, v = 0;      // the object's centre in the image, pixels
  double size_px = 100;     // its longer side, pixels (scaled from the picture's)
  bool mirror = false;      // mirrored left-right
  int quarter_turns = 0;    // turned by 90 degrees this many times
  double gain = 1.0;        // exposure: its colour times this
};
// Pastes a cut-out object picture into `image`, alpha-blended (a photographed thing in the
// scene: fruit, tools, toys). Returns false (and leaves `image` as it was) when nothing of it
// falls inside. Where `opaque_pixel` is given, sets it to a pixel the object covers fully
// (alpha >= 0.9; uniformly among them, drawn from `pick_seed`), or (-1, -1) where none does.
bool PasteObject(RgbImage* image, const RgbaImage& object, const ObjectPlacement& placement,
                 std::pair<int, int>* opaque_pixel = nullptr, std::uint64_t pick_seed = 0);
// `image` resampled to width x height (>= 1 each): area averaging where it shrinks (what a
// coarser sensor integrates), bilinear where it grows.
RgbImage ResizeImage(const RgbImageView& image, int width, int height);
// `image` scaled down (area averaging) to fit within max_width x max_height, aspect kept; as it
// is when it already fits (a 5K wallpaper need not stay in memory at full size).
RgbImage ShrinkToFit(const RgbImage& image, int max_width, int max_height);
RgbaImage ShrinkToFit(const RgbaImage& image, int max_width, int max_height);

}  // namespace marionette
