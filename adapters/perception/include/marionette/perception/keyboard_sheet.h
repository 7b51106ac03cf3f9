#pragma once
// The assistive interface's paper keyboard as an image: the layout of PaperKeyboardParams drawn to
// scale (each button's outline and its label), to print for a real table or to texture the
// simulated sheet, so that the sheet and the code that reads it can never disagree.

#include <filesystem>

#include "marionette/core/assistive/paper_keyboard.h"

namespace marionette {

// Writes the sheet at `pixels_per_m` (e.g. 5906 = 150 dpi) to `path` (PNG). The image's x is the
// sheet's x, its rows run along the sheet's -y (as printed, seen from above); `texture` flips it
// for a MuJoCo box face's texture. Throws std::invalid_argument for a scale outside 500..20000
// px/m, std::runtime_error when the file cannot be written.
void WriteKeyboardSheetPng(const PaperKeyboardParams& params, double pixels_per_m, const std::filesystem::path& path,
                           bool texture = false);

}  // namespace marionette
