#include "hydrostatic/orifice.h"

#include <cmath>

#include "hydrostatic/hydro_units.h"

namespace gs::hyd {

FluidParams FluidParams::from(const ParamSet& ps) {
  FluidParams f;
  f.bulk_modulus_Pa = ps.get("fluid.bulk_modulus_Pa");
  f.density_kgm3 = ps.get("fluid.density_kgm3");
  f.viscosity_m2ps = ps.get("fluid.kinematic_viscosity_m2ps");
  f.cavitation_floor_Pa = ps.get("fluid.cavitation_floor_bar") * kPaPerBar;
  f.discharge_coefficient = ps.get("orifice.discharge_coefficient");
  f.critical_reynolds = ps.get("orifice.critical_reynolds");
  return f;
}

double Orifice::areaFromDiameter(double d_m) { return 0.25 * kPi * d_m * d_m; }

void Orifice::setArea(const FluidParams& f, double area_m2) {
  area_ = area_m2 > 0 ? area_m2 : 0;
  k_ = f.discharge_coefficient * area_ * std::sqrt(2.0 / f.density_kgm3);  // eq. 2.20
  if (area_ <= 0) return;
  const double dh = std::sqrt(4.0 * area_ / kPi);                          // eq. 2.22
  const double r = f.critical_reynolds * f.viscosity_m2ps / (f.discharge_coefficient * dh);
  pcrit_ = 0.5 * f.density_kgm3 * r * r;                                   // eq. 2.21
}

ValueSlope Orifice::flow(double dp) const {
  if (k_ <= 0 || !(pcrit_ < 1e100)) return {0, 0};  // closed, or too small to matter (overflow guard)
  const double s = dp * dp + pcrit_ * pcrit_;
  const double q4 = std::sqrt(std::sqrt(s));        // (dp^2 + pc^2)^(1/4)
  const double q = k_ * dp / q4;                    // eq. 2.20
  const double dq = k_ * (0.5 * dp * dp + pcrit_ * pcrit_) / (s * q4);
  return {q, dq};
}

}  // namespace gs::hyd
