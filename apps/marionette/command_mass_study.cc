// `marionette mass-study`: the thesis's mass-estimation trials (wiring only).

#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/missions/mass_study.h"

namespace marionette::cli {

int RunMassStudyCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--trials", "--out", "--forces", "--mass", "--model-mass-error", "--seed", "--data"}, {});
  if (args.help || !args.Has("--out")) {
    std::cout << R"(usage: marionette mass-study --out DIR [--trials 15] [--forces 45,40,35] [--mass 1.958]
                             [--model-mass-error F] [--seed FIRST] [--data DIR]

The thesis's mass-estimation study (§6.4.2): the mass-estimation mission over --trials trials,
split evenly over the initial grasp forces (five each at 45, 40, 35 N by default), trial i on
seed FIRST+i (block placement, sensor noise and bias). --model-mass-error F runs the estimators
on a model whose link masses are off by up to +-F. Writes DIR/summary.json (mean, std, mean
absolute error and its ratio to the mass, per force), DIR/trials.csv, DIR/mass_errors.png,
DIR/mass_errors_by_force.png and every trial's own report under DIR/trial-NN/.
)";
    return args.help ? 0 : 2;
  }
  MassStudyOptions o;
  o.out_dir = args.Get("--out");
  o.data_dir = ResolveDataDir(args.Get("--data"));
  o.trials = static_cast<int>(args.GetInt("--trials", 15));
  if (args.Has("--forces")) o.initial_forces_n = ParseNumberList("--forces", args.Get("--forces"));
  for (double f : o.initial_forces_n)
    if (!(f >= 10.0 && f <= 150.0)) throw std::invalid_argument("--forces: each force must be in [10, 150] N");
  o.mass_kg = args.GetDouble("--mass", o.mass_kg);
  o.model_mass_error = args.GetDouble("--model-mass-error", 0.0);
  if (!(o.model_mass_error >= 0.0 && o.model_mass_error <= 0.2))
    throw std::invalid_argument("--model-mass-error: expected a fraction in [0, 0.2]");
  o.first_seed = args.GetSeed();
  nlohmann::json summary = RunMassStudy(o);
  summary.erase("table");
  std::cout << summary.dump(2) << "\n";
  return summary.value("successes", 0) == o.trials ? 0 : 3;
}

}  // namespace marionette::cli
