#pragma once
// What a run's events become (docs/events.md): events.csv beside timeseries.csv, their counts in
// summary.json and in each sweep row, the one line `run` prints at its end, and the table
// `grader-sim events RUN_DIR` prints.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/event_monitor.h"

namespace gs {

// events.csv: a header row (every column with its unit), one row per event in start order.
std::string eventsCsv(const std::vector<Event>& events);
// Reads a run's events.csv back (InputError naming the file and line when it is not one).
std::vector<Event> readEventsCsv(const std::string& path);
// {"defects": N, "counts": {kind: N, ...}} with every kind present.
nlohmann::json eventsJson(const std::vector<Event>& events);
// The sweep's columns (events_defects, events_<kind>) and their cells from a summary's "events".
std::vector<std::string> eventColumns();
std::string eventCells(const nlohmann::json& summary);
// "events: 1 defect: 1 unwarranted divider_lock (peak 0.31 slip); also 2 speed_dip ..." or
// "events: none".
std::string eventsLine(const std::vector<Event>& events);
// One event a line, aligned: start, end, kind, where, tag, peak, defect mark, explanation.
std::string eventsTable(const std::vector<Event>& events);

}  // namespace gs
