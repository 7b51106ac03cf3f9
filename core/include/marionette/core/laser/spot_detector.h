#pragma once
// SpotDetector: finds the laser spot in one colour image. Implementations: the neural network
// detector and the classical HSV-threshold + blob baseline (adapters/perception); both are
// judged by the same evaluation.
//
// Images are borrowed, 8-bit RGB interleaved, row 0 at the top, any size. A detector reports at
// most one spot (a person points one pointer): its pixel centre (u = column, v = row, sub-pixel)
// and a confidence in [0, 1]; `detected` is confidence >= the detector's own threshold.

#include <cstdint>
#include <string>

namespace marionette {

struct RgbImageView {
  int width = 0;
  int height = 0;
  const std::uint8_t* rgb = nullptr;  // width * height * 3 bytes
  std::uint8_t At(int u, int v, int c) const { return rgb[(static_cast<long>(v) * width + u) * 3 + c]; }
};

struct SpotDetection {
  bool detected = false;
  double u = 0.0, v = 0.0;  // pixels
  double confidence = 0.0;  // 0..1
};

class SpotDetector {
 public:
  virtual ~SpotDetector() = default;
  virtual std::string name() const = 0;
  // Throws std::invalid_argument for an empty image or a null buffer.
  virtual SpotDetection Detect(const RgbImageView& image) = 0;
  virtual double threshold() const = 0;
};

}  // namespace marionette
