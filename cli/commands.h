#pragma once
// Each grader-sim subcommand lives in its own file: add<Name>Command registers its subcommand and
// options and returns it with the function main() calls when it was chosen. That function
// returns the exit code (0 ok) or throws InputError (exit 2), SimulationError (exit 3),
// OutputError (exit 5) or Terminated (exit 128 + signal).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace gs::cli {

struct Command {
  CLI::App* sub;
  std::function<int()> run;
};

std::string modelsDir();  // $GRADER_SIM_MODELS, the installed models beside the binary, or the source tree's models/

Command addRunCommand(CLI::App& app);
Command addParamsCommand(CLI::App& app);
Command addSceneCommand(CLI::App& app);
Command addSizeCommand(CLI::App& app);
Command addEcuReplayCommand(CLI::App& app);   // cmd_replay.cpp
Command addHydroReplayCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);       // cmd_sweep.cpp
Command addMergeCommand(CLI::App& app);
Command addDriveCommand(CLI::App& app);       // cmd_drive.cpp
Command addColumnsCommand(CLI::App& app);     // cmd_columns.cpp
Command addCompareCommand(CLI::App& app);     // cmd_compare.cpp
Command addEventsCommand(CLI::App& app);      // cmd_events.cpp

}  // namespace gs::cli
