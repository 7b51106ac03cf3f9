// `marionette missions` and `marionette run MISSION`.

#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/missions/mission.h"

namespace marionette::cli {

int RunMissionsCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {}, {"--json"});
  if (args.help) {
    std::cout << "usage: marionette missions [--json]\n\nLists the simulated missions `marionette run` plays.\n";
    return 0;
  }
  if (args.Has("--json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& m : AllMissions()) list.push_back({{"name", m->name()}, {"description", m->description()}});
    std::cout << list.dump(2) << "\n";
    return 0;
  }
  for (const auto& m : AllMissions()) std::cout << m->name() << "\t" << m->description() << "\n";
  return 0;
}

namespace {

// Every mission's own options, and the help lines that list them.
void MissionFlagSets(std::set<std::string>* with_value, std::set<std::string>* switches, std::string* help) {
  for (const auto& m : AllMissions())
    for (const MissionFlag& f : m->flags()) {
      (f.takes_value ? with_value : switches)->insert(f.name);
      *help += "  " + m->name() + ": " + f.name + " " + f.help + "\n";
    }
}

}  // namespace

int RunRunCommand(const std::vector<std::string>& argv) {
  std::set<std::string> with_value = {"--out", "--seed", "--data", "--world", "--operator", "--haptics", "--tree", "--detector"};
  std::set<std::string> switches = {"--video", "--viewer"};
  std::string mission_help;
  MissionFlagSets(&with_value, &switches, &mission_help);
  const Args args = Parse(argv, with_value, switches);
  if (args.help || args.positional.empty()) {
    std::cout << R"(usage: marionette run MISSION --out DIR [--seed S] [--video] [--viewer] [--operator F.csv|udp:PORT] [--world F] [--data DIR]
                      [--tree F.xml] [--detector nn|hsv]

Plays MISSION headless (faster than real time) and writes into DIR:
  summary.json     success (decided from the simulator state), timings, safety metrics and
                   mission metrics
  timeseries.csv   time series sampled every 10 ms
  *.png            plots
  report.html      everything on one page
  video.mp4        with --video: the scene camera at 30 fps (needs ffmpeg)
Options:
  --viewer    also show the simulation in a window, paced to real time (needs a display;
              space pauses, drag to orbit, C toggles the scene camera)
  --seed S    randomises the scene (targets, placements) within the experiment's area (default 1)
  --data DIR  robots/worlds directory (default: $MARIONETTE_DATA_DIR or the source tree's data/)
  --operator FILE.csv
              TPO missions: drive the robot from a recorded operator (CSV header
              t,source,x,y,z,qx,qy,qz,qw,event) instead of the simulated operator; bad rows
              are rejected and counted in summary.json (rejected_input_samples)
  --operator udp:PORT | udp:ADDRESS:PORT
              TPO missions: a live operator streaming the same rows over UDP (a phone, VR
              app, tracker bridge, or `marionette tpo stream FILE.csv`); the mission runs in
              real time, listening on ADDRESS (default 127.0.0.1; 0.0.0.0 for the network),
              and ends 10 s after the stream goes silent
  --haptics udp:HOST:PORT | left=udp:HOST:PORT,right=udp:HOST:PORT
              TPO missions: wearable haptics boards (docs/haptics-protocol.md, or
              `marionette haptics device`): belts squeeze with the forces, ring buttons toggle
              the forces, the gripper and the left rope's control point; summary adds
              haptic_messages_sent; the run goes on when no board answers
  --world F   use MJCF world F instead of the mission's own (it must hold the same named
              bodies, sites and cameras)
  --tree F.xml
              laser missions: run behavior tree F (BehaviorTree.CPP v4 XML, e.g. an edited copy
              of data/trees/laser/*.xml) instead of the mission's own
  --detector nn|hsv
              laser missions: the laser-spot detector in the loop (default nn, SpotNet)
Mission options (only the named mission takes them):
)" << mission_help << R"(Exit status: 0 when the mission succeeded, 3 when it ran but failed, 1 on errors.
)";
    return args.help ? 0 : 2;
  }
  if (args.positional.size() != 1) throw std::invalid_argument("run: expected one MISSION name");
  Mission& mission = FindMission(args.positional[0]);
  if (!args.Has("--out")) throw std::invalid_argument("run: --out DIR is required");
  MissionOptions options;
  options.out_dir = args.Get("--out");
  options.data_dir = ResolveDataDir(args.Get("--data"));
  options.seed = args.GetSeed();
  options.video = args.Has("--video");
  options.viewer = args.Has("--viewer");
  options.world = args.Get("--world");
  options.operator_input = args.Get("--operator");
  options.haptics = args.Get("--haptics");
  options.tree = args.Get("--tree");
  options.detector = args.Get("--detector", "nn");
  if (options.detector != "nn" && options.detector != "hsv")
    throw std::invalid_argument("--detector " + options.detector + ": expected nn or hsv");
  // The mission's own options; another mission's are an error naming who takes them.
  std::set<std::string> own;
  for (const MissionFlag& f : mission.flags()) own.insert(f.name);
  for (const auto& [name, value] : args.options) {
    if (own.count(name)) {
      options.flags[name] = value;
      continue;
    }
    std::string takers;
    for (const auto& m : AllMissions())
      for (const MissionFlag& f : m->flags())
        if (f.name == name) takers += (takers.empty() ? "" : ", ") + m->name();
    if (!takers.empty())
      throw std::invalid_argument("run: " + name + " is not an option of " + mission.name() + " (it is for: " + takers + ")");
  }
  const nlohmann::json summary = mission.Run(options);
  std::cout << summary.dump(2) << "\n";
  std::cerr << mission.name() << ": " << (summary.value("success", false) ? "SUCCESS" : "FAILURE") << "; report: "
            << (options.out_dir / "report.html").string() << "\n";
  return summary.value("success", false) ? 0 : 3;
}

}  // namespace marionette::cli
