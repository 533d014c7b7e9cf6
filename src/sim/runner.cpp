#include "sim/runner.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/archive.h"
#include "core/dir_lock.h"
#include "core/files.h"
#include "core/input_error.h"
#include "core/progress.h"
#include "core/stop_signal.h"
#include "sim/energy_ledger.h"
#include "sim/event_log.h"
#include "sim/run_metrics.h"
#include "sim/simulation.h"
#include "sim/timeseries.h"

namespace gs {

namespace {

void writeJson(const std::string& path, const nlohmann::json& j) { writeFileAtomic(path, j.dump(2) + "\n"); }

// events.csv and the summary's counts, from the monitor (what is still open ends now).
std::vector<Event> writeEvents(const Simulation& sim, const std::string& dir, nlohmann::json& j) {
  std::vector<Event> ev = sim.events();
  writeFileAtomic(dir + "/events.csv", eventsCsv(ev));
  j["events"] = eventsJson(ev);
  // A model used outside its stated validity is said here too (and by run's exit code 6).
  nlohmann::json outside = nlohmann::json::array();
  for (const Event& e : ev)
    if (e.kind == EventKind::OutOfRange) outside.push_back(e.text + " (" + formatTime(e.start_s) + "-" + formatTime(e.end_s) + " s)");
  j["models_in_range"] = outside.empty();
  if (!outside.empty()) j["out_of_range"] = outside;
  return ev;
}

}  // namespace

RunLog::RunLog(const Simulation& sim, const RunOptions& opt, ArchiveReader* resume)
    : dir_(opt.out_dir), metrics_(std::make_unique<RunMetrics>()) {
  const Scenario& sc = sim.scenario();
  ledger_ = std::make_unique<EnergyLedger>(sc.params.get("fuel.density_kg_per_l"),
                                           sc.params.get("fuel.lower_heating_value_MJ_per_kg") * 1e6);
  makeDirs(dir_);
  lock_ = std::make_unique<DirLock>(dir_);
  if (resume) load(*resume, opt);  // checked before anything is written
  // In progress first: from here on a kill leaves a summary that says the run is not complete.
  writeJson(dir_ + "/summary.json", {{"scenario", sc.name}, {"complete", false}, {"in_progress", true}});
  if (!resume) {
    removeFile(dir_ + "/" + kCheckpointFile);  // an older run's state is not this run's
    if (opt.write_csv) csv_ = std::make_unique<TimeseriesWriter>(dir_ + "/timeseries.csv");
    else removeFile(dir_ + "/timeseries.csv");  // an older run's rows are not this run's
  } else if (opt.write_csv) {
    csv_ = std::make_unique<TimeseriesWriter>(dir_ + "/timeseries.csv", csvBytes_);  // rows after the checkpoint go
  }
  removeFile(dir_ + "/events.csv");  // nor its events: this run's are written at its end
  const double dt = sim.model()->opt.timestep;
  every_ = std::max(1L, std::lround(sc.output_dt_s / dt));
  dt_ = dt;
  j_["scenario"] = sc.name;
  j_["file"] = sc.file;
  j_["duration_s"] = sc.duration_s;
  j_["timestep_s"] = dt;
  j_["terrain"] = toString(sc.terrain.type);
  j_["grade_percent"] = sc.terrain.grade_percent;
  j_["surface"] = sc.terrain.left.name;
  if (sc.terrain.split) j_["surface_right"] = sc.terrain.right.name;
  j_["hydraulics"] = toString(sc.hydraulics);
  if (!sc.settings.empty()) j_["settings"] = sc.settings;  // run --set: what differs from the file
  t0_ = std::chrono::steady_clock::now();
}

RunLog::~RunLog() = default;

void RunLog::save(ArchiveWriter& ar) {
  long long bytes = -1;  // no timeseries.csv (a sweep's run without rows)
  if (csv_) {
    csv_->sync();
    bytes = csv_->bytes();
  }
  ar(bytes, *metrics_, *ledger_);
}

void RunLog::load(ArchiveReader& ar, const RunOptions& opt) {
  const std::string ck = dir_ + "/" + kCheckpointFile;
  try {
    ar(csvBytes_, *metrics_, *ledger_);
  } catch (const ArchiveError& e) {
    throw InputError(ck, 0, std::string("damaged checkpoint: it ") + e.what());
  }
  if (ar.left() != 0) throw InputError(ck, 0, "damaged checkpoint: bytes left after its state");
  if ((csvBytes_ >= 0) != opt.write_csv)
    throw InputError(ck, 0, std::string("checkpoint of a run ") + (opt.write_csv ? "without" : "with") +
                                " timeseries.csv (expected one " + (opt.write_csv ? "with" : "without") + ")");
  if (!opt.write_csv) return;
  const std::string csv = dir_ + "/timeseries.csv";
  struct stat st {};
  if (::lstat(csv.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size < csvBytes_)
    throw InputError(csv, 0, "shorter than the checkpoint says (got " + std::to_string(S_ISREG(st.st_mode) ? st.st_size : 0) +
                                 " bytes, expected at least " + std::to_string(csvBytes_) +
                                 "): cut or replaced after it was written; rerun it from the start");
}

void RunLog::begin(const Simulation& sim) {
  if (csv_) csv_->write(sim.signals());
  metrics_->sample(sim.signals());
}

void RunLog::onStep(const Simulation& sim) {
  ledger_->add(sim.signals(), dt_);
  metrics_->step(sim);
  if (sim.steps() % every_ != 0) return;
  if (csv_) csv_->write(sim.signals());
  metrics_->sample(sim.signals());
}

void RunLog::writeIncomplete(const Simulation& sim) {
  j_["complete"] = false;
  j_["steps"] = sim.steps();
  events_ = writeEvents(sim, dir_, j_);
  writeJson(dir_ + "/summary.json", j_);
}

void RunLog::fail(const Simulation& sim, const SimulationError& e) {
  j_["failure"] = {{"t_s", e.t_s}, {"cause", e.what()}};
  try {
    if (csv_) csv_->close();
  } catch (const OutputError& oe) {
    outputFailed(sim, oe);  // both said in the summary; the lost rows are the exit code (5)
    throw;
  }
  writeIncomplete(sim);
}

void RunLog::outputFailed(const Simulation& sim, const OutputError& e) {
  csv_.reset();  // as it is: its last whole row is on disk, a further write would fail again
  j_["output_failure"] = {{"t_s", sim.time()}, {"file", e.path}, {"reason", std::strerror(e.err)}};
  try {
    writeIncomplete(sim);
  } catch (const OutputError&) {
    // The disk is still full: the in-progress summary written at the start stays, and says
    // "complete": false; the error being reported is the first one.
  }
}

void RunLog::terminated(const Simulation& sim, int sig) {
  if (csv_) csv_->close();
  j_["terminated"] = signalName(sig);
  j_["terminated_t_s"] = sim.time();
  writeIncomplete(sim);
}

nlohmann::json RunLog::finish(const Simulation& sim, double duration_s) {
  if (csv_) csv_->close();
  const Scenario& sc = sim.scenario();
  nlohmann::json& j = j_;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const Signals& s = sim.signals();
  j["complete"] = true;
  j["duration_s"] = duration_s;
  j["steps"] = sim.steps();
  j["wall_time_s"] = wall;
  j["real_time_factor"] = wall > 0 ? duration_s / wall : 0.0;
  metrics_->summary(sc, s, j);
  j.update(ledger_->json(j["distance_m"].get<double>(), duration_s));
  events_ = writeEvents(sim, dir_, j);
  writeJson(dir_ + "/summary.json", j);
  return j;
}

namespace {

// The checkpoint interval in steps: a whole multiple of the output interval, so a resumed run's
// rows fall where the uninterrupted run's do. 0 for none; InputError otherwise.
long checkpointSteps(const Scenario& sc, double dt, double every_s) {
  if (every_s == 0) return 0;
  const long out = std::max(1L, std::lround(sc.output_dt_s / dt));
  const double k = every_s / (out * dt);
  // Relative to the count: every_s is a decimal, the output interval a product of two.
  constexpr double kWhole = 1e-9;
  if (!std::isfinite(every_s) || every_s < 0 || std::lround(k) < 1 || std::fabs(k - std::lround(k)) > kWhole * k)
    throw InputError("--checkpoint-every", 0, "not a whole multiple of the output interval (got " + formatTime(every_s) +
                                                  " s, expected a multiple of output_dt " + formatTime(out * dt) + " s)");
  return std::lround(k) * out;
}

}  // namespace

long checkpointSteps(const Scenario& sc, double every_s) { return checkpointSteps(sc, sc.timestep_s, every_s); }

namespace {

// Test-only (tests/cli/test_checkpoint.sh): GRADER_SIM_TEST_KILL_AT_STEP=N kills the process
// with SIGKILL after step N, the way a node failure or Slurm's kill -9 ends a run. 0: never.
long testKillStep() {
  const char* e = std::getenv("GRADER_SIM_TEST_KILL_AT_STEP");
  return e && *e ? std::atol(e) : 0;
}

void saveCheckpoint(Simulation& sim, RunLog& log, const RunOptions& opt) {
  ArchiveWriter w;
  sim.visit(w);
  log.save(w);
  CheckpointHeader h = opt.checkpoint;
  h.every_s = opt.checkpoint_every_s;
  h.steps = sim.steps();
  h.t_s = sim.time();
  writeCheckpoint(log.dir(), h, w.data());
}

}  // namespace

nlohmann::json runScenario(const Scenario& sc, const std::string& modelsDir, const RunOptions& opt) {
  Simulation sim(sc, modelsDir);  // all input errors surface here, before any file is written
  const double dt = sim.model()->opt.timestep;
  const long ckSteps = checkpointSteps(sc, dt, opt.checkpoint_every_s);
  std::unique_ptr<ArchiveReader> resume;
  if (opt.resume) {
    resume = std::make_unique<ArchiveReader>(opt.resume->payload.data(), opt.resume->payload.size());
    try {
      sim.visit(*resume);
    } catch (const ArchiveError& e) {
      throw InputError(opt.out_dir + "/" + kCheckpointFile, 0, std::string("damaged checkpoint: it ") + e.what());
    }
  }
  RunLog log(sim, opt, resume.get());
  const long nSteps = std::lround(sc.duration_s / dt);
  const long killAt = testKillStep();
  const auto t0 = std::chrono::steady_clock::now();
  const bool tty = opt.progress && isatty(STDERR_FILENO);
  int stopped = 0;  // the signal that stopped the run at the end of a step
  try {
    if (!opt.resume) {
      sim.settle();
      log.begin(sim);
    }
    for (StepObserver* o : opt.observers) o->begin(sim);
    for (long k = sim.steps() + 1; k <= nSteps; ++k) {
      if (opt.poll && k % 500 == 0) opt.poll();
      if ((stopped = stopRequested()) != 0) break;
      sim.step();
      for (StepObserver* o : opt.observers) o->onStep(sim);
      log.onStep(sim);
      if (ckSteps > 0 && k % ckSteps == 0 && k < nSteps) saveCheckpoint(sim, log, opt);
      if (k == killAt) ::raise(SIGKILL);
      if (tty && k % 2500 == 0) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char detail[48];
        std::snprintf(detail, sizeof detail, "%.1f / %.1f s", k * dt, sc.duration_s);
        drawProgress(double(k) / nSteps, el * (nSteps - k) / k, detail);
      }
    }
  } catch (const SimulationError& e) {
    for (StepObserver* o : opt.observers) o->end(sim, false);
    log.fail(sim, e);
    if (opt.events) *opt.events = log.events();
    if (tty) std::fprintf(stderr, "\n");
    throw;
  } catch (const OutputError& e) {
    for (StepObserver* o : opt.observers) o->end(sim, false);
    log.outputFailed(sim, e);
    if (tty) std::fprintf(stderr, "\n");
    throw;
  }
  if (tty) clearProgress();
  if (const int sig = stopped) {
    for (StepObserver* o : opt.observers) o->end(sim, false);
    try {
      // Stopped at the end of a step: a checkpoint there loses nothing (a requeued task resumes).
      if (ckSteps > 0) saveCheckpoint(sim, log, opt);
      log.terminated(sim, sig);
    } catch (const OutputError& e) {
      log.outputFailed(sim, e);
      throw;
    }
    throw Terminated(sig, std::string("terminated by ") + signalName(sig) + " at t=" + formatTime(sim.time()) +
                              " s: " + log.dir() + "/summary.json says \"complete\": false");
  }
  for (StepObserver* o : opt.observers) o->end(sim, true);
  nlohmann::json j;
  try {
    j = log.finish(sim, sc.duration_s);
    if (ckSteps > 0 || opt.resume) removeFile(log.dir() + "/" + kCheckpointFile);  // complete: nothing to resume
  } catch (const OutputError& e) {
    log.outputFailed(sim, e);
    throw;
  }
  if (opt.events) *opt.events = log.events();
  if (opt.metrics) j.update(log.metrics().metrics());
  return j;
}

}  // namespace gs
