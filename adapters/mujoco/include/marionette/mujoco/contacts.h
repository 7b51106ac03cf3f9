#pragma once
// The one scan of MuJoCo's contact list that missions judge contacts with.
//
// A contact "touches" when it can carry force: dist < includemargin (margin − gap). Robot
// geoms carry a margin for collision avoidance with gap = margin, so MuJoCo also lists pairs
// that are merely near (proximity reports, dist >= includemargin); those are not touches.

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

}  // namespace marionette
