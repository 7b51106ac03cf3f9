// `marionette marker`, `marionette keyboard`: the printables — an ArUco marker image, the
// assistive interface's paper keyboard (to print, or as simulator textures).

#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "marionette/perception/aruco_marker.h"
#include "marionette/perception/keyboard_sheet.h"

namespace marionette::cli {

int RunMarkerCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--dictionary", "--id", "--pixels", "--margin", "--out"}, {"--texture"});
  if (args.help || !args.Has("--out")) {
    std::cout << R"(usage: marionette marker --out FILE.png [--dictionary DICT_4X4_50] [--id 7] [--pixels 400] [--margin 50] [--texture]

Writes an ArUco marker: a --pixels square (its black border included) in a white margin of
--margin pixels. The bimanual missions' objects carry DICT_4X4_50 id 7 (data/textures/);
print it at the side length given in bimanual.yaml (marker.size_m) for a real object.
--texture writes it transposed, as a MuJoCo texture for a box's -z face (MuJoCo maps it there
transposed, so the simulated camera sees the true marker).
)";
    return args.help ? 0 : 2;
  }
  ArucoMarkerParams params;
  params.dictionary = args.Get("--dictionary", params.dictionary);
  params.id = static_cast<int>(args.GetInt("--id", params.id));
  WriteArucoMarkerPng(params, static_cast<int>(args.GetInt("--pixels", 400)), static_cast<int>(args.GetInt("--margin", 50)),
                      args.Get("--out"), args.Has("--texture"));
  std::cout << args.Get("--out") << "\n";
  return 0;
}

int RunKeyboardCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--out", "--dpi"}, {});
  if (args.help || !args.Has("--out")) {
    std::cout << R"(usage: marionette keyboard --out FILE.png [--dpi 150]

Writes the assistive interface's paper keyboard (thesis 8.2): ten buttons of 0.105 x 0.099 m,
+x +y +z +yaw open on the top row, -x -y -z -yaw close below (directions in the table frame:
x along the table's width, y along its length, z up), drawn to scale at --dpi to print on a
0.525 x 0.198 m sheet. As a MuJoCo texture it reads right, unchanged, on the +z face of a box
whose frame is the sheet's.
)";
    return args.help ? 0 : 2;
  }
  const double dpi = args.GetDouble("--dpi", 150.0);
  WriteKeyboardSheetPng(PaperKeyboardParams{}, dpi / 0.0254, args.Get("--out"));
  std::cout << args.Get("--out") << "\n";
  return 0;
}

}  // namespace marionette::cli
