// grader-sim columns: the timeseries.csv columns (name, unit, meaning) as Markdown; this is how
// docs/columns.md is made (`build/grader-sim columns > docs/columns.md`).
#include <iostream>

#include "cli/commands.h"
#include "sim/columns.h"

namespace gs::cli {

Command addColumnsCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("columns", "list the timeseries.csv columns (name, unit, meaning) as Markdown");
  return {sub, [] {
            std::cout << columnsMarkdown();
            return 0;
          }};
}

}  // namespace gs::cli
