#pragma once
// `grader-sim run`: simulates a scenario and writes DIR/timeseries.csv and DIR/summary.json.
#include <nlohmann/json.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/checkpoint.h"
#include "sim/event_monitor.h"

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
  bool metrics = false;    // the summary returned also carries the per-run metrics (run_metrics.h)
  std::vector<StepObserver*> observers;
  std::vector<Event>* events = nullptr;  // if set: the run's events (also in DIR/events.csv)
  // Called every few hundred steps (the Python module checks Ctrl-C there and calls requestStop,
  // core/stop_signal.h); the run then stops as on SIGINT.
  std::function<void()> poll;
  // Checkpoints (sim/checkpoint.h): every checkpoint_every_s simulated seconds (a whole multiple
  // of the output interval, else InputError "--checkpoint-every"; 0: none) and when SIGINT/SIGTERM
  // stops the run, DIR/checkpoint.gsck holds the whole state; it is removed when the run is
  // complete. `checkpoint` is what the file records besides the state (fingerprint, scenario,
  // settings); the runner fills in the step and time.
  double checkpoint_every_s = 0;
  CheckpointHeader checkpoint;
  // Go on from this checkpoint (its fingerprint already checked against the scenario): the state
  // is loaded instead of settling, timeseries.csv is cut back to the checkpoint's length.
  const Checkpoint* resume = nullptr;
};

class ArchiveReader;
class ArchiveWriter;
class DirLock;
class OutputError;
class SimulationError;
class TimeseriesWriter;

// What `run` writes, for any loop that steps a Simulation (runScenario, `drive`): timeseries.csv
// at the output rate and summary.json at the end.
class EnergyLedger;
class RunMetrics;

class RunLog {
 public:
  // Makes the directory (InputError when it cannot), locks it (InputError naming the holder when
  // another writer has it), marks it in progress (summary.json replaced by one that says
  // "complete": false, "in_progress": true, so no older complete summary sits beside new rows)
  // and creates timeseries.csv (OutputError when it cannot).
  // With `resume` (a checkpoint's payload, after the Simulation's part): the log's state is read
  // from it first, timeseries.csv checked (InputError when it is shorter than the checkpoint says)
  // and reopened at the checkpoint's length. Without: an older run's checkpoint is removed.
  RunLog(const Simulation& sim, const RunOptions& opt, ArchiveReader* resume = nullptr);
  ~RunLog();
  void begin(const Simulation& sim);   // after settle(): the t = 0 row
  void onStep(const Simulation& sim);  // after every step: a row every output_dt
  // The run ended after `duration_s` simulated: closes the CSV, writes and returns the summary.
  nlohmann::json finish(const Simulation& sim, double duration_s);
  const RunMetrics& metrics() const { return *metrics_; }
  const std::vector<Event>& events() const { return events_; }  // after finish() or fail()
  // The run failed: closes the CSV, writes the summary with "complete": false.
  void fail(const Simulation& sim, const SimulationError& e);
  // An output could not be written: the CSV is left on its last whole row and the summary says
  // "complete": false with "output_failure" (file, reason), when it can still be written.
  void outputFailed(const Simulation& sim, const OutputError& e);
  // Stopped by a signal at the end of a step: closes the CSV (checked: OutputError) and writes
  // the summary with "complete": false and "terminated": "SIGTERM" (or "SIGINT").
  void terminated(const Simulation& sim, int sig);
  const std::string& dir() const { return dir_; }
  // Appends the log's state to a checkpoint (timeseries.csv synced first: its length is part of it).
  void save(ArchiveWriter& ar);

 private:
  void load(ArchiveReader& ar, const RunOptions& opt);
  void writeIncomplete(const Simulation& sim);
  std::string dir_;
  std::unique_ptr<DirLock> lock_;
  std::unique_ptr<TimeseriesWriter> csv_;
  std::unique_ptr<RunMetrics> metrics_;
  std::unique_ptr<EnergyLedger> ledger_;
  long every_;
  double dt_ = 0;
  nlohmann::json j_;
  std::vector<Event> events_;
  std::chrono::steady_clock::time_point t0_;
  long long csvBytes_ = -1;  // timeseries.csv's length at the checkpoint resumed from
};

// Runs the scenario; returns the summary (also written to DIR/summary.json). Throws InputError
// before anything is written; on SimulationError the files written so far are closed and the
// summary says "complete": false with the time and cause, then the error is rethrown. A failed
// write throws OutputError (summary: "output_failure"); SIGINT/SIGTERM (core/stop_signal.h)
// stop it at the end of a step and throw Terminated (summary: "terminated").
// The checkpoint interval in steps of `sc` (0 for every_s 0); InputError "--checkpoint-every"
// unless every_s is a whole multiple of the scenario's output interval.
long checkpointSteps(const Scenario& sc, double every_s);

nlohmann::json runScenario(const Scenario& sc, const std::string& modelsDir, const RunOptions& opt);

}  // namespace gs
