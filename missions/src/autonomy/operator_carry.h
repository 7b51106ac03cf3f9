#pragma once
// The operator's carry of a bimanually held object, as the thesis's person does it for a long
// way [T 6.3.3]: optionally up to the carrying height first, then the base (left rope, driven
// directly) until the object is near the target, then the object itself (right rope, TPO
// Cartesian through the VTR split) until it is over the target; held still (a box held at two
// points swings about the grip axis), put down with the person nudging it over the target, let go.

#include <functional>
#include <limits>

#include "bimanual_grasp_phases.h"
#include "object_operator.h"

namespace marionette {

struct OperatorCarryPlan {
  Eigen::Vector3d carry_to = Eigen::Vector3d::Zero();  // where the object's centre goes (world)
  std::function<Eigen::Vector3d()> object;              // where the person sees the object's centre
  bool raise_first = false;                             // up to carry_to's height before going across
  double max_base_speed = std::numeric_limits<double>::infinity();  // the left rope's base command, m/s
  // The put-down ends (and the hands let go) once a hand is this low: into a deep container.
  double release_hand_z = -std::numeric_limits<double>::infinity();
  bool* carrying = nullptr;                 // set while the object is carried (for the caller's judging)
  Eigen::Vector3d* object_velocity = nullptr;  // the right rope's last command (for logs)
};

// Runs the phases on `grasp`'s rig; returns whether the last one completed.
bool OperatorCarry(BimanualGraspPhases* grasp, ObjectOperator* person, BimanualRig* rig,
                   const OperatorCarryPlan& plan);

}  // namespace marionette
