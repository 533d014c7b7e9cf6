#pragma once
// Check valve (make-up check from the charge gallery into a main line): opens when the inlet
// exceeds the outlet by the cracking pressure, opening linear in the excess (thesis 2.5: "valve
// opening linearly proportional to the pressure difference"); closed in reverse. That is the
// relief valve's law (eq. 3.22, same smoothed knee) with the cracking pressure as its setting.
#include "hydrostatic/relief_valve.h"

namespace gs::hyd {

using CheckValve = ReliefValve;  // CheckValve(cracking_Pa, gain_m3ps_per_Pa, smoothing_Pa)

}  // namespace gs::hyd
