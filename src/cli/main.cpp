// grader-sim: command-line entry point (DESIGN.md section 4).
// Exit codes: 0 success, 2 bad input, 3 simulation failed.
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/input_error.h"
#include "core/suggest.h"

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
                                         addSweepCommand(app), addMergeCommand(app)};
  // The first word that is not an option must be a subcommand: CLI11 alone would only say "A
  // subcommand is required" for a misspelt one.
  std::vector<std::string> names;
  std::string list;
  for (const Command& c : commands) {
    names.push_back(c.sub->get_name());
    list += (list.empty() ? "" : ", ") + names.back();
  }
  if (argc == 1) {
    std::fprintf(stderr, "grader-sim: a subcommand is required (expected one of %s; grader-sim --help lists them)\n",
                 list.c_str());
    return 2;
  }
  const std::string first = argv[1];
  if (!first.empty() && first[0] != '-' && std::find(names.begin(), names.end(), first) == names.end()) {
    std::fprintf(stderr, "grader-sim: unknown subcommand (got \"%s\", expected one of %s%s)\n", first.c_str(),
                 list.c_str(), gs::didYouMean(first, names).c_str());
    return 2;
  }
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
