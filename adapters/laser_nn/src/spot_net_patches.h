#pragma once
// Stage-B training patches beyond those cut from dataset images (internal to laser_nn):
//   - matched pairs: one background patch, degraded twice the same way, once with a laser
//     spot pasted at its centre (spot_appearance.h, random size, brightness, halo, tint) and
//     once without; the verifier can only tell them apart by the spot itself, not by the
//     background — what makes it carry over to backgrounds it has never seen;
//   - distractors pasted onto backgrounds as negatives: LEDs (opaque saturated dots: they
//     cover the background, a spot only adds light), white specular glints (additive, no red
//     halo);
//   - camera degradations of a patch: optical or motion blur, sensor noise, JPEG;
//   - for stage A, spots pasted into whole training images.

#include <random>
#include <vector>

#include "marionette/perception/image_io.h"
#include "spot_net.h"

namespace marionette::spotnet {

struct PatchSet {
  std::vector<RawPatch> patches;
  std::vector<float> labels;  // 1 = laser spot at the centre
  void Add(const RawPatch& p, float label) {
    patches.push_back(p);
    labels.push_back(label);
  }
};

// Adds a spot/no-spot pair made from `background` (both degraded alike). Returns false (adds
// nothing) when no visible spot could be drawn on it (a background already at full scale).
bool AddMatchedPair(const RawPatch& background, std::mt19937_64* rng, PatchSet* out);
// Adds `background` with an LED or (when `glints`) a glint at its centre, degraded, as a
// negative.
void AddDistractor(const RawPatch& background, std::mt19937_64* rng, PatchSet* out, bool glints = true);
// Stage A's extra positives: pastes 1-3 visible spots (random size, brightness, halo, tint) at
// random places at least `keep_clear_px` from (clear_u, clear_v) (the labelled spot, if any),
// then gives the whole image another round of sensor noise and JPEG (so the pasted spots are
// not the only clean things in it). Returns the centres of those still visible after that
// (SpotLightAdded); the others are taken out of the image again.
std::vector<std::pair<double, double>> PasteSpots(RgbImage* image, double clear_u, double clear_v, double keep_clear_px,
                                                  std::mt19937_64* rng);
// A plain bright surface patch (whiteboard, painted wall, paper: near-white or light grey,
// slightly tinted, with a gentle gradient and texture). White-on-white is the hardest case for a
// red spot (the core clips to white like a glint; only the pink ring tells), and such surfaces
// are rare among random image patches.
RawPatch BrightSurface(std::mt19937_64* rng);
// Random camera degradation, the same for every patch given the same `seed`.
void Degrade(RawPatch* patch, std::uint64_t seed);

}  // namespace marionette::spotnet
