#include "marionette/mujoco/proximity.h"

#include <algorithm>

namespace marionette {

namespace {

enum class PairKind { kSelf, kObstacle };

void Collect(const mjModel* m, const mjData* d, int root_body, double activation, PairKind kind,
             std::vector<ProximityPair>* out) {
  const std::size_t first = out->size();  // pairs already there (another kind) stay untouched
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist >= activation) continue;
    int g1 = c.geom1, g2 = c.geom2;
    int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
    const bool robot1 = m->body_rootid[b1] == root_body, robot2 = m->body_rootid[b2] == root_body;
    bool flip = false;
    if (kind == PairKind::kSelf) {
      if (!robot1 || !robot2) continue;
    } else {
      // Robot geom first, obstacle (welded to the world) second.
      if (robot1 == robot2) continue;
      flip = robot2;
      const int robot_geom = flip ? g2 : g1, other_body = flip ? b1 : b2;
      if (m->body_weldid[other_body] != 0 || m->geom_margin[robot_geom] < activation) continue;
    }
    if (flip) {
      std::swap(g1, g2);
      std::swap(b1, b2);
    }
    const double sign = flip ? -1.0 : 1.0;  // MuJoCo's normal points from geom1 to geom2
    // One pair per body pair: the closest (MuJoCo may report several contact points).
    bool merged = false;
    for (auto it = out->begin() + static_cast<std::ptrdiff_t>(first); it != out->end(); ++it) {
      ProximityPair& q = *it;
      if ((q.body_a == b1 && q.body_b == b2) || (q.body_a == b2 && q.body_b == b1)) {
        merged = true;
        if (c.dist < q.distance) {
          const Eigen::Vector3d n = sign * Eigen::Vector3d(c.frame[0], c.frame[1], c.frame[2]);
          const Eigen::Vector3d mid(c.pos[0], c.pos[1], c.pos[2]);
          const bool same = q.body_a == b1;
          q.n_ab = same ? n : Eigen::Vector3d(-n);
          q.p_a = same ? Eigen::Vector3d(mid - 0.5 * c.dist * n) : Eigen::Vector3d(mid + 0.5 * c.dist * n);
          q.p_b = same ? Eigen::Vector3d(mid + 0.5 * c.dist * n) : Eigen::Vector3d(mid - 0.5 * c.dist * n);
          q.distance = c.dist;
        }
        break;
      }
    }
    if (merged) continue;
    ProximityPair p;
    p.body_a = b1;
    p.body_b = b2;
    p.n_ab = sign * Eigen::Vector3d(c.frame[0], c.frame[1], c.frame[2]);
    const Eigen::Vector3d mid(c.pos[0], c.pos[1], c.pos[2]);
    p.p_a = mid - 0.5 * c.dist * p.n_ab;
    p.p_b = mid + 0.5 * c.dist * p.n_ab;
    p.distance = c.dist;
    out->push_back(p);
  }
  // Closest first (among the pairs added here), so a caller with limited room keeps the most
  // urgent pairs.
  std::sort(out->begin() + static_cast<std::ptrdiff_t>(first), out->end(), [](const ProximityPair& a, const ProximityPair& b) { return a.distance < b.distance; });
}

}  // namespace

void CollectSelfProximity(const mjModel* m, const mjData* d, int root_body, double activation,
                          std::vector<ProximityPair>* out) {
  Collect(m, d, root_body, activation, PairKind::kSelf, out);
}

void CollectObstacleProximity(const mjModel* m, const mjData* d, int root_body, double activation,
                              std::vector<ProximityPair>* out) {
  Collect(m, d, root_body, activation, PairKind::kObstacle, out);
}

}  // namespace marionette
