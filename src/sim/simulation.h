#pragma once
// One simulated machine: the compiled scene, its mjData and the vehicle binding. Stepped as
// mj_step1 -> vehicle (powertrain, brakes, tyres) -> mj_step2, per mjData, no global callbacks.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "operator/hill_start.h"
#include "sim/drive_registry.h"
#include "sim/event_monitor.h"
#include "sim/input_override.h"
#include "sim/vehicle.h"

namespace gs {

class Simulation {
 public:
  Simulation(const Scenario& sc, const std::string& modelsDir);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Lets the machine settle on its tyres (brakes on, neutral) and sets the clock to t = 0.
  void settle();
  // One step with the scheduled inputs (and the live override); throws SimulationError on divergence.
  void step();
  // Live operator inputs over the schedule from the next step on (input_override.h); checked
  // first (std::invalid_argument), merged with what was set before.
  void overrideInputs(const InputOverride& o) {
    o.check();
    run_.override_.merge(o);
  }
  void clearOverride() { run_.override_ = InputOverride{}; }
  // The inputs the next step() will use: the schedule's at this time under the override.
  OperatorInputs currentInputs() const { return inputsAt(nullptr); }
  // One step with given inputs (tests, rigs).
  void step(const OperatorInputs& in);

  double time() const { return data_->time; }
  const Signals& signals() const { return run_.signals; }
  bool hasFrontDrive() const { return frontDrive_ != nullptr; }
  // The physics model: the scene without the machine's drawn-only geoms (machine_mjcf.h).
  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  // The qpos that data()'s frames (xpos, xmat, geom and site frames) were computed from: the
  // positions at the last mj_step1, one step behind data()->qpos once mj_step2 has integrated.
  // A renderer poses its own model from these, so it draws what the physics saw.
  const mjtNum* posedQpos() const { return run_.posedQpos.data(); }
  // The same scene with every geom of the MJCF, adjusted by the same parameters (mass, centre of
  // mass): the same bodies, joints and qpos layout, for renderers. Caller owns it.
  mjModel* compileVisualModel() const;
  Vehicle& vehicle() { return *vehicle_; }
  const Scenario& scenario() const { return sc_; }
  long steps() const { return run_.steps; }
  // The run monitor (event_monitor.h), fed every step after settle(): its open episodes (for a
  // HUD), and every event so far with what is still open closed at the present time.
  const EventMonitor& monitor() const { return run_.monitor; }
  std::vector<Event> events() const { return run_.monitor.eventsAt(data_->time); }

  // Everything that evolves, copied (issue 26): MuJoCo's data (the front drive keeps its whole
  // state in d->userdata), the vehicle (powertrain, tyres, brakes, load car), the hill start, the
  // schedule's position, the input override, the signals, the step count and the run monitor. loadState() of a
  // state this Simulation saved puts it back exactly: stepping on gives the same bytes as the run
  // it was taken from (a warm start to branch from). std::invalid_argument for another model's.
  class State;
  std::shared_ptr<const State> saveState() const;
  void loadState(const State& s);
  // The same state, field by field, for a checkpoint file (sim/checkpoint.h, core/archive.h):
  // saved with ArchiveWriter, loaded with ArchiveReader into a Simulation of the same scenario.
  template <class Ar>
  void visit(Ar& ar);

 private:
  void checkHealth();
  OperatorInputs inputsAt(std::size_t* scheduleHint) const;
  Scenario sc_;
  std::string modelsDir_;
  // Divergence limits (sim.*), read once rather than looked up every step.
  double fallLimit_, maxDofSpeed_, maxEngineRpm_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::unique_ptr<Vehicle> vehicle_;
  std::unique_ptr<FrontDrive> frontDrive_;
  // What a step changes besides mjData and the vehicle, in one place: saveState() and loadState()
  // copy it whole, visit() (checkpoints) lists it once.
  struct Run {
    Run(const HillStart& h, const EventMonitor& m) : hillStart(h), monitor(m) {}
    std::vector<mjtNum> posedQpos;
    HillStart hillStart;
    bool hillStartOn = false;
    FrontDriveSignals hyd;
    std::array<double, kMaxDriveColumns> driveDetail{};
    Signals signals;
    std::size_t scheduleHint = 0;
    InputOverride override_;
    long steps = 0;
    EventMonitor monitor;
    bool settled = false;      // the monitor watches from t = 0 on
    double stepEndTime = 0;    // simulated time at the end of the step in progress
    template <class Ar>
    void visit(Ar& ar) {
      ar(posedQpos, hillStart, hillStartOn, hyd, driveDetail, signals, scheduleHint, override_, steps, monitor, settled,
         stepEndTime);
    }
  };
  Run run_;
};

}  // namespace gs
