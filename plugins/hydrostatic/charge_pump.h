#pragma once
// Fixed-displacement charge (boost) pump on the main pump's shaft, thesis eq. 2.16-2.19:
//   q = D w - K_HP p_c (to the charge gallery, from tank),   T = D p_c + (T0 + K_TP p_c) tanh(4w/w_th).
// K_HP from the volumetric efficiency and K_TP from the hydromechanical efficiency at charge
// pressure and the main pump's nominal speed (eq. 2.11 applied to this pump).
#include "core/params.h"

namespace gs::hyd {

struct ChargePumpParams {
  double displacement_m3_per_rad = 0, pressure_Pa = 22e5;
  double volumetric_efficiency = 0.92, hydromechanical_efficiency = 0.85;
  double friction_noload_Nm = 0, friction_threshold_radps = 1, nominal_speed_radps = 0;
  double relief_gain = 0;  // m^3/s per Pa
  static ChargePumpParams from(const ParamSet& ps);
};

class ChargePump {
 public:
  explicit ChargePump(const ChargePumpParams& p);
  const ChargePumpParams& params() const { return p_; }
  double displacement() const { return p_.displacement_m3_per_rad; }
  double leakCoeff() const { return k_leak_; }
  double frictionTorque(double p_c, double w) const;

 private:
  ChargePumpParams p_;
  double k_leak_ = 0, k_tp_ = 0;
};

}  // namespace gs::hyd
