#pragma once
// Recorded logs replayed as model input (thesis 4.1.6, Figs 4.19-4.22). Parsing and validation
// only (no MuJoCo): `grader-sim ecu-replay` / `hydro-replay` and the fuzz targets share it.
// Column contracts are in cli/cmd_replay.cpp's header comment.
#include <string>
#include <vector>

#include "core/params.h"
#include "hydrostatic/ecu/ecu.h"
#include "scenario/schedule.h"

namespace gs {

// A CSV log: header row (unique names), '#' comment lines and blank lines skipped.
struct ReplayCsv {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // file line of each row
  int header_line = 0;
  // Column index; -1 when absent and not required (InputError when required).
  int col(const std::string& name, bool required) const;
  // Finite number in row r, column c; InputError naming the line otherwise.
  double num(std::size_t r, int c) const;
};
// Whether a header is grader-sim's own timeseries.csv (both replays read one: `known` is then not
// checked, the replay takes the columns it needs).
bool isGraderTimeseries(const std::vector<std::string>& header);
// `known`: the columns the log may have (any other is an InputError: a misspelt optional column
// would otherwise be silently replaced by its default).
ReplayCsv readReplayCsv(const std::string& path, const std::vector<std::string>& known);

// ecu-replay: one controller cycle per row.
struct EcuLog {
  std::vector<double> t_s;          // strictly increasing
  std::vector<ecu::EcuInput> in;
};
EcuLog loadEcuLog(const std::string& path);
// Runs the controller from power-on over the log; returns the output CSV text.
// fixedDt > 0: that cycle; else the t_s spacing (the first row: the second's).
std::string runEcuReplay(const EcuLog& log, const ecu::EcuParams& p, double fixedDt);

// hydro-replay: the manual-control schedule of the platform rig (gear neutral).
struct HydroLog {
  std::vector<double> t_s;                 // strictly increasing, as logged
  std::vector<double> engine_speed_rpm;    // as logged
  Schedule schedule;                       // times from the first row (t_s - t_s[0])
};
// `p` gives the throttle map (eq. 3.1 inverse: throttle = (n - idle) / speed_per_pct). A grader-sim
// timeseries.csv is read too (pump and motor commands from the logged displacements).
HydroLog loadHydroLog(const std::string& path, const ParamSet& p);

}  // namespace gs
