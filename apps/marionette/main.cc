// marionette: command-line entry point (wiring only).

#include <malloc.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"

namespace {

constexpr const char* kHelp = R"(usage: marionette COMMAND [ARGS...]

Intuitive human-robot interfaces for highly-redundant robots, in simulation and on hardware.

Commands:
  missions                       list the simulated missions
  run MISSION --out DIR [--seed S] [--video] [--viewer] [--operator FILE.csv|udp:PORT]
                                 play a mission headless; writes DIR/summary.json, CSV, plots,
                                 report.html (and video.mp4 with --video)
  sweep MISSION --seeds A-B --out DIR [--jobs N] [-- RUN OPTIONS]
                                 run a mission over many seeds in parallel; DIR/sweep.csv,
                                 DIR/summary.json (success rate, failed checks), failures' folders
  model info FILE                joints, links and root of a URDF or MJCF robot (JSON)
  model kin FILE --link NAME [--q v1,v2,...]
                                 pose and 6xN Jacobian of a link (JSON)
  bench kinematics               kinematics/IK/physics/render timings vs KDL (JSON)
  view FILE.xml [--simulate]     look at a world or robot in a window (needs a display)
  bt run FILE.xml [--max-ticks N] [--tick-period-ms P]
                                 tick a BehaviorTree.CPP v4 tree; status, ticks, blackboard (JSON)
  bt validate FILE.xml | bt nodes | bt replay FILE.btlog
  tpo stream FILE.csv [--to ADDRESS:PORT] [--speed S]
                                 send an operator CSV over UDP in real time (live TPO input)
  marker --out FILE.png [--id N] write an ArUco marker image (to print, or as a texture)
  keyboard --out FILE.png        the assistive interface's paper keyboard, to scale (to print)
  mass-study --out DIR [--trials 15]
                                 the thesis's mass-estimation trials: errors, mean +- std, plots
  haptics device --listen PORT --log FILE.csv [--script FILE]
                                 a stand-in wearable haptics board on UDP (logs, plots, buttons)
  haptics study --out DIR [--trials N]
                                 the haptics study's trials: haptic-bottle in conditions A, B, C,
                                 the thesis's table of times and failures, plots
  study score --answers FILE.csv --out DIR
                                 user-study questionnaires (NASA-TLX, SUS, one-vs-one): scores.json,
                                 spider plot
  laser dataset|train|eval|detect
                                 laser-spot datasets (COCO), SpotNet training, evaluation, detection
  bench tpo                      TPO sample-to-command latency (JSON)
  bench bt                       behavior-tree ns per leaf tick (JSON)
  bench laser                    SpotNet vs HSV ms per 1280x720 frame on one core (JSON)
  bench dynamics                 RNEA/CRBA on the arms and whole robot vs KDL (JSON)
  bench plan                     assistive-arm planning vs plain OMPL + FCL (JSON)

Run `marionette COMMAND --help` for the options of each command.
)";

}  // namespace

int main(int argc, char** argv) {
  // Process-wide allocator policy, owned here: per-frame buffers of a few MB (images, network
  // activations) stay in the heap instead of being mmapped, page-faulted and unmapped again on
  // every frame (measured: SpotNet 20 ms -> 5 ms per 1280x720 frame).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kHelp;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "model") return marionette::cli::RunModelCommand(args);
    if (command == "missions") return marionette::cli::RunMissionsCommand(args);
    if (command == "run") return marionette::cli::RunRunCommand(args);
    if (command == "sweep") return marionette::cli::RunSweepCommand(args);
    if (command == "bench") return marionette::cli::RunBenchCommand(args);
    if (command == "view") return marionette::cli::RunViewCommand(args);
    if (command == "bt") return marionette::cli::RunBtCommand(args);
    if (command == "tpo") return marionette::cli::RunTpoCommand(args);
    if (command == "laser") return marionette::cli::RunLaserCommand(args);
    if (command == "marker") return marionette::cli::RunMarkerCommand(args);
    if (command == "keyboard") return marionette::cli::RunKeyboardCommand(args);
    if (command == "mass-study") return marionette::cli::RunMassStudyCommand(args);
    if (command == "study") return marionette::cli::RunStudyCommand(args);
    if (command == "haptics") return marionette::cli::RunHapticsCommand(args);
    std::cerr << "marionette: unknown command '" << command << "' (see marionette --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "marionette " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}
