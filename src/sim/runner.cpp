#include "sim/runner.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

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

RunLog::RunLog(const Simulation& sim, const RunOptions& opt)
    : dir_(opt.out_dir), metrics_(std::make_unique<RunMetrics>()) {
  const Scenario& sc = sim.scenario();
  makeDirs(dir_);
  lock_ = std::make_unique<DirLock>(dir_);
  // In progress first: from here on a kill leaves a summary that says the run is not complete.
  writeJson(dir_ + "/summary.json", {{"scenario", sc.name}, {"complete", false}, {"in_progress", true}});
  if (opt.write_csv) csv_ = std::make_unique<TimeseriesWriter>(dir_ + "/timeseries.csv");
  else removeFile(dir_ + "/timeseries.csv");  // an older run's rows are not this run's
  removeFile(dir_ + "/events.csv");  // nor its events: this run's are written at its end
  const double dt = sim.model()->opt.timestep;
  every_ = std::max(1L, std::lround(sc.output_dt_s / dt));
  dt_ = dt;
  ledger_ = std::make_unique<EnergyLedger>(sc.params.get("fuel.density_kg_per_l"),
                                           sc.params.get("fuel.lower_heating_value_MJ_per_kg") * 1e6);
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

nlohmann::json runScenario(const Scenario& sc, const std::string& modelsDir, const RunOptions& opt) {
  Simulation sim(sc, modelsDir);  // all input errors surface here, before any file is written
  RunLog log(sim, opt);
  const double dt = sim.model()->opt.timestep;
  const long nSteps = std::lround(sc.duration_s / dt);
  const auto t0 = std::chrono::steady_clock::now();
  const bool tty = opt.progress && isatty(STDERR_FILENO);
  int stopped = 0;  // the signal that stopped the run at the end of a step
  try {
    sim.settle();
    log.begin(sim);
    for (StepObserver* o : opt.observers) o->begin(sim);
    for (long k = 1; k <= nSteps; ++k) {
      if (opt.poll && k % 500 == 0) opt.poll();
      if ((stopped = stopRequested()) != 0) break;
      sim.step();
      for (StepObserver* o : opt.observers) o->onStep(sim);
      log.onStep(sim);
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
  } catch (const OutputError& e) {
    log.outputFailed(sim, e);
    throw;
  }
  if (opt.events) *opt.events = log.events();
  if (opt.metrics) j.update(log.metrics().metrics());
  return j;
}

}  // namespace gs
