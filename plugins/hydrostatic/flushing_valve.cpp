#include "hydrostatic/flushing_valve.h"

#include <algorithm>
#include <cmath>

#include "hydrostatic/hydro_units.h"

namespace gs::hyd {

FlushingValveParams FlushingValveParams::from(const ParamSet& ps) {
  FlushingValveParams p;
  p.shift_start_Pa = ps.get("flushing.shift_start_bar") * kPaPerBar;
  p.shift_full_Pa = std::max(ps.get("flushing.shift_full_bar") * kPaPerBar, p.shift_start_Pa + 1.0);
  p.time_constant_s = ps.get("flushing.time_constant_s");
  p.spool_area_m2 = ps.get("flushing.spool_area_mm2") * 1e-6;
  p.orifice_area_m2 = Orifice::areaFromDiameter(ps.get("flushing.orifice_diameter_mm") * 1e-3);
  p.orifice_enabled = ps.get("flushing.orifice_enabled") > 0.5;
  return p;
}

FlushingValve::FlushingValve(const FlushingValveParams& p, const FluidParams& f) : p_(p), f_(f) {}

double FlushingValve::target(double dp) const {
  const double u = std::clamp((std::fabs(dp) - p_.shift_start_Pa) / (p_.shift_full_Pa - p_.shift_start_Pa), 0.0, 1.0);
  return std::copysign(u, dp);
}

double FlushingValve::advance(double s, double dp, double dt) const {
  return s + (target(dp) - s) * (1.0 - std::exp(-dt / p_.time_constant_s));  // eq. 2.23
}

Orifice FlushingValve::port(double opening) const {
  const double a = std::max(opening, 0.0) * p_.spool_area_m2;
  if (opening < 1e-9) return Orifice();  // centred (the lag decays toward 0 without reaching it)
  if (!p_.orifice_enabled) return Orifice(f_, a);
  const double o = p_.orifice_area_m2;
  return Orifice(f_, a * o / std::sqrt(a * a + o * o));
}

}  // namespace gs::hyd
