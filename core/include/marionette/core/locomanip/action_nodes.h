#pragma once
// The laser-guided interface's behavior-tree leaves (thesis §7.4), for our BT engine and so for
// BehaviorTree.CPP v4 XML edited in Groot2.
//
// Action modules, one node type per capability — LeftArm, RightArm, BasePlanar, BaseYaw, Squat,
// Gaze, LeftGripper, RightGripper — with the thesis' ports (all text, as in the XML):
//   command_mode Track|Reach, linear_mode / angular_mode Set|Keep|None, goal_frame,
//   final_goal_distance "x;y;z" (m), final_ref_orientation "roll;pitch;yaw" or "w;x;y;z",
//   linear_error_norm (m), angular_error_norm (rad).
// OnStart submits the request to the CapabilityController (FAILURE when it is refused: bad
// port text, both modes None, unknown frame); RUNNING until the controller reports success
// (SUCCESS) or a failure/abort (FAILURE); on halt the request is aborted and the capability
// stops in the same cycle.
//
// Conditions on where the goal is, in the robot base frame (from the controller's last cycle):
//   IsGoalInArmXYRange goal_frame, x_range "min;max", y_range "min;max"
//   IsGoalInArmZRange  goal_frame, z_range "min;max", reference base|squat (squat: the height is
//                      measured from the squat frame, so that squatting brings a goal into range)
//   IsGoalInFront      goal_frame, offset (rad), yaw_error (rad): |atan2(y, x) − offset| <= yaw_error
// FAILURE also when the goal is unavailable (spot lost).
//   UserRequesting     request: SUCCESS when the root blackboard entry `user_request` (text, written
//                      by the operator side: scripted, keyboard or network) equals `request`;
//                      request "any" (the default): SUCCESS for any request except "stop" and "none" (the
//                      top-level tree's gate: "stop" halts whatever runs).

#include "marionette/core/bt/factory.h"
#include "marionette/core/locomanip/capability_controller.h"

namespace marionette::locomanip {

// Registers every node above; `controller` must outlive the trees built from `factory`.
void RegisterLocomanipNodes(bt::Factory& factory, CapabilityController& controller);

}  // namespace marionette::locomanip
