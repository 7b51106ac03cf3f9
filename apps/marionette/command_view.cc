// `marionette view WORLD.xml`: look at a world or robot model in a window.

#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "marionette/mujoco/simulation.h"
#include "marionette/viewer/window_viewer.h"

namespace marionette::cli {

int RunViewCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {}, {"--simulate"});
  if (args.help || args.positional.size() != 1) {
    std::cout << R"(usage: marionette view FILE.xml [--simulate]

Opens a window on an MJCF world or robot (needs a display). The model is shown at its
initial configuration; with --simulate, physics runs in real time with zero actuator
commands (the robot sags under gravity: there is no controller).
Mouse: left drag orbits, right drag moves, scroll zooms; C toggles the scene camera; space
pauses; close the window to quit.
)";
    return args.help ? 0 : 2;
  }
  Simulation sim = Simulation::LoadFile(args.positional[0]);
  if (!WindowViewer::DisplayAvailable())
    throw std::runtime_error("view needs a display (DISPLAY is not set or cannot be opened)");
  WindowViewer viewer(sim.model(), "marionette view " + args.positional[0]);
  const bool simulate = args.Has("--simulate");
  double t = 0.0;
  while (true) {
    if (simulate) {
      sim.Step();
      t = sim.time();
    } else {
      t += sim.timestep();
    }
    if (!viewer.Sync(sim.data(), t)) break;
  }
  return 0;
}

}  // namespace marionette::cli
