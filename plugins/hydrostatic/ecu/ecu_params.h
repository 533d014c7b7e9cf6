#pragma once
// Loads the ECU calibration (models/params/ecu.xml, names ecu.*) once, outside the step.
// Throws InputError (file:line of the parameter) on a table of the wrong length or an
// inconsistent value; the step itself never checks its parameters again.
#include "core/params.h"
#include "hydrostatic/ecu/ecu.h"

namespace gs::ecu {

EcuParams loadEcuParams(const ParamSet& ps);

}  // namespace gs::ecu
