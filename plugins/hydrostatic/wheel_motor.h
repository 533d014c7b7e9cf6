#pragma once
// Variable-displacement wheel motor (thesis sec. 2.3.2, eq. 2.27, 3.23-3.25).
//
// Displacement: pilot-pressure control from a 0..1 command (min to max displacement), moving at
// a limited rate (ramp). Flow and torque, D [m^3/rad], dp = p_A - p_B, w the motor speed:
//   q       = D w (A -> B) + K_int dp (A -> B) + K_ext p_A, K_ext p_B (to case)
//   T_ideal = D dp            (eq. 2.27: T = V dp / (20 pi) in Nm, cc/rev, bar)
//   T_fric  = (T0 + K_TM |D/D_max| |dp|) tanh(4 w / w_thresh)      (eq. 2.15 form)
//   T_out   = T_ideal - T_fric                                      (eq. 3.23: load + friction)
// Calibration at the nominal point (max displacement, nominal pressure and speed):
//   leakage = (1/eta_v - 1) D_max w_nom, i.e. eta_v = D w / q;
//   T0 + K_TM dp_nom = (1 - eta_hm) D_max dp_nom, i.e. eta_hm = T_out / T_ideal.
// The rotor inertia matters only while the hub clutch is open (the motor then has its own speed,
// 3.25, and stops under its friction and leakage); engaged, the motor turns at ratio x wheel speed.
#include "core/params.h"
#include "hydrostatic/smooth.h"

namespace gs::hyd {

struct WheelMotorParams {
  double max_displacement_m3_per_rad = 0, min_displacement_m3_per_rad = 0, max_speed_radps = 0;
  double volumetric_efficiency = 0.96, hydromechanical_efficiency = 0.92;
  double nominal_pressure_Pa = 400e5, nominal_speed_radps = 0, leakage_external_fraction = 0.5;
  double friction_noload_Nm = 0, friction_threshold_radps = 1;
  double rotor_inertia_kgm2 = 0.008, displacement_rate_m3_per_rad_s = 0;
  static WheelMotorParams from(const ParamSet& ps);
};

class WheelMotor {
 public:
  explicit WheelMotor(const WheelMotorParams& p);
  const WheelMotorParams& params() const { return p_; }
  double targetDisplacement(double cmd01) const;
  double advanceDisplacement(double d, double cmd01, double dt_s) const;
  double internalLeakCoeff() const { return k_int_; }
  double externalLeakCoeff() const { return k_ext_; }
  // Friction torque (eq. 2.15 form) with its partial slopes in dp and w.
  struct Friction {
    double t, dt_ddp, dt_dw;
  };
  Friction friction(double d, double dp, double w) const;
  double frictionCoeff() const { return k_tm_; }

 private:
  WheelMotorParams p_;
  double k_int_ = 0, k_ext_ = 0, k_tm_ = 0;
};

}  // namespace gs::hyd
