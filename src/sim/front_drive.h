#pragma once
// The seam between the host and a front-axle drive plugin (plugins/hydrostatic/). MuJoCo 2.2.2
// has no engine-plugin API (mjpPlugin came in 2.3), so this is our own, shaped like it:
// created for a model (bound by names), reset per mjData, computed once per step between
// mj_step1 and mj_step2. Data flows one way: the plugin reads the machine's signals of the
// previous step (as an ECU reads CAN frames) and the engine speed at the start of this step,
// writes its actuator commands into d->ctrl, and returns its load torque on the engine shaft,
// which the powertrain then takes in the same step.
#include <mujoco/mujoco.h>

#include <memory>

#include "core/params.h"
#include "scenario/scenario.h"
#include "sim/signals.h"

namespace gs {

struct FrontDriveInput {
  double dt_s = 0;
  const OperatorInputs* in = nullptr;  // operator inputs of this step
  const Signals* prev = nullptr;       // the machine's signals after the previous step
  double engine_speed_radps = 0;       // engine speed at the start of this step
};

class FrontDrive {
 public:
  virtual ~FrontDrive() = default;
  virtual void reset(const mjModel* m, mjData* d) = 0;
  // Computes the circuit (and controller) for one step; fills `out`; returns the pump load
  // torque on the engine shaft [Nm]. Throws SimulationError on divergence.
  virtual double compute(const mjModel* m, mjData* d, const FrontDriveInput& in,
                         HydraulicSignals& out) = 0;
};

// Number of mjtNum the plugin keeps in d->userdata (its state per mjData, so mj_copyData and
// mj_resetData copy and clear it); the scene builder reserves it with <size nuserdata>.
int frontDriveStateSize(HydraulicsConfig config);

// Creates the plugin for the scenario's configuration; nullptr for "none". Throws InputError if
// the model or the parameters do not fit the configuration.
// `control`: ecu (the AWD controller commands the circuit) or manual (the schedule does).
std::unique_ptr<FrontDrive> makeFrontDrive(HydraulicsConfig config, const mjModel* m,
                                           const ParamSet& p,
                                           HydraulicsControl control = HydraulicsControl::Ecu);

}  // namespace gs
