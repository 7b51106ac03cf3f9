#include "marionette/haptics/board_script.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "marionette/core/text/csv_fields.h"

namespace marionette {

std::vector<BoardScriptRow> ParseBoardScript(const std::string& text, const std::string& source) {
  std::vector<BoardScriptRow> rows;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header = false;
  auto fail = [&](const std::string& what) { throw std::invalid_argument(source + ":" + std::to_string(number) + ": " + what); };
  while (std::getline(in, line)) {
    ++number;
    line = std::string(TrimBlanks(line));
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = SplitCsvFields(line);
    if (!header) {
      if (f != std::vector<std::string>{"t", "arm", "button", "pressed"}) fail("expected the header 't,arm,button,pressed'");
      header = true;
      continue;
    }
    if (f.size() != 4) fail("expected 4 comma-separated fields (t,arm,button,pressed), got " + std::to_string(f.size()));
    BoardScriptRow r;
    std::istringstream t(f[0]);
    if (!(t >> r.t) || !(t >> std::ws).eof() || !std::isfinite(r.t) || r.t < 0) fail("t '" + f[0] + "': expected seconds >= 0");
    if (f[1] == "left") r.arm = 0;
    else if (f[1] == "right") r.arm = 1;
    else fail("arm '" + f[1] + "': expected left or right");
    if (f[2] == "1") r.button = 0;
    else if (f[2] == "2") r.button = 1;
    else fail("button '" + f[2] + "': expected 1 or 2");
    if (f[3] == "1") r.pressed = true;
    else if (f[3] != "0") fail("pressed '" + f[3] + "': expected 1 (pressed) or 0 (released)");
    rows.push_back(r);
  }
  if (!header) throw std::invalid_argument(source + ": expected the header 't,arm,button,pressed' (the file is empty)");
  std::stable_sort(rows.begin(), rows.end(), [](const BoardScriptRow& a, const BoardScriptRow& b) { return a.t < b.t; });
  return rows;
}

}  // namespace marionette
