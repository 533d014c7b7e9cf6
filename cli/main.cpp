// grader-sim: command-line entry point (docs/design.md section 4).
// Exit codes: 0 success, 2 bad input, 3 simulation failed, 5 an output could not be written,
// 128 + signal when SIGINT/SIGTERM stopped a run (130, 143).
#include <unistd.h>

#include <cstdio>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/files.h"
#include "core/input_error.h"
#include "core/suggest.h"

namespace gs::cli {

// $GRADER_SIM_MODELS; else, for an installed binary (cmake --install), the models installed
// beside it (BIN/../share/grader-sim/models); else the source tree's models/ it was built from.
std::string modelsDir() {
  const char* env = std::getenv("GRADER_SIM_MODELS");
  if (env && *env) return env;
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<std::size_t>(n));
    dir = dir.substr(0, dir.find_last_of('/'));
    const std::string installed = dir + "/../" GRADER_SIM_INSTALLED_MODELS_REL;
    if (gs::isRegularFile(installed + "/grader.xml")) return installed;
  }
  return GRADER_SIM_MODELS_DIR;
}

namespace {

// An option CLI11 could not place, in one line with a "did you mean": a misspelt option of the
// subcommand, or an option before the subcommand (options go after it). Empty when every option
// is the subcommand's (the error is something else: CLI11 says it).
std::string unknownOption(int argc, char** argv, const std::vector<Command>& commands) {
  int at = 0;
  const Command* cmd = nullptr;
  for (int i = 1; i < argc && !cmd; ++i)
    for (const Command& c : commands)
      if (argv[i] == c.sub->get_name()) cmd = &c, at = i;
  if (!cmd) return "";
  std::vector<std::string> known = {"--help", "-h"};
  for (const CLI::Option* o : cmd->sub->get_options()) {
    for (const std::string& n : o->get_lnames()) known.push_back("--" + n);
    for (const std::string& n : o->get_snames()) known.push_back("-" + n);
  }
  const std::string name = cmd->sub->get_name();
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() < 2 || a[0] != '-' || std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.') continue;
    a = a.substr(0, a.find('='));
    if (i < at && a != "--help" && a != "-h")
      return "grader-sim: options go after the subcommand (got \"" + a + "\" before \"" + name +
             "\", expected grader-sim " + name + " ... " + a + ")";
    if (i > at && std::find(known.begin(), known.end(), a) == known.end()) {
      std::string list;
      for (std::size_t k = 2; k < known.size(); ++k)
        if (known[k] != "--help" && known[k] != "-h") list += (list.empty() ? "" : ", ") + known[k];
      return "grader-sim " + name + ": unknown option (got \"" + a + "\", expected one of " + list +
             gs::didYouMean(a, known) + ")";
    }
  }
  return "";
}

}  // namespace

}  // namespace gs::cli

int main(int argc, char** argv) {
  using namespace gs::cli;
  CLI::App app{"grader-sim: hydrostatic AWD motor grader simulator (MuJoCo)"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {addRunCommand(app), addParamsCommand(app),
                                         addSceneCommand(app), addSizeCommand(app),
                                         addEcuReplayCommand(app), addHydroReplayCommand(app),
                                         addSweepCommand(app), addMergeCommand(app),
                                         addDriveCommand(app), addCompareCommand(app), addColumnsCommand(app),
                                         addEventsCommand(app)};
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
    if (e.get_exit_code() != 0) {
      const std::string why = unknownOption(argc, argv, commands);
      if (!why.empty()) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return 2;
      }
    }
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
  } catch (const gs::OutputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 5;
  } catch (const gs::Terminated& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 128 + e.sig;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
