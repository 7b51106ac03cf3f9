#pragma once
// Labels of a laser-spot dataset (the COCO annotations.json written by `marionette laser
// dataset`, see tools/laser_dataset.h), read back for training and evaluation.

#include <filesystem>
#include <string>
#include <vector>

namespace marionette {

// One labelled image of a dataset, read back.
struct LaserLabel {
  std::string file;  // path relative to the dataset directory
  bool has_spot = false;
  double u = 0, v = 0;         // pixel-centre convention
  double distance_m = -1.0;    // -1: unknown
  std::string surface;
  std::string source;
  std::string background;  // the photograph it was cut from (file name); empty when not a photo
  int width = 0, height = 0;
};
// Reads annotations.json; throws std::runtime_error naming the file and the field when the
// file is missing or malformed.
std::vector<LaserLabel> ReadLaserDataset(const std::filesystem::path& dataset_dir);

}  // namespace marionette
