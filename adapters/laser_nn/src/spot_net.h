#pragma once
// SpotNet's two networks and the image summaries they read (see nn_spot_detector.h). Internal
// to the laser_nn adapter: torch types.

#include <torch/torch.h>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "marionette/core/laser/spot_detector.h"

namespace marionette::spotnet {

constexpr int kCell = 8;     // stage-A cell size, pixels
constexpr int kPatch = 32;   // stage-B input size, pixels
constexpr int kRawPatch = 64;  // stage-B cut: the full-resolution centre and a half-resolution context
constexpr int kFeatures = 8;

struct ProposalNetImpl : torch::nn::Module {
  ProposalNetImpl();
  torch::Tensor forward(torch::Tensor x);  // [N, 8, H/8, W/8] -> logits [N, 1, H/8, W/8]
  torch::nn::Conv2d c1{nullptr}, c2{nullptr}, c3{nullptr}, c4{nullptr};
};
TORCH_MODULE(ProposalNet);

struct VerifierNetImpl : torch::nn::Module {
  VerifierNetImpl();
  torch::Tensor forward(torch::Tensor x);  // [N, 8, 32, 32] -> logits [N]
  torch::nn::Conv2d c1{nullptr}, c2{nullptr}, c3{nullptr};
  torch::nn::Linear f1{nullptr}, f2{nullptr};
};
TORCH_MODULE(VerifierNet);

// Reads weights written by TrainSpotNet into the two nets; returns the stored threshold (0.5
// for weights that have none). Throws std::runtime_error naming the file when it is missing or
// not SpotNet weights.
double LoadWeights(const std::filesystem::path& file, ProposalNet& proposal, VerifierNet& verifier);
// Writes both nets and the threshold to `file` (creating its directory); what LoadWeights reads.
void SaveWeights(const std::filesystem::path& file, ProposalNet& proposal, VerifierNet& verifier, double threshold);

// While alive, the calling thread treats denormal floats as zero (x86 FTZ/DAZ; a no-op
// elsewhere) and restores its previous mode afterwards. Trained weights drift towards tiny values
// (weight decay) and denormal arithmetic is ~50x slower: without this the verifier took 20 ms
// instead of 3 ms per frame. Libtorch runs single-threaded here, so the calling thread is the
// one computing.
class FlushDenormals {
 public:
#if defined(__SSE__) || defined(__x86_64__)
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }  // FTZ | DAZ
  ~FlushDenormals() { _mm_setcsr(saved_); }
#else
  FlushDenormals() = default;
#endif
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  [[maybe_unused]] unsigned saved_ = 0;
};

// Per-pixel spot-likeness (for centres and centroids): redness + whiteness where red is near
// full scale. A clipped white core counts fully: on an orange or red surface, where the
// redness of every pixel is high, the core must still be the most spot-like thing in its
// cell (at half weight the seed fell on the surface beside a large spot and its region leaked).
inline float SpotLikeness(const std::uint8_t* p) {
  const float r = p[0], g = p[1], b = p[2];
  const float red = r - 0.5f * (g + b);
  const float white = std::min(r, std::min(g, b));
  return std::max(0.0f, red) + white * (r > 200.f ? 1.f : 0.f);
}

// The light a pixel adds over a local background colour `bg` (per channel, 0..255): the red it
// adds beyond the mean of the green and blue it adds, plus the white it adds (the least of the
// three). SpotLikeness alone is blind where the surface's colour hides the spot's: a spot on a
// green or cyan surface whose core is whitish but not clipped is neither red-dominant nor white,
// yet it adds ~100 to every channel over its surroundings. Where the verifier's patch is
// centred (CellCentre, Centroid) the larger of the two counts (not their sum: a red surface
// against a grey surround "adds" red and would outweigh a white core on it). As stage-A
// features and a verifier channel they were tried too: default-mix recall no better, and three
// times the false positives on photographs, whose highlights add white.
inline float AddedLikeness(const std::uint8_t* p, const float* bg) {
  const float dr = p[0] - bg[0], dg = p[1] - bg[1], db = p[2] - bg[2];
  return std::max(0.0f, dr - 0.5f * (dg + db)) + std::max(0.0f, std::min(dr, std::min(dg, db)));
}

// Stage-A input: [8, ceil(H/8), ceil(W/8)] floats in [0, 1]: per cell the max and mean of
// R, G, B and the max redness and whiteness (SpotLikeness's two terms).
torch::Tensor CellFeatures(const RgbImageView& image);
// The most spot-like pixel in cell (cx, cy): the larger of SpotLikeness and AddedLikeness over
// the cell's background colour (per channel, the median of its up to 8 neighbour cells' means;
// the cell itself is left out, so a small spot does not lighten its own background; a spot
// larger than a cell lightens its neighbours too, and then SpotLikeness carries it).
void CellCentre(const RgbImageView& image, int cx, int cy, int* u, int* v);

// A 64x64 RGB patch of the image centred at (u, v) (pixel (32, 32) of the patch), black outside
// the image. Stage B's raw input; kept as bytes so training can paste spots onto it.
using RawPatch = std::array<std::uint8_t, kRawPatch * kRawPatch * 3>;
RawPatch CutPatch(const RgbImageView& image, int u, int v);
// Stage-B input from raw patches: [N, 8, 32, 32]: the centre 32x32 at full resolution and the
// whole 64x64 at half resolution (context, and room for a near spot's large halo), each as RGB
// and spot-likeness, / 255.
torch::Tensor PatchInput(const std::vector<RawPatch>& patches);
torch::Tensor PatchInput(const torch::Tensor& raw_u8);  // [N, 64, 64, 3] uint8

// Sub-pixel centre: the excess-weighted centroid of the pixels connected to (u, v) whose
// spot-likeness (the larger of SpotLikeness and AddedLikeness over the window's background
// colour) is above half-way from the local background to (u, v)'s, within 32 px (a clipped core
// with its red ring is taken whole).
void Centroid(const RgbImageView& image, int u, int v, double* cu, double* cv);

// Where the verifier looks for cell (cx, cy): the centroid (Centroid) grown from the cell's most
// spot-like pixel, rounded. A large clipped spot's most spot-like pixel lies on its red ring,
// up to ~10 px from the centre: the patch is centred on the spot itself, in training and use.
void ProposalCentre(const RgbImageView& image, int cx, int cy, int* u, int* v);

// A second reading of cell (cx, cy): the centroid of the brightness (R + G + B) region grown from
// its brightest pixel, as Centroid grows spot-likeness. Where a surface is red to full scale (a
// red or orange object, the pink glow of a near spot), spot-likeness is flat over it and its
// centroid lands beside the spot, up to 15 px; the spot's own light is still the brightest
// there. False where no region stands out.
bool BrightCentre(const RgbImageView& image, int cx, int cy, int* u, int* v);
constexpr double kSecondReadingPx = 3.0;  // a cell's BrightCentre is verified too where this far from its ProposalCentre
// How many of the best cells the detector reads twice. The spots the second reading finds are in
// stage A's best two cells 33 times in 40 (default mixes); further down it mostly found
// highlights on glossy red paint in photographs, and each patch costs ~0.6 ms.
constexpr int kSecondReadings = 2;

// Where the verifier looks: a pixel, and which reading of its cell found it.
struct Proposal {
  int u = 0, v = 0;
  bool bright = false;  // BrightCentre's reading (else ProposalCentre's)
};
// The best `top_k` stage-A cells (no two adjacent), each at its ProposalCentre and, for the best
// `second_readings` of them where it differs (kSecondReadingPx), its BrightCentre after it; best
// cells first.
std::vector<Proposal> Proposals(ProposalNet& proposal, const RgbImageView& image, int top_k, int second_readings);

// The sub-pixel centre of the spot found at proposal `p`: Centroid, or for a bright reading the
// same grown by brightness (spot-likeness would drift back onto the glow).
void ProposalCentroid(const RgbImageView& image, const Proposal& p, double* cu, double* cv);

// The whole detector: proposals, the best `top_k` cells verified (the best one, where not
// clear-cut, again in its 8 orientations), centroid of the best. Sets u, v, confidence (not
// `detected`). Call under torch::NoGradGuard with the nets in eval().
SpotDetection Run(ProposalNet& proposal, VerifierNet& verifier, const RgbImageView& image, int top_k);

}  // namespace marionette::spotnet
