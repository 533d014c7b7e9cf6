#include "hydrostatic/variable_pump.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hydrostatic/hydro_units.h"

namespace gs::hyd {

namespace {
std::string fmtBar(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}
}  // namespace

VariablePumpParams VariablePumpParams::from(const ParamSet& ps) {
  VariablePumpParams p;
  p.max_displacement_m3_per_rad = ccToM3PerRad(ps.get("pump.max_displacement_cc"));
  p.max_speed_radps = ps.get("pump.max_speed_rpm") * kRadpsPerRpm;
  p.volumetric_efficiency = ps.get("pump.volumetric_efficiency");
  p.hydromechanical_efficiency = ps.get("pump.hydromechanical_efficiency");
  p.nominal_pressure_Pa = ps.get("pump.nominal_pressure_bar") * kPaPerBar;
  p.nominal_speed_radps = ps.get("pump.nominal_speed_rpm") * kRadpsPerRpm;
  p.leakage_external_fraction = ps.get("pump.leakage_external_fraction");
  p.friction_noload_Nm = ps.get("pump.friction_noload_Nm");
  p.friction_threshold_radps = ps.get("pump.friction_speed_threshold_rpm") * kRadpsPerRpm;
  p.time_constant_s = ps.get("pump.displacement_time_constant_s");
  p.rate_per_s = ps.get("pump.displacement_rate_per_s");
  p.solenoid_start_mA = ps.get("pump.solenoid_start_current_mA");
  p.solenoid_end_mA = ps.get("pump.solenoid_end_current_mA");
  p.fill_zero_Pa = ps.get("pump.fill_zero_bar") * kPaPerBar;
  p.fill_full_Pa = ps.get("pump.fill_full_bar") * kPaPerBar;
  // Reversed edges would make a pump that never fills (delivers nothing at any inlet pressure):
  // both inside their ranges, wrong together (issue 26).
  if (!(p.fill_zero_Pa < p.fill_full_Pa))
    crossParamError(ps, {"pump.fill_zero_bar", "pump.fill_full_bar"},
                    "parameter pump.fill_zero_bar must be below pump.fill_full_bar (got " + fmtBar(ps.get("pump.fill_zero_bar")) + " and " +
                        fmtBar(ps.get("pump.fill_full_bar")) + " bar)");
  return p;
}

VariablePump::VariablePump(const VariablePumpParams& p) : p_(p) {
  // eq. 2.11: total leakage at the nominal point is (1 - eta_v) of the ideal flow.
  const double k = (1.0 - p.volumetric_efficiency) * p.max_displacement_m3_per_rad *
                   p.nominal_speed_radps / p.nominal_pressure_Pa;
  k_ext_ = p.leakage_external_fraction * k;
  k_int_ = k - k_ext_;
  // eq. 2.15 calibrated so the nominal point has the stated hydromechanical efficiency.
  const double tf = p.max_displacement_m3_per_rad * p.nominal_pressure_Pa *
                    (1.0 / p.hydromechanical_efficiency - 1.0);
  k_tp_ = std::max(0.0, tf - p.friction_noload_Nm) / p.nominal_pressure_Pa;
}

double VariablePump::strokeForCurrent(double i) const {
  const double a = std::fabs(i);
  const double u = std::clamp((a - p_.solenoid_start_mA) / (p_.solenoid_end_mA - p_.solenoid_start_mA), 0.0, 1.0);
  return std::copysign(u, i);
}

double VariablePump::currentForStroke(double s) const {
  const double a = std::min(std::fabs(s), 1.0);
  if (a <= 0) return 0;
  return std::copysign(p_.solenoid_start_mA + a * (p_.solenoid_end_mA - p_.solenoid_start_mA), s);
}

double VariablePump::advanceStroke(double x, double target, double dt) const {
  // Exact first-order lag over the step, then the rate limit (stroking speed).
  double dx = (target - x) * (1.0 - std::exp(-dt / p_.time_constant_s));
  const double lim = p_.rate_per_s * dt;
  dx = std::clamp(dx, -lim, lim);
  return std::clamp(x + dx, -1.0, 1.0);
}

double VariablePump::frictionTorque(double x, double dp, double w) const {
  return (p_.friction_noload_Nm + k_tp_ * std::fabs(x) * std::fabs(dp)) *
         frictionSign(w, p_.friction_threshold_radps).v;
}

}  // namespace gs::hyd
