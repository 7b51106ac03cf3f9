#include "marionette/planning/occupancy_map.h"

#include <cmath>
#include <stdexcept>

#include "occupancy_tree.h"

namespace marionette::planning {

OccupancyMap::OccupancyMap(const OccupancyMapParams& params) : params_(params) {
  if (!(params.resolution_m > 0) || params.pixel_stride < 1 || !(params.max_range_m > 0))
    throw std::invalid_argument("OccupancyMap: resolution_m > 0, pixel_stride >= 1 and max_range_m > 0 expected");
  if (!((params.crop_max_W - params.crop_min_W).array() > 0).all())
    throw std::invalid_argument("OccupancyMap: the crop box is empty (crop_max must exceed crop_min on every axis)");
  if (!(params.probability_hit > 0.5 && params.probability_hit < 1) ||
      !(params.probability_miss > 0 && params.probability_miss < 0.5))
    throw std::invalid_argument("OccupancyMap: 0.5 < probability_hit < 1 and 0 < probability_miss < 0.5 expected");
  tree_ = std::make_unique<Tree>(params.resolution_m);
  tree_->octree->setProbHit(params.probability_hit);
  tree_->octree->setProbMiss(params.probability_miss);
}

OccupancyMap::~OccupancyMap() = default;

int OccupancyMap::Insert(const DepthImageView& depth, const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC,
                         const RobotBodyFilter* robot, const KinematicData* kinematics) {
  if ((robot == nullptr) != (kinematics == nullptr))
    throw std::invalid_argument("OccupancyMap::Insert: robot filter and kinematics go together");
  if (depth.width != intrinsics.width || depth.height != intrinsics.height || depth.depth_m == nullptr)
    throw std::invalid_argument("OccupancyMap::Insert: the depth image does not match the intrinsics");
  octomap::Pointcloud cloud;
  cloud.reserve(static_cast<std::size_t>(depth.width / params_.pixel_stride + 1) * (depth.height / params_.pixel_stride + 1));
  const int s = params_.pixel_stride;
  for (int v = s / 2; v < depth.height; v += s) {
    for (int u = s / 2; u < depth.width; u += s) {
      const float z = depth.At(u, v);
      if (!(z > 0.0f) || !(z <= params_.max_range_m)) continue;  // invalid: no information
      const Eigen::Vector3d p_W = X_WC * BackProjectPixel(intrinsics, u, v, z);
      if (!((p_W.array() >= params_.crop_min_W.array()).all() && (p_W.array() <= params_.crop_max_W.array()).all())) continue;
      if (robot && robot->OnRobot(*kinematics, p_W)) continue;
      cloud.push_back(static_cast<float>(p_W.x()), static_cast<float>(p_W.y()), static_cast<float>(p_W.z()));
    }
  }
  if (cloud.size() == 0) return 0;
  const Eigen::Vector3d o = X_WC.translation();
  // Discretised update: each cell is updated once per frame however many rays hit it.
  tree_->octree->insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), params_.max_range_m, false, true);
  ++revision_;
  return static_cast<int>(cloud.size());
}

void OccupancyMap::MarkOccupied(const Eigen::Vector3d& p_W) {
  tree_->octree->updateNode(octomap::point3d(p_W.x(), p_W.y(), p_W.z()), true);
  ++revision_;
}

void OccupancyMap::Clear() {
  tree_->octree->clear();
  ++revision_;
}

std::vector<OccupiedCell> OccupancyMap::OccupiedCells() const {
  std::vector<OccupiedCell> cells;
  const octomap::OcTree& t = *tree_->octree;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
    if (!t.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    cells.push_back({Eigen::Vector3d(c.x(), c.y(), c.z()), it.getSize()});
  }
  return cells;
}

int OccupancyMap::occupied_leaves() const {
  int n = 0;
  const octomap::OcTree& t = *tree_->octree;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) n += t.isNodeOccupied(*it);
  return n;
}

bool OccupancyMap::IsOccupied(const Eigen::Vector3d& p_W) const {
  const octomap::OcTreeNode* node = tree_->octree->search(p_W.x(), p_W.y(), p_W.z());
  return node != nullptr && tree_->octree->isNodeOccupied(node);
}

}  // namespace marionette::planning
