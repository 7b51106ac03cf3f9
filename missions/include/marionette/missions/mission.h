#pragma once
// Mission: a simulated experiment played headless, judged from the simulator state.
//
// Run() plays the whole mission and writes its outputs into options.out_dir (summary.json,
// CSV time series, PNG plots, report.html, and video.mp4 when options.video). The returned
// summary always holds "mission", "success", "sim_time_s", "wall_time_s",
// "max_joint_limit_violation_rad", "max_joint_velocity_ratio" and "nan_commands".

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace marionette {

struct MissionOptions {
  std::filesystem::path out_dir;
  std::filesystem::path data_dir;  // robots/, worlds/
  std::filesystem::path world;     // overrides the mission's world file when not empty
  // TPO missions: who operates instead of the simulated person — an operator CSV recording
  // (FILE.csv), or a live UDP stream "udp:PORT" / "udp:ADDRESS:PORT" (operator_input/
  // udp_pose_source.h; the mission then runs in real time and ends once the stream has been
  // silent for live_idle_timeout_s, or after 60 s when nothing arrives at all).
  std::string operator_input;
  double live_idle_timeout_s = 10.0;
  // TPO missions: wearable haptics boards (docs/haptics-protocol.md), "udp:HOST:PORT" for both
  // arms or "left=udp:HOST:PORT,right=udp:HOST:PORT"; empty = none.
  std::string haptics;
  // Laser missions: behavior tree XML replacing the mission's own (empty: the mission's), and
  // the spot detector in the loop ("nn" SpotNet, or "hsv" the classical baseline).
  std::filesystem::path tree;
  std::string detector = "nn";
  std::uint64_t seed = 1;
  bool video = false;
  bool viewer = false;             // show a window (needs a display), paced to real time
  int video_width = 960;
  int video_height = 540;
  double video_fps = 30.0;
  // The mission's own options (Mission::flags()) as given: "--mass" -> "2.5", switches -> "".
  std::map<std::string, std::string> flags;
};

// A mission's own command-line option: `marionette run MISSION --name [VALUE]`.
struct MissionFlag {
  std::string name;  // "--mass"
  bool takes_value = true;
  std::string help;  // one line, e.g. "KG  object mass, 0.5..4 (default 1.958)"
};

// The number given for `flag`, or `fallback` when absent; throws std::invalid_argument
// "--mass 7: expected a number in [0.5, 4] (kg)" for text that is not a number or is out of range.
double FlagNumber(const MissionOptions& options, const std::string& flag, double fallback, double lo, double hi,
                  const std::string& unit);
inline bool FlagSet(const MissionOptions& options, const std::string& flag) { return options.flags.count(flag) > 0; }

class Mission {
 public:
  virtual ~Mission() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual nlohmann::json Run(const MissionOptions& options) = 0;
  // Options only this mission takes (none by default).
  virtual std::vector<MissionFlag> flags() const { return {}; }
};

// All missions, in listing order.
const std::vector<std::unique_ptr<Mission>>& AllMissions();
// The mission called `name`; throws std::invalid_argument listing the valid names.
Mission& FindMission(const std::string& name);

}  // namespace marionette
