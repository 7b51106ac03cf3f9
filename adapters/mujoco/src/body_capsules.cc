#include "marionette/mujoco/body_capsules.h"

#include <cmath>

#include <Eigen/Geometry>

namespace marionette {
namespace {

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == root) return true;
  return body == root;
}

}  // namespace

std::vector<BodyCapsule> BodyCapsules(const mjModel* m, const KinematicModel& model, int root_body) {
  std::vector<BodyCapsule> capsules;
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (!InSubtree(m, body, root_body) || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, body);
    const int link = name ? model.FindLink(name) : -1;
    if (link < 0) continue;
    const Eigen::Vector3d pos(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
    const mjtNum* qg = m->geom_quat + 4 * g;
    const Eigen::Matrix3d R = Eigen::Quaterniond(qg[0], qg[1], qg[2], qg[3]).normalized().toRotationMatrix();
    const mjtNum* size = m->geom_size + 3 * g;
    BodyCapsule c;
    c.link = link;
    c.a_L = c.b_L = pos;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE: c.radius = size[0]; break;
      case mjGEOM_CAPSULE:
      case mjGEOM_CYLINDER:
        c.radius = size[0];
        c.a_L = pos - size[1] * R.col(2);
        c.b_L = pos + size[1] * R.col(2);
        break;
      case mjGEOM_BOX: {
        int longest = 0;
        for (int k = 1; k < 3; ++k)
          if (size[k] > size[longest]) longest = k;
        // The cross-section's corners lie on the radius; the segment spans the whole length.
        c.radius = std::hypot(size[(longest + 1) % 3], size[(longest + 2) % 3]);
        c.a_L = pos - size[longest] * R.col(longest);
        c.b_L = pos + size[longest] * R.col(longest);
        break;
      }
      default: c.radius = m->geom_rbound[g]; break;
    }
    capsules.push_back(c);
  }
  return capsules;
}

}  // namespace marionette
