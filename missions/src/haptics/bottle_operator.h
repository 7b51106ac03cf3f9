#pragma once
// The simulated operator's side of haptic-bottle [T 5.3], phase by phase, as the thesis tells
// the task: pick the bottle with the right gripper (behind it, jaws round it, close, the grasp
// felt or seen, lift), the left rope to the base, round the crate to the box, the bottle into
// the box (over its centre, down until it stands on the floor, open, the jaws off it, the arm
// up), on to the button, the left rope back to the hand, press. The four extra inputs go
// through `ops` (the condition's channel); the operator acts on what `ops` was given to
// observe every cycle.

#include <vector>

#include "bottle_scene.h"
#include "marionette/missions/operator_commands.h"
#include "marionette/missions/tpo_rig.h"

namespace marionette {

// Plays the task to its end (or until a phase times out, or the bottle is seen falling).
// Returns whether every phase completed. `extra` are the mission's columns (RunPhase).
bool PlayBottleOperator(TpoRig* rig, const BottleScene& scene, OperatorCommands* ops, std::vector<double>* extra);

}  // namespace marionette
