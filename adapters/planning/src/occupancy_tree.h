#pragma once
// The OctoMap tree behind OccupancyMap (private to this adapter).
#include <octomap/OcTree.h>

#include "marionette/planning/occupancy_map.h"

namespace marionette::planning {

struct OccupancyMap::Tree {
  explicit Tree(double resolution) : octree(std::make_shared<octomap::OcTree>(resolution)) {}
  std::shared_ptr<octomap::OcTree> octree;
};

}  // namespace marionette::planning
