#pragma once
// Diesel fuel consumption from a BSFC map (models/params/fuel.xml).
//
// BSFC b(n, T) [g/kWh] over engine speed n and brake torque T (indicated minus eq. 3.3 friction),
// clamped at the table's edges. Interpolated bilinearly as fuel per radian, q = b T (what the
// injectors deliver per revolution), not as b itself: the rate is then linear in torque between
// table rows, a Willans line is reproduced exactly, and the rate rises with torque wherever the
// table's does (b interpolated linearly would make it fall at low load). Fuel rate:
//   T >= T_1 (first torque row):  m' = q(n, T) w
//   0 <= T < T_1:                 linear in T between the no-load rate m'_0(n) and m'(n, T_1)
//                                 (BSFC grows without bound towards zero load; the fuel rate does not)
//   T < 0 (motoring, indicated T_i below friction T_f): m'_0(n) * max(T_i, 0) / T_f, i.e. zero on
//                                 overrun when the governor cuts fuel (T_i = 0).
// The fuel rate is continuous in both torque and speed.
#include <vector>

#include "core/params.h"

namespace gs {

struct FuelMapParams {
  std::vector<double> speed_rpm, torque_Nm, bsfc_g_per_kWh, no_load_rate_lph;  // bsfc row-major by speed
  double density_kg_per_l = 0.835, lhv_J_per_kg = 42.8e6;
  static FuelMapParams from(const ParamSet& ps);
};

class FuelMap {
 public:
  explicit FuelMap(const FuelMapParams& p) : p_(p) {}
  double bsfc(double speed_rpm, double brake_torque_Nm) const;  // g/kWh, from q (above)
  // Fuel rate [l/h] at speed [rpm] for the indicated (governor) torque and the friction torque.
  double rateLph(double speed_rpm, double indicated_Nm, double friction_Nm) const;
  const FuelMapParams& params() const { return p_; }

 private:
  double fuelPerRad(double speed_rpm, double brake_torque_Nm) const;
  FuelMapParams p_;
};

}  // namespace gs
