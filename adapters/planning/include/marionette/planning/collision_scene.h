#pragma once
// CollisionScene: is an arm configuration collision-free? FCL (the collision library MoveIt
// uses) over the arm's capsules (one or more per link, from the robot's collision geoms), the
// fixed restricted boxes (around the user, the table, ...) and the occupancy map's cells.
//
// A configuration is valid when it is within the joint limits and
//   - no arm capsule (inflated by `padding_m`) touches a restricted box or an occupied cell;
//   - no two capsules of links that may collide touch (self-collision). Pairs of links at most
//     two joints apart (a link, its parent and grandparent: they touch by construction at the
//     joints) and pairs touching in every `reference_configurations` entry are never checked —
//     MoveIt's "adjacent" and "default" disabled pairs, computed here from the model.
//
// Capsules on links no joint moves (the arm's base, bolted to the table) are never checked
// against the environment.
// Two configurations (`fast`):
//   - false: plain FCL. Every capsule against every box, the whole octree (fcl::OcTree) and
//     every enabled pair, each query through fcl::collide. The benchmark's baseline.
//   - true (default): the same FCL queries, but occupied cells inside a restricted box are
//     dropped from the octree (the box already forbids them: the table top seen by the camera is
//     thousands of such cells), a capsule skips the octree and boxes whose bounds it does not
//     overlap, and the query that failed last is asked first.
// Both give the same answer (a test checks it on random configurations).
// Refresh() picks up a changed OccupancyMap. Not thread-safe (one scene per planning thread).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/core/laser/robot_body_filter.h"
#include "marionette/planning/occupancy_map.h"

namespace marionette::planning {

struct RestrictedBox {
  std::string name;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // box centre and axes in the world
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();     // > 0 on every axis
};

struct CollisionSceneParams {
  double padding_m = 0.01;  // safety margin added to every capsule radius
  std::vector<RestrictedBox> boxes;
  std::vector<Eigen::VectorXd> reference_configurations;  // num_q each; empty: q = 0 only
  bool fast = true;
};

class CollisionScene {
 public:
  // `capsules` on model links (the robot's collision geoms); `map` may be null (no octree) and
  // must outlive the scene. Throws std::invalid_argument for a capsule on an unknown link, a
  // negative radius or padding, a box without a positive size, a reference configuration of the
  // wrong size.
  CollisionScene(const KinematicModel& model, std::vector<BodyCapsule> capsules, const CollisionSceneParams& params,
                 const OccupancyMap* map = nullptr);
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  // Rebuilds the octree from the map when its revision changed; true when it did.
  bool Refresh();
  // q: num_q model configuration.
  bool IsValid(const Eigen::VectorXd& q) const;
  // What makes q invalid ("link 'forearm_link' in box 'user'", "self: a vs b", "joint ... limit",
  // "link ... in an occupied cell"), "" when valid.
  std::string Explain(const Eigen::VectorXd& q) const;

  long checks() const { return checks_; }
  void ResetChecks() { checks_ = 0; }
  int enabled_self_pairs() const;
  int octree_cells() const { return octree_cells_; }  // cells the octree holds for collision
  const KinematicModel& model() const { return model_; }
  const CollisionSceneParams& params() const { return params_; }

 private:
  struct Impl;
  const KinematicModel& model_;
  CollisionSceneParams params_;
  const OccupancyMap* map_;
  std::unique_ptr<Impl> impl_;
  mutable long checks_ = 0;
  long map_revision_ = -1;
  int octree_cells_ = 0;
};

}  // namespace marionette::planning
