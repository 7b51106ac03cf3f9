#pragma once
// The steps a user takes to pick an object up and put it somewhere with the assistive interface
// (thesis §8.3.3, the pick-and-place experiments): a dwell on the object, the keyboard to align
// the gripper's yaw (for objects that have one), open, centre, lower, close, lift; carry to the
// destination by a dwell on it or by the keyboard (the user's habit), lower, release, withdraw.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../humans/assistive_user.h"
#include "assistive_rig.h"
#include "user_phases.h"

namespace marionette {

struct PickPlaceTask {
  std::string object = "block";                 // in step names
  std::function<Eigen::Vector3d()> centre_W;    // the object's centre (what the user sees)
  double half_height = 0.04;                    // centre to top and bottom
  std::function<double()> yaw;                  // the object's yaw (empty: round, nothing to align)
  double yaw_period = M_PI / 2;
  double grasp_below_centre = 0.02;             // the tip goes this far below the centre (negative: above)
  double lower_tolerance_m = 0.008;             // how exactly the user lowers the tip there
  // The point in the tool frame the user lines up over the object (empty: the gap's centre,
  // AssistiveRig::GapCentre).
  std::optional<Eigen::Vector3d> line_up_T;
  std::string destination = "the container";
  std::function<Eigen::Vector3d()> drop_W;      // where the object's bottom should end up (floor centre)
  double release_clearance = 0.015;             // the object's bottom this far over drop_W when released
};

// The grasp: dwell, align, open, centre, lower, close.
inline std::vector<UserPhase> GraspSteps(AssistiveRig& rig, AssistiveUser& user, const PickPlaceTask& task) {
  const PickPlaceTask t = task;
  std::vector<UserPhase> steps;
  steps.push_back({"look at the " + t.object + " (dwell)", [&rig, &user, t] {
                     user.Rest(1.0);
                     return user.PointAt(t.centre_W() + Eigen::Vector3d(0, 0, t.half_height));
                   }});
  if (t.yaw)
    steps.push_back({"align the gripper's yaw (keyboard)", [&user, t] {
                       user.MaybeLookAway();
                       return user.AlignYaw(t.yaw(), t.yaw_period);
                     }});
  steps.push_back({"open the gripper", [&user] { return user.Gripper(true); }});
  steps.push_back({"centre the jaws over the " + t.object, [&rig, &user, t] {
                     return user.CentreOver(t.centre_W().head<2>(),
                                            [&rig, t] { return t.line_up_T ? rig.ToolPoint(*t.line_up_T) : rig.GapCentre(); });
                   }});
  steps.push_back({"lower around the " + t.object,
                   [&user, t] { return user.MoveTipTo(t.centre_W().z() - t.grasp_below_centre, t.lower_tolerance_m); }});
  steps.push_back({"close on the " + t.object, [&user] { return user.Gripper(false); }});
  return steps;
}

// Carrying a held object over `to_W` (the user watches `object_W`, what they line up over it):
// by a dwell on the place first (the user's habit), then the keyboard; they give up when it is
// no longer in the jaws.
inline UserPhase CarryStep(AssistiveUser& user, const std::string& name, std::function<Eigen::Vector3d()> to_W,
                           std::function<Eigen::Vector3d()> object_W, std::function<bool()> in_jaws) {
  return {name, [&user, to_W, object_W, in_jaws] {
            if (!in_jaws()) return false;
            if (user.habits().transport_by_pointing) user.PointAt(to_W());
            return in_jaws() && user.CentreOver(to_W().head<2>(), object_W, in_jaws);
          }};
}

// The grasp, then lift, carry, lower, release, withdraw.
inline std::vector<UserPhase> PickPlaceSteps(AssistiveRig& rig, AssistiveUser& user, const PickPlaceTask& task) {
  const PickPlaceTask t = task;
  std::vector<UserPhase> steps = GraspSteps(rig, user, task);
  steps.push_back({"lift", [&rig, &user, t] {
                     user.MaybeLookAway();
                     const auto in_jaws = [&rig, t] { return (t.centre_W() - rig.GapCentre()).norm() < 0.06; };
                     return user.MoveTipTo(rig.TipPosition().z() + 0.12, 0.015, in_jaws) && in_jaws();
                   }});
  // They watch that the object comes along: one that slipped out of the jaws ends the task.
  const auto in_jaws = [&rig, t] { return (t.centre_W() - rig.GapCentre()).norm() < 0.06; };
  steps.push_back(CarryStep(user, "carry to " + t.destination, t.drop_W, t.centre_W, in_jaws));
  // Already there: over the destination and down to it (it slipped or settled the last bit).
  const auto arrived = [t] {
    return (t.centre_W() - t.drop_W()).head<2>().norm() < 0.03 &&
           t.centre_W().z() - t.half_height < t.drop_W().z() + t.release_clearance + 0.01;
  };
  steps.push_back({"lower into " + t.destination, [&rig, &user, t, in_jaws, arrived] {
                     if (!in_jaws()) return arrived();
                     // They watch the object: its bottom just over the destination.
                     const double bottom = t.centre_W().z() - t.half_height;
                     const bool lowered =
                         user.MoveTipTo(rig.TipPosition().z() + t.drop_W().z() + t.release_clearance - bottom, 0.01, in_jaws);
                     return lowered || arrived();
                   }});
  steps.push_back({"release", [&user] { return user.Gripper(true); }});
  steps.push_back({"withdraw", [&rig, &user] {
                     const bool ok = user.MoveTipTo(rig.TipPosition().z() + 0.08, 0.02);
                     user.Rest(2.0);
                     return ok;
                   }});
  return steps;
}

}  // namespace marionette
