#pragma once
// A free body's motion as the missions judge "at rest".

#include <algorithm>
#include <cmath>

#include <mujoco/mujoco.h>

namespace marionette {

// The largest of a free joint's six velocity components (linear m/s and angular rad/s alike):
// below a few hundredths, the body is at rest. `joint` must be a free joint.
inline double FreeBodySpeed(const mjModel* m, const mjData* d, int joint) {
  double speed = 0.0;
  for (int i = 0; i < 6; ++i) speed = std::max(speed, std::abs(d->qvel[m->jnt_dofadr[joint] + i]));
  return speed;
}

}  // namespace marionette
