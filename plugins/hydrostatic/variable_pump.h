#pragma once
// Variable-displacement axial piston pump with a signed swashplate (thesis sec. 2.3.1).
//
// Displacement control (Fig 2.6-2.7): two proportional solenoids (one per direction); the current
// maps to a displacement target with a dead band up to the begin-of-control current and linearly
// to full stroke at the end-of-control current (Fig 2.7). The LVDT + PID position loop is reduced
// to a first-order lag with a rate limit (stroking time). The stroke fraction x in [-1, 1] is the
// pump's state; its sign is the flow direction (+: out of port A).
//
// Flow, torque (eq. 2.9-2.15), pump speed w, D = x D_max [m^3/rad], dp = p_A - p_B:
//   q_ideal = phi(p_in) D w                      (eq. 2.12; phi = piston filling, below)
//   q_leak  = K_HP dp (A->B) + K_ext p_A, K_ext p_B (to case)   (eq. 2.14)
//   K_HP    = (1 - eta_v) D_max w_nom / dp_nom   (eq. 2.11 at the nominal viscosity/density)
//   T_ideal = phi D dp                            (eq. 2.13)
//   T_fric  = (T0 + K_TP |x| |dp|) tanh(4 w / w_thresh)            (eq. 2.15)
//   K_TP    = (D_max dp_nom (1/eta_hm - 1) - T0) / dp_nom, so T_ideal/(T_ideal + T_fric) = eta_hm
//             at full stroke and nominal pressure.
// Filling: the pistons fill fully above pump.fill_full_bar on the inlet (low-pressure) port and
// not at all below pump.fill_zero_bar (smoothstep); a starved pump delivers less (thesis 2.6.2:
// excess flushing costs wheel speed) and cannot pull its inlet below the cavitation floor.
#include "core/params.h"
#include "hydrostatic/smooth.h"

namespace gs::hyd {

struct VariablePumpParams {
  double max_displacement_m3_per_rad = 0, max_speed_radps = 0;
  double volumetric_efficiency = 0.96, hydromechanical_efficiency = 0.92;
  double nominal_pressure_Pa = 400e5, nominal_speed_radps = 0;
  double leakage_external_fraction = 0.3;
  double friction_noload_Nm = 0, friction_threshold_radps = 1;
  double time_constant_s = 0.08, rate_per_s = 2.5;
  double solenoid_start_mA = 200, solenoid_end_mA = 600;
  double fill_zero_Pa = 0, fill_full_Pa = 3e5;
  static VariablePumpParams from(const ParamSet& ps);
};

class VariablePump {
 public:
  explicit VariablePump(const VariablePumpParams& p);
  const VariablePumpParams& params() const { return p_; }

  // Fig 2.7: stroke target [-1, 1] for a signed solenoid current (+ = forward solenoid).
  double strokeForCurrent(double current_mA) const;
  // The controller's calibration (inverse of the map outside the dead band).
  double currentForStroke(double stroke) const;
  // Position loop as a first-order lag with rate limit: new stroke from the old one.
  double advanceStroke(double stroke, double target, double dt_s) const;

  double displacement(double stroke) const { return stroke * p_.max_displacement_m3_per_rad; }
  ValueSlope filling(double p_inlet_Pa) const { return smoothstep(p_inlet_Pa, p_.fill_zero_Pa, p_.fill_full_Pa); }
  double internalLeakCoeff() const { return k_int_; }   // m^3/s per Pa, A <-> B
  double externalLeakCoeff() const { return k_ext_; }   // m^3/s per Pa, each port -> case
  // eq. 2.15 friction torque and its slope with respect to dp (>= 0, opposing w).
  double frictionTorque(double stroke, double dp_Pa, double w) const;
  double frictionCoeff() const { return k_tp_; }

 private:
  VariablePumpParams p_;
  double k_int_ = 0, k_ext_ = 0, k_tp_ = 0;
};

}  // namespace gs::hyd
