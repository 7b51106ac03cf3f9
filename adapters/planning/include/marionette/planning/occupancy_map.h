#pragma once
// OccupancyMap: the workspace as the depth camera sees it, in an OctoMap (the same structure
// MoveIt's occupancy monitor keeps), built online from depth images.
//
// Insert(): the depth image is back-projected (every `pixel_stride`-th pixel in both
// directions), points on the robot's own body (its capsules, inflated by the filter's margin, at
// the configuration the image was taken in) and points outside the crop box are dropped, and the
// rest go into the octree with ray casting from the camera: cells the rays pass through are
// marked free, so an object that moved away or a hand withdrawn disappears after a few frames,
// and a hand moved in appears. Invalid depth (0, NaN, beyond max_range) clears nothing and
// adds nothing. Noise is handled by OctoMap's probabilistic update (hit/miss log-odds, clamped).
// Not for the control cycle: an insert takes milliseconds.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "marionette/core/geometry/camera_intrinsics.h"
#include "marionette/core/laser/robot_body_filter.h"
#include "marionette/core/laser/spot_depth.h"

namespace marionette::planning {

struct OccupancyMapParams {
  double resolution_m = 0.02;
  Eigen::Vector3d crop_min_W = Eigen::Vector3d(-1.0, -1.0, 0.0);  // only points inside this box count
  Eigen::Vector3d crop_max_W = Eigen::Vector3d(1.0, 1.0, 2.0);
  double max_range_m = 3.0;
  int pixel_stride = 4;
  double probability_hit = 0.7, probability_miss = 0.4;  // OctoMap's sensor model (its defaults)
};

// One occupied cell: its centre and edge length (a leaf may be a pruned block of 2^k cells).
struct OccupiedCell {
  Eigen::Vector3d center_W;
  double size_m = 0.0;
};

class OccupancyMap {
 public:
  // Throws std::invalid_argument for a non-positive resolution or stride, an empty crop box or
  // probabilities outside (0, 1) (hit > 0.5 > miss expected).
  explicit OccupancyMap(const OccupancyMapParams& params = {});
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // One depth frame: X_WC is the optical frame (z forward, x right, y down) in the world.
  // `robot`/`kinematics` (both or neither) remove the robot's own body. Returns the points
  // inserted.
  int Insert(const DepthImageView& depth, const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC,
             const RobotBodyFilter* robot = nullptr, const KinematicData* kinematics = nullptr);
  // Marks a cell occupied (tests, scripted scenes) or clears the whole map.
  void MarkOccupied(const Eigen::Vector3d& p_W);
  void Clear();

  std::vector<OccupiedCell> OccupiedCells() const;
  int occupied_leaves() const;
  // Whether p_W is in an occupied cell (unknown counts as free).
  bool IsOccupied(const Eigen::Vector3d& p_W) const;
  // Incremented by every change (Insert with points, MarkOccupied, Clear): a planner's
  // collision scene knows when to refresh.
  long revision() const { return revision_; }
  const OccupancyMapParams& params() const { return params_; }

  struct Tree;  // the OctoMap tree (implementation detail, shared with CollisionScene)
  const Tree& tree() const { return *tree_; }

 private:
  OccupancyMapParams params_;
  std::unique_ptr<Tree> tree_;
  long revision_ = 0;
};

}  // namespace marionette::planning
