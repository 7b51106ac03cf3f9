#pragma once
// Near pairs of geoms reported by MuJoCo's collision detection, for collision avoidance.
//
// MuJoCo lists a geom pair as a contact when it is closer than the pair's margin; with
// gap = margin the contact exerts no force until the geoms touch, so a margin on the robot's
// collision geoms turns the contact list into a proximity query (distances computed by
// MuJoCo on the robot's geometry at the current configuration).

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace marionette {

struct ProximityPair {
  int body_a = -1, body_b = -1;        // MuJoCo bodies
  Eigen::Vector3d p_a, p_b;            // closest points on each, world frame
  Eigen::Vector3d n_ab;                // unit normal from a to b
  double distance = 0.0;               // m, negative when penetrating
};

// Pairs of bodies in the subtree of `root_body` (self-proximity) with geoms closer than
// `activation`: one entry per body pair (its closest points). Appends to `out` (caller
// clears) the new entries sorted closest first, leaving the entries already there untouched
// and in place; no allocation once `out` has capacity.
void CollectSelfProximity(const mjModel* m, const mjData* d, int root_body, double activation,
                          std::vector<ProximityPair>* out);

// Pairs of a robot body (subtree of `root_body`) and a static obstacle (a body welded to the
// world) closer than `activation`, counting only robot geoms whose margin reaches
// `activation` — tool geoms with small margins (gripper jaws) may touch the world on purpose.
// body_b is the obstacle body. Same conventions as CollectSelfProximity.
void CollectObstacleProximity(const mjModel* m, const mjData* d, int root_body, double activation,
                              std::vector<ProximityPair>* out);

}  // namespace marionette
