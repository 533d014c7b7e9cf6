#pragma once
// Sharp-edged orifice, thesis eq. 2.20-2.22 (Simscape "Orifice" with laminar transition):
//   q = Cd S sqrt(2/rho) dp / (dp^2 + p_crit^2)^(1/4),
//   p_crit = rho/2 (Re_crit nu / (Cd D_h))^2,   D_h = sqrt(4 S / pi).
// Turbulent (q ~ sqrt(dp)) well above p_crit, laminar (q ~ dp) below it, smooth through zero.
#include "core/params.h"
#include "hydrostatic/smooth.h"

namespace gs::hyd {

struct FluidParams {
  double bulk_modulus_Pa = 1e9, density_kgm3 = 870, viscosity_m2ps = 4.6e-5;
  double cavitation_floor_Pa = -0.9e5;
  double discharge_coefficient = 0.7, critical_reynolds = 12;
  static FluidParams from(const ParamSet& ps);
};

class Orifice {
 public:
  Orifice() = default;
  Orifice(const FluidParams& f, double area_m2) { setArea(f, area_m2); }
  static double areaFromDiameter(double d_m);
  void setArea(const FluidParams& f, double area_m2);
  double area() const { return area_; }
  double criticalPressurePa() const { return pcrit_; }
  // Flow from the upstream to the downstream side for dp = p_up - p_down, and dq/d(dp).
  ValueSlope flow(double dp_Pa) const;

 private:
  double area_ = 0, k_ = 0, pcrit_ = 1;
};

}  // namespace gs::hyd
