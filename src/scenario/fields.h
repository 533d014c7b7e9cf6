#pragma once
// The fields of a scenario, each written once: its name, its range, how its value is parsed and
// where it goes, and the message a bad value gets. The scenario parser (scenario.cpp) reads them
// from their elements' attributes; a sweep (src/sweep) sets them from <vary> and <bisect> values.
// Checks that hold across fields are checkConsistency's.
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace gs {

// A number in lo..hi: else "WHAT out of range (got V, expected LO .. HI)" at file:line.
double parseRanged(const std::string& what, const std::string& v, const std::string& file, int line, double lo,
                   double hi);
// An integer in lo..hi: else "WHAT out of range (got V, expected an integer LO .. HI)".
int parseRangedInt(const std::string& what, const std::string& v, const std::string& file, int line, int lo, int hi);

// A field's setter: parses `v` and sets it; `what` names it in a message (the attribute in a
// scenario file, the sweep's name in a sweep).
template <class T>
using FieldSetter = void (*)(T& target, const std::string& v, const std::string& file, int line,
                             const std::string& what);

// One channel of the schedule: an attribute of <at>, a sweep's schedule.<name> (on every row).
struct ScheduleChannel {
  const char* name;
  FieldSetter<OperatorInputs> set;
};
// Every channel, in the order a row applies them.
const std::vector<ScheduleChannel>& scheduleChannels();
const ScheduleChannel* findScheduleChannel(const std::string& name);

// One field outside the schedule, named as a sweep names it: the root's attribute alone
// (duration), else element.attribute (terrain.grade_percent).
struct ScenarioField {
  const char* name;
  FieldSetter<Scenario> set;
};
const std::vector<ScenarioField>& scenarioFields();
const ScenarioField* findScenarioField(const std::string& name);

// The range of a custom surface's numbers (the parser's friction=/rolling_resistance= and the
// sweep's terrain.friction*, terrain.rolling_resistance*).
struct Range {
  double lo, hi;
};
constexpr Range kFrictionRange{0.01, 2.0}, kRollingResistanceRange{0, 0.5};

// grade_percent needs type slope or ramp.
void checkGrade(const TerrainSpec& t, const std::string& file, int line);
// The checks across fields, after all of them are set (a sweep's combination; the parser checks
// them as it goes): grade_percent needs a slope or ramp, output_dt >= timestep, every schedule
// row within the duration (unless `rowsWithinDuration` is false: a command-line --duration
// shorter than the schedule ends the run early) and with one draft channel at most.
void checkConsistency(const Scenario& sc, const std::string& file, int line, bool rowsWithinDuration = true);
// A scenario's or sweep's name becomes a folder and a CSV cell: a non-empty word without
// whitespace, control bytes, quotes, slashes, `..` or any of `extra` (a sweep adds ',').
void checkName(const std::string& name, const std::string& extra, const std::string& file, int line);
// duration and output_dt whole multiples of the timestep (the run steps whole timesteps: 0.01 s
// rows at 0.003 s would come every 0.009 s), else InputError at file:line.
void checkTimeMultiples(const Scenario& sc, const std::string& file, int line);

}  // namespace gs
