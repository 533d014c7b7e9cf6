#pragma once
// The hydrostatic front drive (hydrostatic_drive.cpp), as register.cpp hands it to the host.
#include <memory>

#include "core/params.h"
#include "scenario/scenario.h"
#include "sim/front_drive.h"

namespace gs {

// mjtNum in d->userdata: the circuit's state and the ECU link's (ecu_link.h); 0 for none.
int hydrostaticStateSize(HydraulicsConfig config);
// The drive for single_pump_divider or dual_pump_pto; nullptr for none. Throws InputError if the
// model or the parameters do not fit.
std::unique_ptr<FrontDrive> makeHydrostaticDrive(HydraulicsConfig config, const mjModel* m, const ParamSet& p,
                                                 HydraulicsControl control);

}  // namespace gs
