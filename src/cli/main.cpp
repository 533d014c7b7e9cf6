// grader-sim: command-line entry point (DESIGN.md section 4).
// Exit codes: 0 success, 2 bad input, 3 simulation failed.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cli/commands.h"
#include "core/input_error.h"

namespace gs::cli {

std::string modelsDir() {
  const char* env = std::getenv("GRADER_SIM_MODELS");
  return env && *env ? env : GRADER_SIM_MODELS_DIR;
}

}  // namespace gs::cli

int main(int argc, char** argv) {
  using namespace gs::cli;
  CLI::App app{"grader-sim: hydrostatic AWD motor grader simulator (MuJoCo)"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {addRunCommand(app), addParamsCommand(app),
                                         addSceneCommand(app), addSizeCommand(app),
                                         addEcuReplayCommand(app), addHydroReplayCommand(app),
                                         addSweepCommand(app), addMergeCommand(app),
                                         addDriveCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (const Command& c : commands)
      if (c.sub->parsed()) return c.run();
  } catch (const gs::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const gs::SimulationError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
