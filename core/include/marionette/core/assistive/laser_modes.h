#pragma once
// LaserModes: the assistive interface's two modes chosen only by where the laser points (thesis
// §8.2): a spot on the paper keyboard drives the keyboard (and counts as pointing away from an
// environment goal); anywhere else it may become an environment goal by dwelling.
//
// Per-cycle state is explicit; Update neither allocates nor throws.

#include "marionette/core/assistive/dwell_goal.h"
#include "marionette/core/assistive/paper_keyboard.h"

namespace marionette {

enum class LaserMode { kNone, kEnvironment, kKeyboard };

struct LaserModesOutput {
  LaserMode mode = LaserMode::kNone;  // where the spot is this cycle
  DwellEvent dwell;                   // a new goal or a cancel (environment mode)
  KeyboardCommand keyboard;           // the keyboard's command (zero off the sheet)
};

class LaserModes {
 public:
  LaserModes(const DwellGoalParams& dwell, const PaperKeyboardParams& keyboard);

  // One spot sample (world frame; null: none) at `t`.
  LaserModesOutput Update(double t, const Eigen::Vector3d* spot_W);

  DwellGoalSelector& dwell() { return dwell_; }
  const PaperKeyboard& keyboard() const { return keyboard_; }

 private:
  DwellGoalSelector dwell_;
  PaperKeyboard keyboard_;
};

}  // namespace marionette
