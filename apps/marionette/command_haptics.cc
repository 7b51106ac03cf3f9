// `marionette haptics device`: a stand-in wearable board on UDP (wiring only: the firmware's
// HapticBoard behind a socket, a button script, a CSV log and its plot).

#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/haptics/board_script.h"
#include "marionette/haptics/board_server.h"
#include "marionette/missions/haptics_study.h"
#include "marionette/report/plot.h"
#include "marionette_fw/haptic_board.h"

namespace marionette::cli {
namespace {

constexpr const char* kUsage = R"(usage: marionette haptics device --listen PORT --log FILE.csv [--arm left|right|both]
                                 [--script FILE.csv] [--duration S] [--address A]
       marionette haptics study --out DIR [--trials N] [--seed FIRST]   (--help for details)

A stand-in for the wearable haptics boards (docs/haptics-protocol.md): listens on A:PORT
(default 127.0.0.1) for the controller's commands for --arm (both boards on one port by
default), runs the firmware's board logic (patterns, belt calibration, 20 ms debouncing, loose
belts after 0.5 s of silence) and answers the commands' sender with the button states on every
change and at 10 Hz. --script presses the buttons: CSV t,arm,button,pressed, t in seconds after
the first command arrived. Logs every 10 ms to FILE.csv (t; per arm: link, squeeze, servo angles,
motors, buttons, datagrams accepted / dropped) and plots it to FILE.png when it stops: after
--duration seconds (default: until Ctrl-C). Prints the counters as JSON.
)";

constexpr const char* kStudyUsage = R"(usage: marionette haptics study --out DIR [--trials N] [--seed FIRST] [--data DIR]

The haptics user study's trials (thesis 5.3, Table 5.4): the haptic-bottle mission N times
(default 4) in each condition, A (voice commands to a second person), B (ring buttons) and C
(buttons + haptic feedback); trial i runs on seed FIRST+i-1 in all three (the same scene and
simulated person), the conditions' order rotating ABC, BCA, CAB. Writes DIR/table.md (the
thesis's table: completion time mean +- std over all trials and the last two, task failures),
DIR/summary.json, DIR/trials.csv, DIR/completion_times.png and each run under DIR/C/trial-NN/.
Prints the summary (and the table on stderr); exit 3 when a trial failed.
)";

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

}  // namespace

int RunHapticsStudyCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--trials", "--out", "--seed", "--data"}, {});
  if (args.help || !args.Has("--out")) {
    std::cout << kStudyUsage;
    return args.help ? 0 : 2;
  }
  HapticsStudyOptions o;
  o.out_dir = args.Get("--out");
  o.data_dir = ResolveDataDir(args.Get("--data"));
  o.trials = static_cast<int>(args.GetInt("--trials", o.trials));
  o.first_seed = args.GetSeed();
  nlohmann::json summary = RunHapticsStudy(o);
  summary.erase("table");
  std::cout << summary.dump(2) << "\n";
  std::ifstream table(o.out_dir / "table.md");
  std::cerr << table.rdbuf();
  int successes = 0;
  for (const auto& [name, c] : summary["conditions"].items()) successes += c.value("successes", 0);
  return successes == 3 * o.trials ? 0 : 3;
}

int RunHapticsCommand(const std::vector<std::string>& argv) {
  if (!argv.empty() && argv[0] == "study") return RunHapticsStudyCommand({argv.begin() + 1, argv.end()});
  if (argv.empty() || argv[0] != "device") {
    std::cout << kUsage;
    return !argv.empty() && (argv[0] == "--help" || argv[0] == "-h") ? 0 : 2;
  }
  const Args args = Parse({argv.begin() + 1, argv.end()}, {"--listen", "--log", "--arm", "--script", "--duration", "--address"}, {});
  if (args.help || !args.Has("--listen") || !args.Has("--log")) {
    std::cout << kUsage;
    return args.help ? 0 : 2;
  }
  const long port = args.GetInt("--listen", 0);
  if (port < 1 || port > 65535) throw std::invalid_argument("--listen " + args.Get("--listen") + ": expected a port 1..65535");
  const std::string arm_text = args.Get("--arm", "both");
  bool serves[2] = {arm_text == "left" || arm_text == "both", arm_text == "right" || arm_text == "both"};
  if (!serves[0] && !serves[1]) throw std::invalid_argument("--arm " + arm_text + ": expected left, right or both");
  const double duration = args.GetDouble("--duration", 0.0);
  if (!(duration >= 0.0)) throw std::invalid_argument("--duration: expected seconds >= 0 (0: until Ctrl-C)");
  std::vector<BoardScriptRow> script;
  if (args.Has("--script")) {
    std::ifstream in(args.Get("--script"));
    if (!in) throw std::runtime_error(args.Get("--script") + ": cannot read the script");
    std::stringstream text;
    text << in.rdbuf();
    script = ParseBoardScript(text.str(), args.Get("--script"));
  }
  const std::filesystem::path log_path = args.Get("--log");
  if (log_path.has_parent_path()) std::filesystem::create_directories(log_path.parent_path());
  std::ofstream log(log_path);
  if (!log) throw std::runtime_error(log_path.string() + ": cannot write the log");

  BoardServer server(args.Get("--address", "127.0.0.1"), static_cast<int>(port), {serves[0], serves[1]});
  const char* names[2] = {"left", "right"};
  log << "t";
  for (int a = 0; a < 2; ++a)
    if (serves[a])
      for (const char* col : {"link", "squeeze_forearm", "squeeze_finger", "forearm_deg", "finger_deg", "forearm_motor",
                              "finger_motor", "b1", "b2", "accepted", "dropped"})
        log << "," << names[a] << "_" << col;
  log << "\n";
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  double next_log = 0.0;
  std::size_t next_row = 0;
  std::array<std::array<bool, 2>, 2> pressed{};
  while (!g_stop) {
    const double now = std::chrono::duration<double>(Clock::now() - start).count();
    if (duration > 0 && now >= duration) break;
    const std::uint32_t ms = static_cast<std::uint32_t>(now * 1000.0);
    const double first_command = server.first_command_s();
    while (first_command >= 0 && next_row < script.size() && now - first_command >= script[next_row].t) {
      pressed[script[next_row].arm][script[next_row].button] = script[next_row].pressed;
      ++next_row;
    }
    server.Step(ms, pressed);
    if (now >= next_log) {
      next_log += 0.01;
      log << now;
      for (int a = 0; a < 2; ++a) {
        if (!server.serves(a)) continue;
        const marionette_fw::HapticBoard& board = server.board(a);
        const marionette_fw::LinkCounters& c = board.counters();
        const marionette_fw::BoardOutputs& out = server.outputs(a);
        log << "," << out.link_up << "," << board.squeeze_forearm() << "," << board.squeeze_finger() << ","
            << out.forearm_deg << "," << out.finger_deg << "," << out.forearm_motor << "," << out.finger_motor
            << "," << pressed[a][0] << "," << pressed[a][1] << "," << c.accepted << "," << c.dropped();
      }
      log << "\n";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  log.close();
  std::cout << "{\"log\":\"" << log_path.string() << "\"";
  for (int a = 0; a < 2; ++a) {
    if (!server.serves(a)) continue;
    const marionette_fw::LinkCounters& c = server.board(a).counters();
    std::cout << ",\"" << names[a] << "\":{\"accepted\":" << c.accepted << ",\"bad_json\":" << c.bad_json
              << ",\"bad_version\":" << c.bad_version << ",\"bad_field\":" << c.bad_field << ",\"out_of_range\":"
              << c.out_of_range << ",\"replayed\":" << c.replayed << ",\"wrong_arm\":" << c.wrong_arm << "}";
  }
  std::cout << ",\"unrouted\":" << server.unrouted() << "}\n";
  std::vector<PlotSpec> panels;
  for (int a = 0; a < 2; ++a) {
    if (!server.serves(a)) continue;
    PlotSpec p = TimePlot(std::string(names[a]) + " board: squeeze (0..1), vibration motors and buttons", "");
    const std::string n = names[a];
    p.series = {{n + "_squeeze_forearm", "forearm squeeze"}, {n + "_squeeze_finger", "finger squeeze"},
                {n + "_forearm_motor", "forearm motor", true}, {n + "_finger_motor", "finger motor", true},
                {n + "_b1", "B1", false, "black", 1.0}, {n + "_b2", "B2", false, "#808080", 1.0}};
    p.y_range = std::array<double, 2>{-0.05, 1.05};
    panels.push_back(p);
  }
  std::filesystem::path png = log_path;
  png.replace_extension(".png");
  try {
    WriteMultiPlotPng(log_path, panels, png, 900, 300, "marionette haptics device");
  } catch (const std::exception& e) {
    std::cerr << "marionette haptics device: no plot (" << e.what() << ")\n";
  }
  return 0;
}

}  // namespace marionette::cli
