#pragma once
// The wearable haptics mapping (core/haptics/haptic_feedback.h) from the `haptics:` section of
// a TPO config (tpo.yaml); without the section, the thesis's Tables 5.1 / 5.2. Validated at
// load: errors are "FILE:LINE: haptics.FIELD: what was expected".
//
//   haptics:
//     belts:                        # [arm][place]: what the squeeze follows and its full scale
//       right: {forearm: {source: virtual_force, full_scale_n: 40},
//               finger:  {source: gripper_force, full_scale_n: 30}}
//       left:  {forearm: {source: virtual_force, full_scale_n: 40},
//               finger:  {source: external_force, full_scale_n: 40, deadband_n: 2}}
//     buttons: {right: [force, gripper], left: [force, control_point]}   # B1, B2
//     moving_speed: 0.01            # m/s: the controlled part counts as moving above
//
// Sources: none, virtual_force, gripper_force, external_force. Actions: none, force, gripper,
// control_point. Arms or places left out keep the thesis's mapping.

#include <filesystem>

#include "marionette/core/haptics/haptic_feedback.h"

namespace marionette {

HapticMappingParams LoadHapticsConfig(const std::filesystem::path& tpo_yaml);

}  // namespace marionette
