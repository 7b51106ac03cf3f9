#pragma once
// Subcommands of the `marionette` binary. Each takes the arguments after its name, prints
// its output, and returns the process exit code; errors are thrown and reported by main().

#include <string>
#include <vector>

namespace marionette::cli {

int RunModelCommand(const std::vector<std::string>& argv);
int RunMissionsCommand(const std::vector<std::string>& argv);
int RunRunCommand(const std::vector<std::string>& argv);
int RunSweepCommand(const std::vector<std::string>& argv);     // sweep MISSION --seeds A-B
int RunBenchCommand(const std::vector<std::string>& argv);
int RunViewCommand(const std::vector<std::string>& argv);
int RunBtCommand(const std::vector<std::string>& argv);       // bt run|validate|nodes|replay
int RunBenchBtCommand(const std::vector<std::string>& argv);  // bench bt (argv after "bt")
int RunTpoCommand(const std::vector<std::string>& argv);      // tpo stream
int RunLaserCommand(const std::vector<std::string>& argv);    // laser dataset|train|eval|detect
int RunBenchLaserCommand(const std::vector<std::string>& argv);  // bench laser (argv after "laser")
int RunMassStudyCommand(const std::vector<std::string>& argv);  // mass-study --out DIR
int RunStudyCommand(const std::vector<std::string>& argv);       // study score --answers F --out DIR
int RunHapticsCommand(const std::vector<std::string>& argv);     // haptics device --listen PORT --log F
int RunMarkerCommand(const std::vector<std::string>& argv);   // marker --out FILE.png
int RunKeyboardCommand(const std::vector<std::string>& argv);     // keyboard --out FILE.png
int RunBenchDynamicsCommand(const std::vector<std::string>& argv);
int RunBenchPlanCommand(const std::vector<std::string>& argv);  // bench plan (argv after "plan")  // bench dynamics (argv after "dynamics")

}  // namespace marionette::cli
