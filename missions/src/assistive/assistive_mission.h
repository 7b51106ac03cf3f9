#pragma once
// What every assistive mission shares around its own scene and checks: the --user flag, the
// rig set up for that user's head, the arm at home, the object columns in the time series, and
// the summary with the assistive fields, the steps and what the user did.
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../humans/assistive_user.h"
#include "assistive_plots.h"
#include "assistive_rig.h"
#include "table_objects.h"
#include "user_phases.h"

namespace marionette {

inline const MissionFlag kUserFlag{"--user", true, "N  simulated user 1..4 (default 1)"};

// --user as a whole number 1..4 (default 1); throws std::invalid_argument naming the flag.
inline int UserFlag(const MissionOptions& options) {
  const double v = FlagNumber(options, "--user", 1, 1, 4, "user");
  if (v != std::floor(v)) throw std::invalid_argument("--user " + options.flags.at("--user") + ": expected 1, 2, 3 or 4");
  return static_cast<int>(v);
}

// The rig for `user` in `world` (data/worlds/...), the arm at home, the time series logging
// the position of `object` (a body) as <object>_x, _y, _z. Call Start() after placing the scene.
struct AssistiveSession {
  // `rig_params`: the task's rig settings (the user's habits are set here).
  AssistiveSession(const MissionOptions& options, const std::string& world, const std::string& object_body,
                   AssistiveRigParams params = {})
      : user_id(UserFlag(options)), habits(AssistiveUserHabits::ForUser(user_id, options.seed)), object(object_body) {
    params.pointer.tremor_rms_rad = habits.tremor_rms_rad;
    params.pointer.sweep_speed_m_s = habits.sweep_speed_m_s;
    rig = std::make_unique<AssistiveRig>(options, options.data_dir / "worlds" / world, params);
    rig->robot().SetJointPositions(rig->robot().config().Posture("home"));
    user = std::make_unique<AssistiveUser>(rig.get(), habits, options.seed);
  }
  Simulation& sim() { return rig->robot().sim(); }
  // The scene is placed: the recorder starts, objects settle for 0.3 s. `more_bodies` are logged
  // after the object, the same way.
  void Start(const std::vector<std::string>& more_bodies = {}) {
    sim().Forward();
    std::vector<std::string> names{object};
    names.insert(names.end(), more_bodies.begin(), more_bodies.end());
    std::vector<int> bodies;
    std::vector<std::string> columns;
    for (const std::string& name : names) {
      bodies.push_back(sim().BodyId(name));
      for (const char* axis : {"_x", "_y", "_z"}) columns.push_back(name + axis);
    }
    rig->Start(columns);
    rig->SetExtraColumns([this, bodies] {
      std::vector<double> values;
      for (const int body : bodies) {
        const Eigen::Vector3d p = BodyPosition(sim(), body);
        values.insert(values.end(), {p.x(), p.y(), p.z()});
      }
      return values;
    });
    rig->RunUntil(0.3, {});
    start_s = rig->time();
  }
  // Runs the steps, then the mission's checks (`judge`, which may add summary fields), and
  // writes the outputs.
  nlohmann::json Finish(const Mission& mission, const MissionOptions& options, const std::vector<UserPhase>& steps,
                        const std::function<void(MissionChecks*, nlohmann::json*)>& judge) {
    UserPhases run;
    run.Run(steps, [this] { return rig->time(); });
    const double completion = rig->time() - start_s;
    MissionChecks checks;
    nlohmann::json extra = nlohmann::json::object();
    judge(&checks, &extra);
    checks.AddAtLeast("user_never_touched", rig->min_user_clearance(), 1e-9, "m clearance");
    run.AddCheck(&checks, steps.size());
    nlohmann::json summary = rig->recorder().Summary(mission, checks);
    rig->AddAssistiveSummary(&summary);
    summary["user"] = user_id;
    summary["completion_time_s"] = completion;
    summary["phases"] = run.ToJson();
    summary["user_actions"] = user->log();
    summary["habits"] = {{"tremor_rms_rad", habits.tremor_rms_rad},
                         {"reaction_s", habits.reaction_s},
                         {"transport", habits.transport_by_pointing ? "pointing" : "keyboard"}};
    for (const auto& [key, value] : extra.items()) summary[key] = value;
    rig->SaveCameraImage(options.out_dir / "camera.png");
    return rig->recorder().Finish(summary, AssistivePlots(*rig, object));
  }

  int user_id;
  AssistiveUserHabits habits;
  std::string object;
  std::unique_ptr<AssistiveRig> rig;
  std::unique_ptr<AssistiveUser> user;
  double start_s = 0.0;
};

}  // namespace marionette
