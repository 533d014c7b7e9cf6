// The Python module grader_sim (docs/python.md): a Simulation stepped from Python, its signals
// and record under timeseries.csv's column names (the same table, sim/timeseries.h), live
// operator inputs over the schedule, and run() / sweep() as the CLI's run and sweep.
// The GIL is released while the machine steps; each Simulation steps on one thread at a time.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/input_error.h"
#include "core/stop_signal.h"
#include "scenario/scenario.h"
#include "sim/runner.h"
#include "sim/simulation.h"
#include "sim/timeseries.h"
#include "sweep/sweep.h"

namespace py = pybind11;

namespace gs {

namespace {

// As the CLI (cli/main.cpp): $GRADER_SIM_MODELS or the source tree's models/.
std::string modelsDir() {
  const char* env = std::getenv("GRADER_SIM_MODELS");
  return env && *env ? env : GRADER_SIM_MODELS_DIR;
}

py::object toPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

Mode modeFromName(const std::string& s) {
  if (s == "park") return Mode::Park;
  if (s == "work") return Mode::Work;
  if (s == "travel") return Mode::Travel;
  if (s == "creep") return Mode::Creep;
  throw std::invalid_argument("unknown mode (got \"" + s + "\", expected park, work, travel or creep)");
}

// A path argument: str or os.PathLike (pathlib.Path), decoded by os.fspath; bytes and a NUL byte
// (which the C++ side would cut the path at) are refused.
std::string pathArg(const py::handle& p, const char* what) {
  const py::object s = py::module_::import("os").attr("fspath")(p);
  if (!py::isinstance<py::str>(s))
    throw py::type_error(std::string(what) + ": expected str or os.PathLike of str (got " + std::string(py::str(s.get_type().attr("__name__"))) + ")");
  const std::string v = s.cast<std::string>();
  if (v.find('\0') != std::string::npos) throw py::value_error(std::string(what) + ": the path holds a NUL byte");
  return v;
}
std::optional<std::string> optPathArg(const py::object& p, const char* what) {
  if (p.is_none()) return std::nullopt;
  return pathArg(p, what);
}

// Strict argument types: Python's bool is an int and any object has a truth value, so pybind11
// alone would take gear=True, awd=2 or diff_lock=0.5.
std::optional<double> number(const py::object& v, const char* what) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
    throw py::type_error(std::string(what) + ": expected a number (got " + std::string(py::str(v.get_type().attr("__name__"))) + ")");
  return v.cast<double>();
}
std::optional<int> integer(const py::object& v, const char* what) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v))
    throw py::type_error(std::string(what) + ": expected an int (got " + std::string(py::str(v.get_type().attr("__name__"))) + ")");
  return v.cast<int>();
}
std::optional<bool> flag(const py::object& v, const char* what) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) {
    const long x = v.cast<long>();
    if (x == 0 || x == 1) return x == 1;
    throw py::value_error(std::string(what) + " out of range (got " + std::to_string(x) + ", expected 0 or 1, False or True)");
  }
  throw py::type_error(std::string(what) + ": expected a bool or 0/1 (got " + std::string(py::str(v.get_type().attr("__name__"))) + ")");
}

// Steps run in blocks with the GIL released; between blocks the GIL is taken back and Python's
// signal handlers run (Ctrl-C raises KeyboardInterrupt within a block's time, ~0.1 s at most).
constexpr long kStepBlock = 500;

class PySimulation {
 public:
  // record: -1 every output row, 0 none, N > 0 the last N rows.
  PySimulation(const Scenario& sc, long recordRows)
      : sim_(std::make_unique<Simulation>(sc, modelsDir())),
        every_(std::max(1L, std::lround(sc.output_dt_s / sim_->model()->opt.timestep))),
        recordRows_(recordRows) {}

  void settle() {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    settleLocked();
  }

  void step(long n) {
    if (n < 0) throw std::invalid_argument("step: n must be >= 0 (got " + std::to_string(n) + ")");
    stepBlocks([&] { return n-- > 0; });
  }

  // Steps until the clock reaches t (to within a millionth of a step, so that run_until(2) ends
  // at the step that prints as 2.0000 however the sum of steps rounded).
  void runUntil(double t) {
    if (!std::isfinite(t)) throw std::invalid_argument("run_until: t must be finite (got " + std::to_string(t) + ")");
    const double eps = 1e-6 * sim_->model()->opt.timestep;
    stepBlocks([&] { return sim_->time() < t - eps; });
  }

  // The run monitor's events so far (docs/events.md), what is still open closed at the present time.
  py::list events() const {
    std::vector<Event> ev;
    {
      std::lock_guard<std::mutex> lk(mu_);
      ev = sim_->events();
    }
    py::list out;
    for (const Event& e : ev) {
      py::dict d;
      d["start_s"] = e.start_s;
      d["end_s"] = e.end_s;
      d["kind"] = toString(e.kind);
      d["where"] = e.where;
      d["tag"] = e.tag;
      d["peak"] = e.peak;
      d["peak_unit"] = e.unit;
      d["defect"] = e.defect;
      d["explanation"] = e.text;
      out.append(d);
    }
    return out;
  }

  py::dict signals() const {
    std::lock_guard<std::mutex> lk(mu_);
    if (!settled_)
      throw std::logic_error("signals: the machine has not settled yet (no t = 0 state; call settle() or step() first)");
    py::dict d;
    const Signals& s = sim_->signals();
    for (const TimeseriesColumn& c : timeseriesColumns()) d[c.name] = c.value(s);
    return d;
  }

  py::dict record() const {
    std::lock_guard<std::mutex> lk(mu_);
    const auto& cols = timeseriesColumns();
    const std::size_t nc = cols.size(), first = recFirst_, nr = rec_.size() / nc - first;
    py::dict d;
    for (std::size_t c = 0; c < nc; ++c) {
      py::array_t<double> a(static_cast<py::ssize_t>(nr));
      double* p = a.mutable_data();
      for (std::size_t r = 0; r < nr; ++r) p[r] = rec_[(first + r) * nc + c];
      d[cols[c].name] = a;
    }
    return d;
  }

  void setInputs(const InputOverride& o) {
    std::lock_guard<std::mutex> lk(mu_);
    sim_->overrideInputs(o);
  }
  void clearInputs() {
    std::lock_guard<std::mutex> lk(mu_);
    sim_->clearOverride();
  }

  py::dict params() const {
    py::dict d;
    for (const auto& [name, par] : sim_->scenario().params.all()) {
      if (par.value.size() == 1) d[name.c_str()] = par.value[0];
      else d[name.c_str()] = py::cast(par.value);
    }
    return d;
  }

  // Read under the lock: another thread may be inside step() (issue 26).
  // The GIL is let go while waiting, so a thread that polls these does not stall the others.
  double time() const {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    return sim_->time();
  }
  long steps() const {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    return sim_->steps();
  }
  bool settled() const {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    return settled_;
  }
  const Simulation& sim() const { return *sim_; }  // immutable parts only (scenario, model options)

  // A warm state to branch from (settle once, then try inputs from there): the whole simulation
  // state (Simulation::saveState) and the record so far.
  struct State {
    std::shared_ptr<const Simulation::State> sim;
    const PySimulation* owner;
    bool settled;
    std::vector<double> rec;
    std::size_t recFirst;
    double t_s;
  };
  State saveState() const {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    checkHealthy();
    return State{sim_->saveState(), this, settled_, rec_, recFirst_, sim_->time()};
  }
  // Back to a saved state: a failure since then is forgotten (the state is the healthy one).
  void loadState(const State& st) {
    if (st.owner != this)
      throw std::invalid_argument("load_state: a state saved by another Simulation (expected one of this Simulation's)");
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    sim_->loadState(*st.sim);
    settled_ = st.settled;
    rec_ = st.rec;
    recFirst_ = st.recFirst;
    failed_.reset();
  }

 private:
  // The first failure sticks: the state it left is not a machine to step again.
  void checkHealthy() const {
    if (failed_)
      throw SimulationError(failed_->t_s, failed_->cause + " (this Simulation failed then and cannot go on; create a new one)");
  }
  template <class More>
  void stepBlocks(More more) {
    for (bool going = true; going;) {
      {
        py::gil_scoped_release nogil;
        std::lock_guard<std::mutex> lk(mu_);
        if (!settled_) settleLocked();
        checkHealthy();
        for (long k = 0; k < kStepBlock && (going = more()); ++k) stepLocked();
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }
  void settleLocked() {
    checkHealthy();
    if (settled_) throw std::logic_error("settle: the machine has already settled (once, before t = 0)");
    guarded([&] { sim_->settle(); });
    settled_ = true;
    sample();
  }
  void stepLocked() {
    guarded([&] { sim_->step(); });
    if (sim_->steps() % every_ == 0) sample();  // the rows of timeseries.csv (sim/runner.cpp)
  }
  template <class F>
  void guarded(F f) {
    try {
      f();
    } catch (const SimulationError& e) {
      failed_ = std::make_unique<SimulationError>(e);
      throw;
    }
  }
  void sample() {
    if (recordRows_ == 0) return;
    const Signals& s = sim_->signals();
    for (const TimeseriesColumn& c : timeseriesColumns()) rec_.push_back(c.value(s));
    if (recordRows_ > 0) {
      // A bounded record keeps the last N rows: the oldest are dropped in batches of N (amortised).
      const std::size_t nc = timeseriesColumns().size(), rows = rec_.size() / nc;
      const std::size_t keep = static_cast<std::size_t>(recordRows_);
      if (rows - recFirst_ > keep) ++recFirst_;
      if (recFirst_ >= keep) {
        rec_.erase(rec_.begin(), rec_.begin() + static_cast<long>(recFirst_ * nc));
        recFirst_ = 0;
      }
    }
  }

  std::unique_ptr<Simulation> sim_;
  long every_;
  long recordRows_;
  bool settled_ = false;
  std::unique_ptr<SimulationError> failed_;
  std::vector<double> rec_;  // one row of every column per output sample
  std::size_t recFirst_ = 0;  // rows before this one are dropped (a bounded record)
  mutable std::mutex mu_;  // one stepping thread at a time; readers wait for the step to end
};

// record=True (every row), False (none) or N >= 1 (the last N rows): strictly typed.
long recordArg(const py::object& r) {
  if (py::isinstance<py::bool_>(r)) return r.cast<bool>() ? -1 : 0;
  if (py::isinstance<py::int_>(r)) {
    const long n = r.cast<long>();
    if (n >= 1) return n;
    throw py::value_error("record out of range (got " + std::to_string(n) + ", expected True, False or a number of rows >= 1)");
  }
  throw py::type_error("record: expected True, False or an int (got " + std::string(py::str(r.get_type().attr("__name__"))) + ")");
}

// run() and sweep() step with the GIL released; this, called from their loops, takes it back
// for a moment to run Python's signal handlers: Ctrl-C stops them as SIGINT stops the CLI
// (whole rows, "terminated" in summary.json), then raises KeyboardInterrupt.
void checkPythonSignals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Clear();  // raised again, as KeyboardInterrupt, once the run has written its files
    requestStop(SIGINT);
  }
}

py::object runScenarioPy(const py::object& pathObj, const py::object& outObj) {
  const std::string path = pathArg(pathObj, "scenario");
  const std::optional<std::string> outDir = optPathArg(outObj, "out_dir");
  nlohmann::json summary;
  {
    py::gil_scoped_release nogil;
    const Scenario sc = loadScenario(path, modelsDir());
    RunOptions opt;
    opt.out_dir = outDir ? *outDir : "out/" + sc.name;  // the CLI's default
    opt.poll = checkPythonSignals;
    clearStop();
    summary = runScenario(sc, modelsDir(), opt);
  }
  return toPython(summary);
}

py::dict sweepPy(const py::object& fileObj, const py::object& jobsObj, const py::object& outObj) {
  const std::string file = pathArg(fileObj, "sweep_file");
  const std::optional<std::string> outDir = optPathArg(outObj, "out_dir");
  const int jobs = integer(jobsObj, "jobs").value_or(0);
  SweepOutcome r;
  std::string out;
  {
    py::gil_scoped_release nogil;
    const SweepSpec spec = loadSweep(file, modelsDir());
    const std::vector<SweepRun> runs = expandSweep(spec);
    SweepOptions o;
    o.models_dir = modelsDir();
    o.jobs = jobs > 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());  // as the CLI
    o.out_dir = out = outDir ? *outDir : "out/sweep_" + spec.name;
    o.quiet = true;
    o.poll = checkPythonSignals;
    clearStop();
    r = runSweep(spec, runs, o);
  }
  py::dict d;
  d["out_dir"] = out;
  d["runs_total"] = r.runs_total;
  d["runs_done"] = r.runs_done;
  d["runs_failed"] = r.runs_failed;
  d["wall_s"] = r.wall_s;
  return d;
}

}  // namespace

}  // namespace gs

PYBIND11_MODULE(grader_sim, m) {
  using namespace gs;
  m.doc() = "grader-sim: a six-wheel motor grader with a hydrostatic AWD (MuJoCo), from Python";

  // InputError: bad input, the CLI's one-line "FILE:LINE: what (got X, expected Y)" message.
  // SimulationError: the run diverged; .t_s [s] and .cause as well as the CLI's message.
  static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<SimulationError> simError(m, "SimulationError", PyExc_RuntimeError);
  // OutputError: an output file of run()/sweep() could not be written whole (disk full, I/O
  // error): the CLI's exit 5; an OSError with .filename and .errno.
  static py::exception<OutputError> outputError(m, "OutputError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(inputError.ptr(), e.what());
    } catch (const SimulationError& e) {
      py::object exc = py::handle(simError.ptr())(py::str(e.what()));
      exc.attr("t_s") = e.t_s;
      exc.attr("cause") = e.cause;
      PyErr_SetObject(simError.ptr(), exc.ptr());
    } catch (const OutputError& e) {
      py::object exc = py::handle(outputError.ptr())(e.err, py::str(e.what()), py::str(e.path));
      PyErr_SetObject(outputError.ptr(), exc.ptr());
    } catch (const Terminated& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });

  m.def("columns", [] {
    std::vector<std::string> names;
    for (const TimeseriesColumn& c : timeseriesColumns()) names.emplace_back(c.name);
    return names;
  }, "the columns of timeseries.csv (and of signals() and record()), in file order");
  m.def("column_formats", [] {
    py::dict d;
    for (const TimeseriesColumn& c : timeseriesColumns()) d[c.name] = c.fmt;
    return d;
  }, "the printf format timeseries.csv prints each column with");

  py::class_<PySimulation::State>(m, "State",
                                  "a Simulation's whole state, from save_state(); only load_state() of the same Simulation takes it")
      .def_property_readonly("time", [](const PySimulation::State& s) { return s.t_s; }, "simulated time it was saved at [s]");
  py::class_<PySimulation>(m, "Simulation")
      .def(py::init([](const py::object& path, const py::object& record) {
             return new PySimulation(loadScenario(pathArg(path, "scenario_path"), modelsDir()), recordArg(record));
           }),
           py::arg("scenario_path"), py::kw_only(), py::arg("record") = true,
           "load a scenario file (str or os.PathLike; InputError when it is bad); record=True keeps every "
           "output row for record(), False none, N the last N rows")
      .def_static("from_string", [](const std::string& xml, const py::object& record) {
            return new PySimulation(scenarioFromString(xml, "<string>", loadDefaultParams(modelsDir())), recordArg(record));
          }, py::arg("xml"), py::kw_only(), py::arg("record") = true, "a scenario from XML text; messages name it <string>")
      .def("settle", &PySimulation::settle,
           "let the machine settle on its tyres (brakes on, sim.settle_time_s) and start the clock "
           "at t = 0; the first step() does it when not called")
      .def("step", &PySimulation::step, py::arg("n") = 1,
           "advance n physics steps (Ctrl-C stops it between blocks of steps: KeyboardInterrupt)")
      .def("run_until", &PySimulation::runUntil, py::arg("t"), "advance until the clock reads t [s] (interruptible as step)")
      .def_property_readonly("time", &PySimulation::time, "simulated time [s]")
      .def_property_readonly("timestep", [](const PySimulation& s) { return s.sim().model()->opt.timestep; })
      .def_property_readonly("output_dt", [](const PySimulation& s) { return s.sim().scenario().output_dt_s; })
      .def_property_readonly("duration", [](const PySimulation& s) { return s.sim().scenario().duration_s; })
      .def_property_readonly("name", [](const PySimulation& s) { return s.sim().scenario().name; })
      .def_property_readonly("steps", &PySimulation::steps)
      .def_property_readonly("settled", &PySimulation::settled, "whether the machine has settled (t = 0 reached)")
      .def("signals", &PySimulation::signals,
           "every timeseries.csv column now, as a dict (RuntimeError before the machine has settled)")
      .def("events", &PySimulation::events,
           "the run monitor's events so far (events.csv's columns, one dict each; docs/events.md)")
      .def("record", &PySimulation::record,
           "every timeseries.csv column at output_dt since t = 0 (or the last N rows: record=N), as numpy arrays")
      .def("set_inputs",
           [](PySimulation& s, const py::object& throttle, const py::object& gear, const py::object& brake,
              const py::object& steer_deg, const py::object& awd, const py::object& blade_force_N,
              const py::object& inching, const py::object& diff_lock, const py::object& mode,
              const py::object& direction, const py::object& wheel_steer_deg, const py::object& lean_deg) {
             InputOverride o;
             o.throttle_pct = number(throttle, "throttle");
             o.gear = integer(gear, "gear");
             o.brake_pct = number(brake, "brake");
             o.steer_deg = number(steer_deg, "steer_deg");
             o.wheel_steer_deg = number(wheel_steer_deg, "wheel_steer_deg");
             o.lean_deg = number(lean_deg, "lean_deg");
             o.awd = flag(awd, "awd");
             o.blade_force_N = number(blade_force_N, "blade_force_N");
             o.inching_pct = number(inching, "inching");
             o.diff_lock = flag(diff_lock, "diff_lock");
             if (!mode.is_none()) {
               if (!py::isinstance<py::str>(mode)) throw py::type_error("mode: expected a str (park, work, travel or creep)");
               o.mode = modeFromName(mode.cast<std::string>());
             }
             o.direction = integer(direction, "direction");
             s.setInputs(o);
           },
           py::kw_only(), py::arg("throttle") = py::none(), py::arg("gear") = py::none(),
           py::arg("brake") = py::none(), py::arg("steer_deg") = py::none(), py::arg("awd") = py::none(),
           py::arg("blade_force_N") = py::none(), py::arg("inching") = py::none(),
           py::arg("diff_lock") = py::none(), py::arg("mode") = py::none(), py::arg("direction") = py::none(),
           py::arg("wheel_steer_deg") = py::none(), py::arg("lean_deg") = py::none(),
           "operator inputs that replace the schedule's from the next step on (the channels given; "
           "the schedule's units and ranges: throttle/brake/inching %, steer_deg (articulation), wheel_steer_deg "
           "(front wheels' mean steer), lean_deg, blade_force_N; "
           "ValueError when out of range, TypeError for a wrong type: gear an int, awd/diff_lock a bool or 0/1)")
      .def("clear_inputs", &PySimulation::clearInputs, "hand every channel back to the schedule")
      .def("save_state", &PySimulation::saveState,
           "the whole state now (MuJoCo's data with the front drive's, powertrain, tyres, brakes, schedule position, "
           "inputs, record): load_state() puts it back, and stepping on gives the same bytes as from the start")
      .def("load_state", &PySimulation::loadState, py::arg("state"),
           "back to a state save_state() of this Simulation returned (ValueError for another's)")
      .def("params", &PySimulation::params, "every resolved parameter (grader-sim params SCENARIO)");

  m.def("run", &runScenarioPy, py::arg("scenario"), py::arg("out_dir") = py::none(),
        "grader-sim run SCENARIO -o OUT_DIR: writes timeseries.csv and summary.json; returns the summary");
  m.def("sweep", &sweepPy, py::arg("sweep_file"), py::arg("jobs") = py::int_(0), py::arg("out_dir") = py::none(),
        "grader-sim sweep SWEEP_FILE -j JOBS -o OUT_DIR: writes sweep.csv (the CLI's bytes); returns counts "
        "(runs_failed > 0 is the CLI's exit 3)");
}
