#include "marionette/core/assistive/laser_modes.h"

namespace marionette {

LaserModes::LaserModes(const DwellGoalParams& dwell, const PaperKeyboardParams& keyboard)
    : dwell_(dwell), keyboard_(keyboard) {}

LaserModesOutput LaserModes::Update(double t, const Eigen::Vector3d* spot_W) {
  LaserModesOutput out;
  if (spot_W && !spot_W->allFinite()) spot_W = nullptr;  // no spot
  const bool on_sheet = spot_W != nullptr && keyboard_.OnSheet(*spot_W);
  out.mode = spot_W == nullptr ? LaserMode::kNone : on_sheet ? LaserMode::kKeyboard : LaserMode::kEnvironment;
  out.dwell = dwell_.Update(t, spot_W, !on_sheet);
  out.keyboard = keyboard_.Update(t, spot_W);  // off the sheet: no button, stops at once
  return out;
}

}  // namespace marionette
