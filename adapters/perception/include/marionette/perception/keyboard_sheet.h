#pragma once
// The assistive interface's paper keyboard as an image: the layout of PaperKeyboardParams drawn to
// scale (each button's outline and its label), to print for a real table or to texture the
// simulated sheet, so that the sheet and the code that reads it can never disagree.

#include <filesystem>

#include "marionette/core/assistive/paper_keyboard.h"

namespace marionette {

// Writes the sheet at `pixels_per_m` (e.g. 5906 = 150 dpi) to `path` (PNG). The image's columns
// run along the sheet's x, its rows down along the sheet's -y (as printed, seen from above): as
// a MuJoCo 2D texture it reads right on the +z face of a box whose frame is the sheet's (MuJoCo
// lays a box's texture along its local x, rows down along -y). Throws std::invalid_argument for
// a scale outside 500..20000 px/m, std::runtime_error when the file cannot be written.
void WriteKeyboardSheetPng(const PaperKeyboardParams& params, double pixels_per_m, const std::filesystem::path& path);

}  // namespace marionette
