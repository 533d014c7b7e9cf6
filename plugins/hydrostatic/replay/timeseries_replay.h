#pragma once
// A grader-sim timeseries.csv as the input log of `grader-sim ecu-replay`: the controller's
// J1939 frames and sensors rebuilt from the logged signals with the same mapping the machine
// uses (plugins/hydrostatic/binding/ecu_link.h, makeEcuInput).
#include <string>

#include "core/params.h"
#include "hydrostatic/replay/replay_log.h"

namespace gs {

// Whether the first header row of `path` is a grader-sim timeseries (false when unreadable: the
// log parser then says what is wrong).
bool fileIsGraderTimeseries(const std::string& path);

// One controller cycle per CSV row. Inputs from the row (throttle, brake, gear, mode, AWD
// button); engine speed from the row; engine torque, engaged gear, vehicle speed and the circuit
// sensors (motor speeds, pump ports A/B, pump stroke = pump_displacement_cc /
// pump.max_displacement_cc) from the row before, as on the machine. In creep (mode 3, gear 0)
// the lever direction, not logged, is taken from the sign of the vehicle speed (forward at rest).
EcuLog ecuLogFromTimeseries(const std::string& path, const ParamSet& p);

}  // namespace gs
