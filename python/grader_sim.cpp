// The Python module grader_sim (docs/python.md): a Simulation stepped from Python, its signals
// and record under timeseries.csv's column names (the same table, sim/timeseries.h), live
// operator inputs over the schedule, and run() / sweep() as the CLI's run and sweep.
// The GIL is released while the machine steps; each Simulation steps on one thread at a time.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/input_error.h"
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

class PySimulation {
 public:
  explicit PySimulation(const Scenario& sc)
      : sim_(std::make_unique<Simulation>(sc, modelsDir())),
        every_(std::max(1L, std::lround(sc.output_dt_s / sim_->model()->opt.timestep))) {}

  void settle() {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    settleLocked();
  }

  void step(long n) {
    if (n < 0) throw std::invalid_argument("step: n must be >= 0 (got " + std::to_string(n) + ")");
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    if (!settled_) settleLocked();
    for (long k = 0; k < n; ++k) stepLocked();
  }

  // Steps until the clock reaches t (to within a millionth of a step, so that run_until(2) ends
  // at the step that prints as 2.0000 however the sum of steps rounded).
  void runUntil(double t) {
    if (!std::isfinite(t)) throw std::invalid_argument("run_until: t must be finite (got " + std::to_string(t) + ")");
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lk(mu_);
    if (!settled_) settleLocked();
    const double eps = 1e-6 * sim_->model()->opt.timestep;
    while (sim_->time() < t - eps) stepLocked();
  }

  py::dict signals() const {
    std::lock_guard<std::mutex> lk(mu_);
    py::dict d;
    const Signals& s = sim_->signals();
    for (const TimeseriesColumn& c : timeseriesColumns()) d[c.name] = c.value(s);
    return d;
  }

  py::dict record() const {
    std::lock_guard<std::mutex> lk(mu_);
    const auto& cols = timeseriesColumns();
    const std::size_t nc = cols.size(), nr = rec_.size() / nc;
    py::dict d;
    for (std::size_t c = 0; c < nc; ++c) {
      py::array_t<double> a(static_cast<py::ssize_t>(nr));
      double* p = a.mutable_data();
      for (std::size_t r = 0; r < nr; ++r) p[r] = rec_[r * nc + c];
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

  const Simulation& sim() const { return *sim_; }

 private:
  void settleLocked() {
    if (settled_) throw std::logic_error("settle: the machine has already settled (once, before t = 0)");
    sim_->settle();
    settled_ = true;
    sample();
  }
  void stepLocked() {
    sim_->step();
    if (sim_->steps() % every_ == 0) sample();  // the rows of timeseries.csv (sim/runner.cpp)
  }
  void sample() {
    const Signals& s = sim_->signals();
    for (const TimeseriesColumn& c : timeseriesColumns()) rec_.push_back(c.value(s));
  }

  std::unique_ptr<Simulation> sim_;
  long every_;
  bool settled_ = false;
  std::vector<double> rec_;  // one row of every column per output sample
  mutable std::mutex mu_;  // one stepping thread at a time; readers wait for the step to end
};

py::object runScenarioPy(const std::string& path, std::optional<std::string> outDir) {
  nlohmann::json summary;
  {
    py::gil_scoped_release nogil;
    const Scenario sc = loadScenario(path, modelsDir());
    RunOptions opt;
    opt.out_dir = outDir ? *outDir : "out/" + sc.name;  // the CLI's default
    summary = runScenario(sc, modelsDir(), opt);
  }
  return toPython(summary);
}

py::dict sweepPy(const std::string& file, int jobs, std::optional<std::string> outDir) {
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

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init([](const std::string& path) { return new PySimulation(loadScenario(path, modelsDir())); }),
           py::arg("scenario_path"), "load a scenario file (InputError when it is bad)")
      .def_static("from_string", [](const std::string& xml) {
            return new PySimulation(scenarioFromString(xml, "<string>", loadDefaultParams(modelsDir())));
          }, py::arg("xml"), "a scenario from XML text; messages name it <string>")
      .def("settle", &PySimulation::settle,
           "let the machine settle on its tyres (brakes on, sim.settle_time_s) and start the clock "
           "at t = 0; the first step() does it when not called")
      .def("step", &PySimulation::step, py::arg("n") = 1, "advance n physics steps")
      .def("run_until", &PySimulation::runUntil, py::arg("t"), "advance until the clock reads t [s]")
      .def_property_readonly("time", [](const PySimulation& s) { return s.sim().time(); }, "simulated time [s]")
      .def_property_readonly("timestep", [](const PySimulation& s) { return s.sim().model()->opt.timestep; })
      .def_property_readonly("output_dt", [](const PySimulation& s) { return s.sim().scenario().output_dt_s; })
      .def_property_readonly("duration", [](const PySimulation& s) { return s.sim().scenario().duration_s; })
      .def_property_readonly("name", [](const PySimulation& s) { return s.sim().scenario().name; })
      .def_property_readonly("steps", [](const PySimulation& s) { return s.sim().steps(); })
      .def("signals", &PySimulation::signals, "every timeseries.csv column now, as a dict")
      .def("record", &PySimulation::record,
           "every timeseries.csv column at output_dt since t = 0, as numpy arrays")
      .def("set_inputs",
           [](PySimulation& s, std::optional<double> throttle, std::optional<int> gear, std::optional<double> brake,
              std::optional<double> steer_deg, std::optional<bool> awd, std::optional<double> blade_force_N,
              std::optional<double> inching, std::optional<bool> diff_lock, std::optional<std::string> mode,
              std::optional<int> direction) {
             InputOverride o;
             o.throttle_pct = throttle;
             o.gear = gear;
             o.brake_pct = brake;
             o.steer_deg = steer_deg;
             o.awd = awd;
             o.blade_force_N = blade_force_N;
             o.inching_pct = inching;
             o.diff_lock = diff_lock;
             if (mode) o.mode = modeFromName(*mode);
             o.direction = direction;
             s.setInputs(o);
           },
           py::kw_only(), py::arg("throttle") = py::none(), py::arg("gear") = py::none(),
           py::arg("brake") = py::none(), py::arg("steer_deg") = py::none(), py::arg("awd") = py::none(),
           py::arg("blade_force_N") = py::none(), py::arg("inching") = py::none(),
           py::arg("diff_lock") = py::none(), py::arg("mode") = py::none(), py::arg("direction") = py::none(),
           "operator inputs that replace the schedule's from the next step on (the channels given; "
           "the schedule's units and ranges: throttle/brake/inching %, steer_deg, blade_force_N; "
           "ValueError when out of range)")
      .def("clear_inputs", &PySimulation::clearInputs, "hand every channel back to the schedule")
      .def("params", &PySimulation::params, "every resolved parameter (grader-sim params SCENARIO)");

  m.def("run", &runScenarioPy, py::arg("scenario"), py::arg("out_dir") = py::none(),
        "grader-sim run SCENARIO -o OUT_DIR: writes timeseries.csv and summary.json; returns the summary");
  m.def("sweep", &sweepPy, py::arg("sweep_file"), py::arg("jobs") = 0, py::arg("out_dir") = py::none(),
        "grader-sim sweep SWEEP_FILE -j JOBS -o OUT_DIR: writes sweep.csv (the CLI's bytes); returns counts "
        "(runs_failed > 0 is the CLI's exit 3)");
}
