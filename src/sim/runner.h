#pragma once
// `grader-sim run`: simulates a scenario and writes DIR/timeseries.csv and DIR/summary.json.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace gs {

class Simulation;

// Something that watches a run step by step (a video recorder, a probe). begin() runs after the
// machine has settled at t = 0, onStep() after every step, end() once the run stops (complete
// or not). Observers only read the simulation.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void begin(const Simulation&) {}
  virtual void onStep(const Simulation& sim) = 0;
  virtual void end(const Simulation&, bool /*complete*/) {}
};

struct RunOptions {
  std::string out_dir;
  bool progress = false;   // progress bar on stderr
  bool write_csv = true;   // sweeps keep only the summary
  std::vector<StepObserver*> observers;
};

// Runs the scenario; returns the summary (also written to DIR/summary.json). Throws InputError
// before anything is written; on SimulationError the files written so far are closed and the
// summary says "complete": false with the time and cause, then the error is rethrown.
nlohmann::json runScenario(const Scenario& sc, const std::string& modelsDir, const RunOptions& opt);

// mkdir -p; throws InputError naming the directory when it cannot.
void makeDirs(const std::string& dir);

}  // namespace gs
