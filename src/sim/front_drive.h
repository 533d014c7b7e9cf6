#pragma once
// The seam between the host and a front-axle drive plugin (plugins/hydrostatic/). MuJoCo 2.2.2
// has no engine-plugin API (mjpPlugin came in 2.3), so this is our own, shaped like it: the
// plugin registers itself (drive_registry.h) from one file of its own; it is created for a model
// (bound by names), reset per mjData, computed once per step between mj_step1 and mj_step2. Data
// flows one way: the plugin reads the machine's signals of the previous step (as an ECU reads CAN
// frames) and the engine speed at the start of this step, writes its actuator commands into
// d->ctrl, and returns its load torque on the engine shaft, which the powertrain then takes in
// the same step. Nothing in src/ includes the plugin.
#include <mujoco/mujoco.h>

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
  // Computes the drive (and its controller) for one step; fills `out` and `detail` (its own
  // columns, in the order of the table it registered); returns the pump load torque on the
  // engine shaft [Nm]. Throws SimulationError on divergence.
  virtual double compute(const mjModel* m, mjData* d, const FrontDriveInput& in,
                         FrontDriveSignals& out, double* detail) = 0;
};

}  // namespace gs
