#pragma once
// The haptics user study's trials [T 5.3, Table 5.4]: the haptic-bottle mission run `trials`
// times in each condition (A voice commands to a second person, B ring buttons, C buttons and
// haptic feedback); trial i uses seed first_seed + i in all three conditions (the same scene,
// the same simulated person), the conditions' order rotating from trial to trial as the
// thesis permuted it. Writes DIR/trials.csv, DIR/times.csv, DIR/summary.json, DIR/table.md (the
// thesis's Table 5.4 layout), the plot DIR/completion_times.png, and each trial's own output
// under DIR/C/trial-NN/.

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace marionette {

struct HapticsStudyOptions {
  std::filesystem::path out_dir;
  std::filesystem::path data_dir;
  int trials = 4;
  std::uint64_t first_seed = 1;
};

// Throws std::invalid_argument for trials outside 1..200. Returns the summary: trials,
// first_seed, conditions {A|B|C: {trials, successes, failures, completion_time_s {mean, std},
// last_two_completion_time_s {mean, std}, button_presses, haptic_messages_sent}}, table [{trial,
// seed, condition, completion_time_s, failures, success, failed_checks, button_presses,
// voice_commands, haptic_messages_sent}].
nlohmann::json RunHapticsStudy(const HapticsStudyOptions& options);

}  // namespace marionette
