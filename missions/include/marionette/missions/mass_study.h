#pragma once
// The thesis's mass-estimation study [T 6.4.2]: the mass-estimation mission repeated over trials
// at several initial grasp forces (five each at 45, 40 and 35 N by default), each trial a fresh
// seed (block placement, sensor noise and bias). Writes DIR/trials.csv, DIR/summary.json, the
// plots DIR/mass_errors.png and DIR/mass_errors_by_force.png, and each trial's own output
// under DIR/trial-NN/.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace marionette {

struct MassStudyOptions {
  std::filesystem::path out_dir;
  std::filesystem::path data_dir;
  int trials = 15;
  std::vector<double> initial_forces_n = {45.0, 40.0, 35.0};  // trials split evenly, in this order
  double mass_kg = 1.958;
  double model_mass_error = 0.0;   // the estimators' link-mass error (mission --model-mass-error)
  std::uint64_t first_seed = 1;
};

// Throws std::invalid_argument for bad options (trials < 1, no forces, a mass outside 0.5..4).
// Returns the summary: mass_true_kg, trials, successes, mean_error_kg, std_error_kg,
// mean_abs_error_kg, mean_abs_error_ratio, max_abs_error_kg, per_force [{initial_force_n,
// trials, mean_error_kg, std_error_kg}], model_mass_error, table [{trial, seed, initial_force_n,
// mass_estimate_kg, mass_error_kg, success, failed_checks}].
nlohmann::json RunMassStudy(const MassStudyOptions& options);

}  // namespace marionette
