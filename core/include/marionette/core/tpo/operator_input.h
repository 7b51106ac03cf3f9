#pragma once
// What a TPO operator sends: wrist poses (one tracker per wrist, ~100 Hz) and events
// (activation, reference reset, control-point switch, feature toggles, teaching).
//
// Poses are ^O T_i: tracker frame i in the tracker's own origin frame O (metres). Times are
// seconds on the controller's clock.

#include <string>

#include "marionette/core/kinematics/rigid_transform.h"

namespace marionette {

enum class InputSide { kLeft = 0, kRight = 1 };
inline constexpr int kNumInputs = 2;
inline int Index(InputSide side) { return static_cast<int>(side); }
inline const char* ToString(InputSide side) { return side == InputSide::kLeft ? "left" : "right"; }

struct WristPoseSample {
  double t = 0.0;
  InputSide side = InputSide::kLeft;
  RigidTransform X_OI;  // tracker pose in its origin frame
};

enum class OperatorEventType {
  kActivate,         // start applying this input's force (the reference is set at activation)
  kDeactivate,       // stop (force drawn yellow, zero effect)
  kResetReference,   // the current wrist pose becomes the zero-force reference
  kSetControlPoint,  // move this input's rope to `control_point`
  kMirror,           // Mirroring Motion on/off (`enabled`)
  kBlocking,         // Blocking Link on/off (`enabled`)
  kRecordPose,       // teaching: record the current end-effector pose of this input's control point
  kReplay,           // teaching: replay the recorded poses autonomously
};

struct OperatorEvent {
  double t = 0.0;
  InputSide side = InputSide::kLeft;
  OperatorEventType type = OperatorEventType::kActivate;
  std::string control_point;  // kSetControlPoint
  bool enabled = false;       // kMirror, kBlocking
};

}  // namespace marionette
