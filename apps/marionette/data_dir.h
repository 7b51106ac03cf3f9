#pragma once
// Where the robots/ and worlds/ data files are: --data, else $MARIONETTE_DATA_DIR, else the
// directory compiled in at build time. Throws naming the path when it has no worlds/.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace marionette::cli {

inline std::filesystem::path ResolveDataDir(const std::string& option) {
  std::filesystem::path dir = option;
  if (dir.empty()) {
    const char* env = std::getenv("MARIONETTE_DATA_DIR");
    dir = env && *env ? env : MARIONETTE_DEFAULT_DATA_DIR;
  }
  if (!std::filesystem::is_directory(dir / "worlds"))
    throw std::invalid_argument(dir.string() + ": not a Marionette data directory (no worlds/ inside)");
  return dir;
}

}  // namespace marionette::cli
