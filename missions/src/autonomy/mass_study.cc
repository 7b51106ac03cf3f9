#include "marionette/missions/mass_study.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "marionette/core/study/questionnaire.h"
#include "marionette/missions/mission.h"
#include "marionette/report/plot.h"

namespace marionette {
namespace {

using study::Stat;
using study::Summarise;

std::string Number(double v) {
  std::ostringstream o;
  o << std::setprecision(10) << v;
  return o.str();
}

}  // namespace

nlohmann::json RunMassStudy(const MassStudyOptions& o) {
  if (o.trials < 1 || o.trials > 1000) throw std::invalid_argument("mass-study: --trials must be 1..1000");
  if (o.initial_forces_n.empty()) throw std::invalid_argument("mass-study: --forces needs at least one force");
  if (!(o.mass_kg >= 0.5 && o.mass_kg <= 4.0)) throw std::invalid_argument("mass-study: --mass must be in [0.5, 4] kg");
  std::filesystem::create_directories(o.out_dir);
  Mission& mission = FindMission("mass-estimation");
  nlohmann::json table = nlohmann::json::array();
  std::vector<double> errors;
  std::vector<std::vector<double>> by_force(o.initial_forces_n.size());
  int successes = 0;
  std::ofstream csv(o.out_dir / "trials.csv");
  csv << "trial,seed,initial_force_n,mass_estimate_kg,mass_error_kg,success\n";
  for (int t = 0; t < o.trials; ++t) {
    const std::size_t group = static_cast<std::size_t>(t) * o.initial_forces_n.size() / static_cast<std::size_t>(o.trials);
    const double force = o.initial_forces_n[group];
    MissionOptions run;
    run.data_dir = o.data_dir;
    run.seed = o.first_seed + static_cast<std::uint64_t>(t);
    char name[32];
    std::snprintf(name, sizeof(name), "trial-%02d", t + 1);
    run.out_dir = o.out_dir / name;
    run.flags = {{"--mass", Number(o.mass_kg)}, {"--initial-force", Number(force)}};
    if (o.model_mass_error > 0) run.flags["--model-mass-error"] = Number(o.model_mass_error);
    const nlohmann::json s = mission.Run(run);
    const double estimate = s.value("mass_estimate_kg", 0.0), error = s.value("mass_error_kg", 0.0);
    const bool ok = s.value("success", false);
    successes += ok;
    errors.push_back(error);
    by_force[group].push_back(error);
    table.push_back({{"trial", t + 1}, {"seed", run.seed}, {"initial_force_n", force}, {"mass_estimate_kg", estimate},
                     {"mass_error_kg", error}, {"success", ok}, {"failed_checks", s.value("failed_checks", nlohmann::json::array())}});
    csv << t + 1 << "," << run.seed << "," << Number(force) << "," << Number(estimate) << "," << Number(error) << ","
        << (ok ? 1 : 0) << "\n";
  }
  csv.close();
  const Stat all = Summarise(errors);
  double mean_abs = 0.0, max_abs = 0.0;
  for (double e : errors) {
    mean_abs += std::abs(e) / static_cast<double>(errors.size());
    max_abs = std::max(max_abs, std::abs(e));
  }
  nlohmann::json per_force = nlohmann::json::array();
  std::ofstream force_csv(o.out_dir / "per_force.csv");
  force_csv << "initial_force_n,mean_error_kg,mean_plus_std,mean_minus_std\n";
  for (std::size_t g = 0; g < o.initial_forces_n.size(); ++g) {
    const Stat s = Summarise(by_force[g]);
    per_force.push_back({{"initial_force_n", o.initial_forces_n[g]}, {"trials", by_force[g].size()},
                         {"mean_error_kg", s.mean}, {"std_error_kg", s.std}});
    force_csv << Number(o.initial_forces_n[g]) << "," << Number(s.mean) << "," << Number(s.mean + s.std) << ","
              << Number(s.mean - s.std) << "\n";
  }
  force_csv.close();
  nlohmann::json summary = {{"mass_true_kg", o.mass_kg},
                            {"trials", o.trials},
                            {"successes", successes},
                            {"mean_error_kg", all.mean},
                            {"std_error_kg", all.std},
                            {"mean_abs_error_kg", mean_abs},
                            {"mean_abs_error_ratio", mean_abs / o.mass_kg},
                            {"max_abs_error_kg", max_abs},
                            {"model_mass_error", o.model_mass_error},
                            {"per_force", per_force},
                            {"table", table}};
  std::ofstream(o.out_dir / "summary.json") << summary.dump(2) << "\n";
  // The thesis's two plots: each trial's error (bands per initial force), and mean +- std per force.
  PlotSpec trials;
  trials.title = "Mass estimation error per trial (true mass " + Number(o.mass_kg) + " kg)";
  trials.x_label = "trial";
  trials.y_label = "error [kg]";
  trials.x_column = "trial";
  trials.series = {{"mass_error_kg", "estimate - true"}};
  trials.lines = {{all.mean, "mean over all trials", "#7b2cbf"}, {0.0, "", "#909090"}};
  for (std::size_t g = 0, t0 = 0; g < o.initial_forces_n.size(); ++g) {
    const std::size_t n = by_force[g].size();
    if (n == 0) continue;
    trials.intervals.push_back({static_cast<double>(t0) + 0.5, static_cast<double>(t0 + n) + 0.5,
                                "initial force " + Number(o.initial_forces_n[g]) + " N", "", 0.18});
    t0 += n;
  }
  WritePlotPng(o.out_dir / "trials.csv", trials, o.out_dir / "mass_errors.png");
  PlotSpec forces;
  forces.title = "Mass estimation error per initial grasp force: mean and mean +- std";
  forces.x_label = "initial grasp force [N]";
  forces.y_label = "error [kg]";
  forces.x_column = "initial_force_n";
  forces.series = {{"mean_error_kg", "mean"}, {"mean_plus_std", "mean + std", true}, {"mean_minus_std", "mean - std", true}};
  forces.lines = {{all.mean, "mean over all trials", "#7b2cbf"}};
  WritePlotPng(o.out_dir / "per_force.csv", forces, o.out_dir / "mass_errors_by_force.png");
  return summary;
}

}  // namespace marionette
