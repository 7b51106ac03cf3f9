#pragma once
// PoseSource: where TPO operator input comes from — a wrist tracker, a VR controller, a
// phone, a recorded CSV, a simulated operator. Independent of the control node: anything that
// yields wrist poses and events can drive TPO.
//
// Poll(now) hands over everything with t <= now, in time order, and returns false once the
// source is exhausted for good (a file that ended, a closed stream). Sources validate their
// data: a malformed or non-finite sample is never forwarded, it is counted in
// rejected_samples(). Implementations must not block.

#include <vector>

#include "marionette/core/tpo/operator_input.h"

namespace marionette {

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  // Appends to `samples` and `events` (callers clear them); returns false when exhausted.
  virtual bool Poll(double now, std::vector<WristPoseSample>* samples, std::vector<OperatorEvent>* events) = 0;
  virtual long rejected_samples() const = 0;
};

}  // namespace marionette
