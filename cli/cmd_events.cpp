// grader-sim events RUN_DIR [--defects] [--kind K]: a run's events (DIR/events.csv, written by
// every run) as a table, with the one-line count `run` prints at its end.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/input_error.h"
#include "core/suggest.h"
#include "sim/event_log.h"

namespace gs::cli {

namespace {

struct EventsArgs {
  std::string dir, kind;
  bool defects = false;
};

int events(const EventsArgs& a) {
  std::vector<Event> ev = readEventsCsv(a.dir + "/events.csv");
  if (!a.kind.empty()) {
    std::vector<std::string> names;
    for (int k = 0; k < kEventKinds; ++k) names.push_back(toString(static_cast<EventKind>(k)));
    if (std::find(names.begin(), names.end(), a.kind) == names.end())
      throw InputError("--kind", 0, "unknown event kind (got \"" + a.kind + "\"" + didYouMean(a.kind, names) + ")");
  }
  std::vector<Event> shown;
  for (Event& e : ev)
    if ((!a.defects || e.defect) && (a.kind.empty() || a.kind == toString(e.kind))) shown.push_back(std::move(e));
  std::printf("%s%s\n", eventsTable(shown).c_str(), eventsLine(shown).c_str());
  return 0;
}

}  // namespace

Command addEventsCommand(CLI::App& app) {
  auto a = std::make_shared<EventsArgs>();
  CLI::App* sub = app.add_subcommand("events", "a run's events (RUN_DIR/events.csv) as a table (docs/events.md)");
  sub->add_option("run_dir", a->dir, "a run's output directory")->required();
  sub->add_flag("--defects", a->defects, "only the defect events");
  sub->add_option("--kind", a->kind, "only events of this kind (axle_fight, divider_lock, ...)");
  return {sub, [a] { return events(*a); }};
}

}  // namespace gs::cli
