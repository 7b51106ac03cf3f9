#include "robot_description.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "marionette/mujoco/mujoco_kinematics.h"
#include "marionette/mujoco/simulation.h"
#include "marionette/urdf/urdf_reader.h"

namespace marionette {
namespace {

// Name of the first element in an XML text ("" if none).
std::string RootElementName(const std::string& text) {
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      const std::size_t end = text.compare(i, 4, "<!--") == 0 ? text.find("-->", i) : text.find('>', i);
      if (end == std::string::npos) return "";
      i = end + 1;
      continue;
    }
    std::size_t j = i + 1;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' || text[j] == ':'))
      ++j;
    return text.substr(i + 1, j - i - 1);
  }
  return "";
}

}  // namespace

RobotDescription LoadRobotDescription(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::string root = RootElementName(text);
  RobotDescription out;
  if (root == "robot") {
    UrdfReadResult r = ReadUrdfString(text, path.string());
    out.format = "urdf";
    out.name = r.robot_name;
    out.model = std::move(r.model);
    out.warnings = std::move(r.warnings);
  } else if (root == "mujoco") {
    Simulation sim = Simulation::LoadFile(path);
    MujocoKinematics k = KinematicModelFromMujoco(sim.model());
    out.format = "mjcf";
    out.name = path.stem().string();
    out.model = std::move(k.model);
    out.warnings = std::move(k.warnings);
  } else {
    throw std::invalid_argument(path.string() + ": expected a URDF (<robot>) or MJCF (<mujoco>) file, found " +
                                (root.empty() ? std::string("no XML element") : "<" + root + ">"));
  }
  return out;
}

}  // namespace marionette
