#include "marionette/perception/laser_labels.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace marionette {

std::vector<LaserLabel> ReadLaserDataset(const std::filesystem::path& dir) {
  const auto path = dir / "annotations.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open (a dataset made by `marionette laser dataset`)");
  nlohmann::json coco;
  try {
    in >> coco;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
  if (!coco.contains("images") || !coco["images"].is_array())
    throw std::runtime_error(path.string() + ": expected an \"images\" array (COCO)");
  std::vector<LaserLabel> labels;
  for (std::size_t i = 0; i < coco["images"].size(); ++i) {
    const auto& e = coco["images"][i];
    const std::string where = path.string() + ": images[" + std::to_string(i) + "]";
    try {
    if (!e.contains("file_name") || !e["file_name"].is_string()) throw std::runtime_error(where + ".file_name: expected a string");
    LaserLabel l;
    l.file = e["file_name"].get<std::string>();
    l.has_spot = e.value("has_spot", false);
    if (l.has_spot) {
      if (!e.contains("center_uv") || !e["center_uv"].is_array() || e["center_uv"].size() != 2)
        throw std::runtime_error(where + ".center_uv: expected [u, v] for an image with a spot");
      l.u = e["center_uv"][0].get<double>();
      l.v = e["center_uv"][1].get<double>();
    }
    if (e.contains("distance_m") && e["distance_m"].is_number()) l.distance_m = e["distance_m"].get<double>();
    l.surface = e.value("surface", "unknown");
    l.source = e.value("source", "unknown");
    l.background = e.value("background", "");
    l.width = e.value("width", 0);
    l.height = e.value("height", 0);
    labels.push_back(l);
    } catch (const nlohmann::json::exception& error) {  // a field of the wrong type
      throw std::runtime_error(where + ": " + error.what());
    }
  }
  return labels;
}

}  // namespace marionette
