#include "marionette/core/laser/operating_point.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace marionette {

OperatingPoint EvaluateThreshold(const std::vector<ScoredImage>& images, double threshold) {
  OperatingPoint p;
  p.threshold = threshold;
  int found = 0, false_alarms = 0;
  for (const ScoredImage& s : images) {
    if (s.has_spot) {
      ++p.spots;
      found += s.on_spot && s.confidence >= threshold;
    } else {
      ++p.spot_free;
      false_alarms += s.confidence >= threshold;
    }
  }
  p.recall = p.spots ? static_cast<double>(found) / p.spots : 0.0;
  p.false_positive_rate = p.spot_free ? static_cast<double>(false_alarms) / p.spot_free : 0.0;
  return p;
}

OperatingPoint ChooseThreshold(const std::vector<ScoredImage>& images, double max_false_positive_rate, double floor,
                               double ceiling) {
  if (!(max_false_positive_rate >= 0.0 && max_false_positive_rate < 1.0))
    throw std::invalid_argument("ChooseThreshold: max_false_positive_rate must be in [0, 1)");
  if (!(floor <= ceiling)) throw std::invalid_argument("ChooseThreshold: floor must not exceed ceiling");
  std::vector<double> empty;
  for (const ScoredImage& s : images)
    if (!s.has_spot) empty.push_back(s.confidence);
  double threshold = floor;
  if (!empty.empty()) {
    std::sort(empty.begin(), empty.end(), std::greater<>());
    // Allow the `allowed` most confident spot-free images; the next one must stay below.
    const auto allowed = static_cast<std::size_t>(std::floor(max_false_positive_rate * empty.size() + 1e-9));
    if (allowed < empty.size()) threshold = std::clamp(empty[allowed] + 1e-4, floor, ceiling);
  }
  return EvaluateThreshold(images, threshold);
}

}  // namespace marionette
