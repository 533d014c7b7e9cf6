#include "hydrostatic/charge_pump.h"

#include <algorithm>
#include <cmath>

#include "hydrostatic/hydro_units.h"
#include "hydrostatic/smooth.h"

namespace gs::hyd {

ChargePumpParams ChargePumpParams::from(const ParamSet& ps) {
  ChargePumpParams p;
  p.displacement_m3_per_rad = ccToM3PerRad(ps.get("charge.displacement_cc"));
  p.pressure_Pa = ps.get("charge.pressure_bar") * kPaPerBar;
  p.volumetric_efficiency = ps.get("charge.volumetric_efficiency");
  p.hydromechanical_efficiency = ps.get("charge.hydromechanical_efficiency");
  p.friction_noload_Nm = ps.get("charge.friction_noload_Nm");
  p.friction_threshold_radps = ps.get("pump.friction_speed_threshold_rpm") * kRadpsPerRpm;
  p.nominal_speed_radps = ps.get("pump.nominal_speed_rpm") * kRadpsPerRpm;
  p.relief_gain = lpmPerBarToSI(ps.get("charge.relief_gain_lpm_per_bar"));
  return p;
}

ChargePump::ChargePump(const ChargePumpParams& p) : p_(p) {
  // eq. 2.11 / 2.18 at charge pressure and nominal speed.
  k_leak_ = (1.0 - p.volumetric_efficiency) * p.displacement_m3_per_rad * p.nominal_speed_radps /
            p.pressure_Pa;
  const double tf = p.displacement_m3_per_rad * p.pressure_Pa * (1.0 / p.hydromechanical_efficiency - 1.0);
  k_tp_ = std::max(0.0, tf - p.friction_noload_Nm) / p.pressure_Pa;
}

double ChargePump::frictionTorque(double p_c, double w) const {  // eq. 2.19
  return (p_.friction_noload_Nm + k_tp_ * std::fabs(p_c)) * frictionSign(w, p_.friction_threshold_radps).v;
}

}  // namespace gs::hyd
