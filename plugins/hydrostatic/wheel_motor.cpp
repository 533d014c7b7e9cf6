#include "hydrostatic/wheel_motor.h"

#include <algorithm>
#include <cmath>

#include "hydrostatic/hydro_units.h"

namespace gs::hyd {

WheelMotorParams WheelMotorParams::from(const ParamSet& ps) {
  WheelMotorParams p;
  p.max_displacement_m3_per_rad = ccToM3PerRad(ps.get("motor.max_displacement_cc"));
  p.min_displacement_m3_per_rad = ccToM3PerRad(ps.get("motor.min_displacement_cc"));
  p.max_speed_radps = ps.get("motor.max_speed_rpm") * kRadpsPerRpm;
  p.volumetric_efficiency = ps.get("motor.volumetric_efficiency");
  p.hydromechanical_efficiency = ps.get("motor.hydromechanical_efficiency");
  p.nominal_pressure_Pa = ps.get("motor.nominal_pressure_bar") * kPaPerBar;
  p.nominal_speed_radps = ps.get("motor.nominal_speed_rpm") * kRadpsPerRpm;
  p.leakage_external_fraction = ps.get("motor.leakage_external_fraction");
  p.friction_noload_Nm = ps.get("motor.friction_noload_Nm");
  p.friction_threshold_radps = ps.get("motor.friction_speed_threshold_rpm") * kRadpsPerRpm;
  p.rotor_inertia_kgm2 = ps.get("motor.rotor_inertia_kgm2");
  p.displacement_rate_m3_per_rad_s = ccToM3PerRad(ps.get("motor.displacement_rate_cc_per_s"));
  return p;
}

WheelMotor::WheelMotor(const WheelMotorParams& p) : p_(p) {
  const double leak = (1.0 / p.volumetric_efficiency - 1.0) * p.max_displacement_m3_per_rad * p.nominal_speed_radps;
  const double k = leak / p.nominal_pressure_Pa;
  k_ext_ = p.leakage_external_fraction * k;
  k_int_ = k - k_ext_;
  const double tf = (1.0 - p.hydromechanical_efficiency) * p.max_displacement_m3_per_rad * p.nominal_pressure_Pa;
  k_tm_ = std::max(0.0, tf - p.friction_noload_Nm) / p.nominal_pressure_Pa;
}

double WheelMotor::targetDisplacement(double cmd) const {
  const double c = std::clamp(cmd, 0.0, 1.0);
  return p_.min_displacement_m3_per_rad + c * (p_.max_displacement_m3_per_rad - p_.min_displacement_m3_per_rad);
}

double WheelMotor::advanceDisplacement(double d, double cmd, double dt) const {
  const double lim = p_.displacement_rate_m3_per_rad_s * dt;
  return d + std::clamp(targetDisplacement(cmd) - d, -lim, lim);
}

WheelMotor::Friction WheelMotor::friction(double d, double dp, double w) const {
  const ValueSlope s = frictionSign(w, p_.friction_threshold_radps);
  const double r = std::fabs(d) / p_.max_displacement_m3_per_rad;
  const double mag = p_.friction_noload_Nm + k_tm_ * r * std::fabs(dp);
  return {mag * s.v, k_tm_ * r * (dp >= 0 ? 1.0 : -1.0) * s.v, mag * s.dv};
}

}  // namespace gs::hyd
