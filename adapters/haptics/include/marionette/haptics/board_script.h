#pragma once
// Button scripts for the stand-in haptics board (`marionette haptics device --script FILE`):
// CSV with the header `t,arm,button,pressed`, one button change per row: t = seconds after the
// first command arrived (so a script lines up with a run whenever the device was started), arm
// left|right, button 1|2, pressed 0|1. Rows may come in any order; they are sorted by time.
// Malformed rows throw std::invalid_argument "FILE:LINE: what was expected".

#include <string>
#include <vector>

namespace marionette {

struct BoardScriptRow {
  double t = 0.0;
  int arm = 0;     // 0 left, 1 right
  int button = 0;  // 0 = B1, 1 = B2
  bool pressed = false;
};

std::vector<BoardScriptRow> ParseBoardScript(const std::string& text, const std::string& source);

}  // namespace marionette
