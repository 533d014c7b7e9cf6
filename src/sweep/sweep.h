#pragma once
// Parameter sweeps (grader-sim sweep): the cartesian product of listed values of scenario fields,
// schedule channels and parameters, applied to one parsed base scenario, run in parallel threads.
//
//   <sweep name="grade" base="../slope_base.xml" timeseries="0">
//     <vary name="terrain.grade_percent" values="5 10 15"/>      (or from="2" to="40" step="1")
//     <vary name="param:vehicle.mass_kg" values="16000 18000"/>
//     <vary name="schedule.awd" values="0 1"/>
//     <output column="climbed"/>
//   </sweep>
//
// The first <vary> is the outermost loop (rows in grid order, the last <vary> changes fastest).
// Each run's scenario is the base with the substitutions applied and is validated exactly like a
// scenario: one field table (scenario/fields.h) gives both the same ranges and messages; these
// name the sweep file and the <vary> line. sweep_spec.cpp reads the file and builds the runs,
// sweep_runner.cpp runs them, sweep_merge.cpp joins shards.
//
// Threads: every run builds its own Simulation (own mjModel and mjData). The host writes
// geom_condim and body masses into the mjModel at load, so models are never shared.
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace gs {

struct SweepVary {
  std::string name;                 // e.g. terrain.grade_percent, param:vehicle.mass_kg, schedule.awd
  std::vector<std::string> values;  // as written (they go into sweep.csv unchanged)
  int line = 0;
};

// <bisect name="terrain.grade_percent" from="0" to="60" resolution="0.5" pass="climbed rollback_m<0.1"/>
// For every combination of the <vary> grid, the steepest value of `name` in [from, to] whose run
// passes (every condition holds: a column that is true/non-zero, or COLUMN<X, COLUMN>X), found by
// bisection until the bracket is at most `resolution` wide. It assumes one pass/fail boundary
// (passes below, fails above). One sweep.csv row per combination: NAME (steepest passing value),
// NAME_fail (lowest failing value tried), bisect_result (ok; lower_bound: `to` itself passed, the
// limit is at least that; none: `from` failed), bisect_runs, bisect_failed (runs that diverged:
// they count as failing, so a limit they set is the simulation's, not the machine's); the outputs
// are the passing run's.
struct SweepBisect {
  std::string name;
  double from = 0, to = 0, resolution = 0;
  struct Condition {
    std::string column;
    char op = 0;      // 0: true/non-zero, '<', '>'
    double value = 0;
  };
  std::vector<Condition> pass;
  std::string pass_text;
  int line = 0;
  bool active() const { return !name.empty(); }
};

struct SweepSpec {
  std::string file;                 // path of the sweep file
  std::string name;
  std::string base_path;            // resolved relative to the sweep file
  bool timeseries = false;          // keep each run's timeseries.csv under DIR/runs/<run>/
  std::vector<SweepVary> vary;
  std::vector<std::string> outputs; // summary/metric columns, in order
  SweepBisect bisect;               // optional
  Scenario base;
  // <vary name="scenario" values="a.xml b.xml ...">: whole scenario files (relative to the sweep
  // file) as the runs' bases, by value; the sweep's base then is optional (the first of them).
  int scenario_vary = -1;           // index in vary, -1 = none
  std::map<std::string, Scenario> scenarios;
  std::vector<std::string> settings;  // sweep --set NAME=VALUE, on every run
};

struct SweepRun {
  std::size_t index = 0;
  std::string name;                 // <sweep name>_<index, zero padded>
  std::vector<std::string> values;  // one per <vary>
  double duration_s = 0;
};

// Runs are kept as their values only (a Scenario holds the whole parameter set); this many at
// most: memory and up-front validation stay small (about 40 us per run).
constexpr std::size_t kMaxSweepRuns = 1000000;

// Reads and validates the sweep file and its base scenario (InputError on anything wrong).
SweepSpec loadSweep(const std::string& path, const std::string& modelsDir);
// Every run of the grid, each substituted and validated (InputError on a bad combination).
std::vector<SweepRun> expandSweep(const SweepSpec& spec);
// The scenario of one run: the base with the run's substitutions applied and validated.
Scenario sweepScenario(const SweepSpec& spec, const SweepRun& run);
// Applies one substitution to a scenario; `file`/`line` name where it was asked for.
void applySubstitution(Scenario& sc, const std::string& name, const std::string& value,
                       const std::string& file, int line);
// Several, as a run of a sweep takes them: parameters first (the preset surfaces re-resolved
// against them), the other fields in order, then the checks across fields.
struct Substitution {
  std::string name, value;
  int line = 0;
};
void applySubstitutions(Scenario& sc, const std::vector<Substitution>& subs, const std::string& file,
                        bool rowsWithinDuration = true);
// Command-line what-ifs (`run --set NAME=VALUE`, `sweep --set`): NAME a declared parameter (by its
// own name or param:NAME), a scenario field (duration, terrain.grade_percent, ...) or
// schedule.CHANNEL (on every row); the same checks and messages as in a file, naming `--set`.
// Kept in sc.settings (summary.json "settings").
void applySettings(Scenario& sc, const std::vector<std::string>& sets);
// `sweep --set`: the same on the sweep's base and scenario files, kept in spec.settings (which
// the shards' fingerprint covers, so shards of other settings do not merge).
void applySweepSettings(SweepSpec& spec, const std::vector<std::string>& sets);
// The columns <output> may name (summary.json keys and the sweep's per-run metrics).
const std::vector<std::string>& knownOutputColumns();
const std::vector<std::string>& defaultOutputColumns();

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;
  int shard = 0, shards = 1;        // this process runs runs with index % shards == shard
  bool progress = false;            // progress bar with ETA on stderr (only when it is a tty)
  bool quiet = false;
  std::string models_dir;           // empty: $GRADER_SIM_MODELS or the source tree's models/
  // Called by the waiting thread about every 50 ms (the Python module's Ctrl-C check, which may
  // call requestStop: the sweep then stops as on SIGINT).
  std::function<void()> poll;
  // > 0: every run keeps a checkpoint every this many simulated seconds (run --checkpoint-every),
  // and a sweep started again into the same folder (a requeued Slurm task) takes a run that
  // finished with the same inputs from its folder (runs/<run>/sweep_result.json) and resumes one
  // that has a checkpoint of the same inputs; a stale or damaged checkpoint is started over.
  double checkpoint_every_s = 0;
};

struct SweepOutcome {
  std::size_t runs_total = 0, runs_done = 0, runs_failed = 0;
  double wall_s = 0;
  double run_wall_sum_s = 0;        // sum of the runs' own wall times
};

// Runs this shard of the sweep; writes DIR/sweep.csv (deterministic, whatever `jobs`),
// DIR/timing.csv (wall times) and, last, DIR/shard.json: what merge needs, a fingerprint of the
// inputs and of sweep.csv, and every write of this shard (host; Slurm job, task, restart count).
SweepOutcome runSweep(const SweepSpec& spec, const std::vector<SweepRun>& runs, const SweepOptions& opt);
// Joins shard directories into one (sweep.csv: the same bytes as the unsharded sweep). Refuses
// (InputError) missing shards (naming them), shards of other inputs, a sweep.csv that is not the
// one its shard.json describes, and a shard written twice with different rows. Returns warnings:
// shards written more than once with the same rows (a requeued task).
std::vector<std::string> mergeSweeps(const std::vector<std::string>& dirs, const std::string& outDir);

}  // namespace gs
