#include "sim/simulation.h"

#include <cmath>
#include <stdexcept>

#include "core/archive.h"
#include "core/input_error.h"
#include "sim/checkpoint.h"
#include "sim/scene_builder.h"

namespace gs {

Simulation::Simulation(const Scenario& sc, const std::string& modelsDir)
    : sc_(sc),
      modelsDir_(modelsDir),
      fallLimit_(sc.params.get("sim.fall_limit_m")),
      maxDofSpeed_(sc.params.get("sim.max_dof_speed")),
      maxEngineRpm_(sc.params.get("sim.max_engine_speed_rpm")),
      run_(HillStart(HillStartParams{sc.params.get("hill_start.inching_rate_pct_per_s"),
                                     sc.params.get("hill_start.brake_release_time_s"),
                                     sc.params.get("hill_start.spin_slip")}),
           EventMonitor(sc.params)) {
  buildRoadProfile(sc_.terrain, sc_.params, sc_.file);  // as the scene builds it
  model_ = compileScene(sc, modelsDir);
  try {
    vehicle_ = std::make_unique<Vehicle>(model_, sc.params, sc_.terrain, sc.initial, modelsDir + "/grader.xml");
    applyVehicleParams(model_, vehicle_->ids(), sc.params);
    data_ = mj_makeData(model_);
    frontDrive_ = makeFrontDrive(sc.hydraulics, model_, sc.params, sc.hydraulics_control);
    vehicle_->reset(model_, data_);
    if (frontDrive_) frontDrive_->reset(model_, data_);
    run_.posedQpos.assign(data_->qpos, data_->qpos + model_->nq);  // reset() ran mj_forward on it
  } catch (...) {
    if (data_) mj_deleteData(data_);
    mj_deleteModel(model_);
    throw;
  }
}

mjModel* Simulation::compileVisualModel() const {
  mjModel* m = compileScene(sc_, modelsDir_, MachineModel::Visual);
  try {
    applyVehicleParams(m, VehicleIds::resolve(m, modelsDir_ + "/grader.xml"), sc_.params);
  } catch (...) {
    mj_deleteModel(m);
    throw;
  }
  return m;
}

class Simulation::State {
 public:
  State(const mjModel* m, const Run& r) : model(m), data(mj_makeData(m)), run(r) {}
  ~State() { mj_deleteData(data); }
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  const mjModel* model;
  mjData* data;
  std::unique_ptr<Vehicle> vehicle;
  Run run;
};

std::shared_ptr<const Simulation::State> Simulation::saveState() const {
  auto s = std::make_shared<State>(model_, run_);
  mj_copyData(s->data, model_, data_);
  s->vehicle = std::make_unique<Vehicle>(*vehicle_);
  return s;
}

void Simulation::loadState(const State& s) {
  if (s.model != model_) throw std::invalid_argument("load_state: a state of another Simulation (expected one this Simulation saved)");
  mj_copyData(data_, model_, s.data);
  *vehicle_ = *s.vehicle;
  run_ = s.run;
}

// Everything saveState() copies.
template <class Ar>
void Simulation::visit(Ar& ar) {
  visitData(ar, model_, data_);
  ar(*vehicle_);
  run_.visit(ar);
}
template void Simulation::visit(ArchiveWriter&);
template void Simulation::visit(ArchiveReader&);

Simulation::~Simulation() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void Simulation::settle() {
  OperatorInputs hold;
  // A hill start begins from a machine parked on the grade with its drive engaged (issue 25): the
  // first row's gear, mode and AWD button, the inching pedal down (transmission clutch open) and
  // the engine at idle; so an AWD machine's front hydrostat holds its share of the slope from the
  // start instead of engaging after the tandem brakes have let it slide.
  const OperatorInputs first = sc_.schedule.at(0);
  if (first.hill_start) {
    hold.gear = first.gear;
    hold.mode = first.mode;
    hold.awd = first.awd;
    hold.direction = first.direction;
    hold.inching_pct = 100;
  }
  hold.brake_pct = 100;
  const double settle = sc_.params.get("sim.settle_time_s");
  const double dt = model_->opt.timestep;
  double t = 0;
  try {
    for (; t < settle; t += dt) step(hold);
  } catch (const SimulationError& e) {
    // Labelled as settle time: the schedule's clock has not started, so the time is given
    // before t = 0 (t - settle_time_s), and the cause says so.
    throw SimulationError(t + dt - settle, "while settling before t = 0 (sim.settle_time_s " + formatTime(settle) + " s, brakes on): " + e.cause);
  }
  // The schedule starts at t = 0 with the machine resting on its tyres; states carry over.
  data_->time = 0;
  run_.steps = 0;
  vehicle_->afterStep(model_, data_);  // signals at t = 0
  run_.signals = vehicle_->signals();
  run_.signals.hyd = run_.hyd;
  run_.signals.drive_detail = run_.driveDetail;
  // The t = 0 row shows the schedule's inputs at t = 0, not the settle's held brakes; a hill
  // start begins as it settled, brakes held and the inching pedal down (hill_start.h).
  run_.signals.in = inputsAt(nullptr);
  if (run_.signals.in.hill_start) {
    run_.signals.in.brake_pct = hold.brake_pct;
    run_.signals.in.inching_pct = 100;
  }
  run_.monitor = EventMonitor(sc_.params);
  run_.monitor.begin(run_.signals);
  run_.settled = true;
}

OperatorInputs Simulation::inputsAt(std::size_t* hint) const {
  OperatorInputs in = sc_.schedule.at(data_->time, hint);
  run_.override_.applyTo(in);
  return in;
}

void Simulation::step() { step(inputsAt(&run_.scheduleHint)); }

void Simulation::step(const OperatorInputs& scheduled) {
  const double dt = model_->opt.timestep;
  OperatorInputs in = scheduled;
  if (in.hill_start) {
    // The operator acts on what the machine did in the last step (its brakes and wheel slip).
    if (!run_.hillStartOn) run_.hillStart.reset();
    const Signals& s = run_.signals;
    const double brakeRear = s.brake_torque_Nm[RL_F] + s.brake_torque_Nm[RL_B] + s.brake_torque_Nm[RR_F] + s.brake_torque_Nm[RR_B];
    const double slipRear = 0.25 * (s.slip[RL_F] + s.slip[RL_B] + s.slip[RR_F] + s.slip[RR_B]);
    run_.hillStart.apply(brakeRear, slipRear, dt, &in.brake_pct, &in.inching_pct);
  }
  run_.hillStartOn = in.hill_start;
  // Kept apart from data_->time: MuJoCo resets mjData (time 0) when it finds a bad state.
  run_.stepEndTime = data_->time + dt;
  mj_step1(model_, data_);
  mju_copy(run_.posedQpos.data(), data_->qpos, model_->nq);
  double pumpLoad = 0;
  if (frontDrive_) {
    FrontDriveInput fi;
    fi.dt_s = dt;
    fi.in = &in;
    fi.prev = &run_.signals;
    fi.engine_speed_radps = vehicle_->engineSpeedRadps();
    pumpLoad = frontDrive_->compute(model_, data_, fi, run_.hyd, run_.driveDetail.data());
  }
  try {
    vehicle_->beforeStep(model_, data_, in, dt, pumpLoad);
  } catch (const SimulationError&) {
    throw;
  } catch (const std::exception& e) {
    // The powertrain and tyres reject non-finite states (std::invalid_argument): that is a
    // diverged simulation (exit 3 with the time), not a program error.
    throw SimulationError(run_.stepEndTime, std::string("vehicle model: ") + e.what());
  }
  mj_step2(model_, data_);
  vehicle_->afterStep(model_, data_);
  run_.signals = vehicle_->signals();
  run_.signals.hyd = run_.hyd;
  run_.signals.drive_detail = run_.driveDetail;
  ++run_.steps;
  checkHealth();
  if (run_.settled) run_.monitor.step(run_.signals);
}

void Simulation::checkHealth() {
  const mjData* d = data_;
  const double t = run_.stepEndTime;
  // MuJoCo resets the state when it finds NaN or huge values; its warning counters survive.
  auto dof = [&](int w) { return " (degree of freedom " + std::to_string(d->warning[w].lastinfo) + ")"; };
  if (d->warning[mjWARN_BADQPOS].number > 0)
    throw SimulationError(t, "MuJoCo reported a bad position (NaN or huge)" + dof(mjWARN_BADQPOS));
  if (d->warning[mjWARN_BADQVEL].number > 0)
    throw SimulationError(t, "MuJoCo reported a bad velocity (NaN or huge)" + dof(mjWARN_BADQVEL));
  if (d->warning[mjWARN_BADQACC].number > 0)
    throw SimulationError(t, "MuJoCo reported bad acceleration (the state diverged)" + dof(mjWARN_BADQACC));
  if (d->warning[mjWARN_CONTACTFULL].number > 0 || d->warning[mjWARN_CNSTRFULL].number > 0)
    throw SimulationError(t, "MuJoCo ran out of contact/constraint memory");
  for (int i = 0; i < model_->nq; ++i)
    if (!std::isfinite(d->qpos[i])) throw SimulationError(t, "NaN or Inf in the position state");
  for (int i = 0; i < model_->nv; ++i)
    if (!std::isfinite(d->qvel[i]) || std::fabs(d->qvel[i]) > maxDofSpeed_)
      throw SimulationError(t, "runaway velocity in degree of freedom " + std::to_string(i));
  const Signals& s = run_.signals;
  // Below the terrain by more than a wheel diameter: it fell off the edge of the world or
  // through the ground; nothing after that is meaningful.
  if (s.z_m < terrainHeight(sc_.terrain, s.x_m) - fallLimit_)
    throw SimulationError(t, "the machine left the terrain (tandem centre at z = " +
                                       std::to_string(s.z_m) + " m)");
  if (!std::isfinite(s.engine_speed_rpm) || std::fabs(s.engine_speed_rpm) > maxEngineRpm_)
    throw SimulationError(t, "engine speed diverged");
}

}  // namespace gs
