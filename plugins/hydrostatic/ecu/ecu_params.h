#pragma once
// Loads the ECU calibration (models/params/ecu.xml, names ecu.*) once, outside the step.
// Throws InputError (file:line of the parameter) on a table of the wrong length or an
// inconsistent value; the step itself never checks its parameters again.
#include "core/params.h"
#include "hydrostatic/ecu/ecu.h"

namespace gs::ecu {

// The circuit the controller commands: one pump feeding both motors through the divider
// (single_pump_divider), or one pump per motor (dual_pump_pto: a loop per pump, no divider).
enum class PumpCircuit { SinglePumpDivider, DualPump };

EcuParams loadEcuParams(const ParamSet& ps, PumpCircuit circuit = PumpCircuit::SinglePumpDivider);

}  // namespace gs::ecu
