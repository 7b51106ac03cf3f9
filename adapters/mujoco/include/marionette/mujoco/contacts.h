#pragma once
// The one scan of MuJoCo's contact list that missions judge contacts with.
//
// A contact "touches" when it can carry force: dist < includemargin (margin − gap). Robot
// geoms carry a margin for collision avoidance with gap = margin, so MuJoCo also lists pairs
// that are merely near (proximity reports, dist >= includemargin); those are not touches.

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace marionette {

inline bool IsTouching(const mjContact& c) { return c.dist < c.includemargin; }

// Number of touching contacts whose two bodies satisfy `pair(body1, body2)` (bodies of geom1,
// geom2, in MuJoCo's order). No allocation.
template <class BodyPairPredicate>
int CountTouchingContacts(const mjModel* m, const mjData* d, BodyPairPredicate&& pair) {
  int count = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!IsTouching(c)) continue;
    if (pair(m->geom_bodyid[c.geom1], m->geom_bodyid[c.geom2])) ++count;
  }
  return count;
}

// Whether `body` lies in the subtree rooted at `root` (itself included).
inline bool InSubtree(const mjModel* m, int body, int root) {
  for (; body > 0; body = m->body_parentid[body])
    if (body == root) return true;
  return body == root;
}

// Total force (world frame, N) that `body` exerts through touching contacts on the bodies of
// the subtree rooted at `subtree_root` (e.g. an object on a robot hand). For judging and tests:
// it is simulator truth. No allocation.
inline Eigen::Vector3d ContactForceOn(const mjModel* m, const mjData* d, int body, int subtree_root) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!IsTouching(c)) continue;
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    double sign = 0.0;  // mj_contactForce: the force geom1 exerts on geom2, in the contact frame
    if (b1 == body && InSubtree(m, b2, subtree_root)) sign = 1.0;
    if (b2 == body && InSubtree(m, b1, subtree_root)) sign = -1.0;
    if (sign == 0.0) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
    total += sign * frame.transpose() * Eigen::Vector3d(f[0], f[1], f[2]);
  }
  return total;
}

}  // namespace marionette
