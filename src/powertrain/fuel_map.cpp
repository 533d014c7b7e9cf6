#include "powertrain/fuel_map.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "powertrain/engine.h"
#include "powertrain/param_check.h"

namespace gs {

FuelMapParams FuelMapParams::from(const ParamSet& ps) {
  FuelMapParams p;
  p.speed_rpm = ps.vec("fuel.bsfc_speed_rpm");
  p.torque_Nm = ps.vec("fuel.bsfc_torque_Nm");
  p.bsfc_g_per_kWh = ps.vec("fuel.bsfc_g_per_kWh");
  p.no_load_rate_lph = ps.vec("fuel.no_load_rate_lph");
  pt_detail::requireIncreasing(ps, "fuel.bsfc_speed_rpm");
  pt_detail::requireIncreasing(ps, "fuel.bsfc_torque_Nm");
  pt_detail::requireSize(ps, "fuel.bsfc_g_per_kWh", p.speed_rpm.size() * p.torque_Nm.size());
  pt_detail::requireSize(ps, "fuel.no_load_rate_lph", p.speed_rpm.size());
  p.density_kg_per_l = ps.get("fuel.density_kg_per_l");
  p.lhv_J_per_kg = ps.get("fuel.lower_heating_value_MJ_per_kg") * 1e6;
  return p;
}

namespace {
// Index k and weight s with x[k] <= xq <= x[k+1] (clamped to the table).
void bracket(const std::vector<double>& x, double xq, std::size_t& k, double& s) {
  if (x.size() < 2 || xq <= x.front()) { k = 0; s = 0; return; }
  if (xq >= x.back()) { k = x.size() - 2; s = 1; return; }
  k = std::upper_bound(x.begin(), x.end(), xq) - x.begin() - 1;
  s = (xq - x[k]) / (x[k + 1] - x[k]);
}
}  // namespace

// Fuel per radian q = b T [g/kWh x Nm], bilinear in (speed, torque) on the table's nodes.
double FuelMap::fuelPerRad(double n, double T) const {
  std::size_t i, j;
  double si, sj;
  bracket(p_.speed_rpm, n, i, si);
  bracket(p_.torque_Nm, T, j, sj);
  const std::size_t ns = p_.speed_rpm.size(), nt = p_.torque_Nm.size();
  auto q = [&](std::size_t a, std::size_t c) {
    a = std::min(a, ns - 1), c = std::min(c, nt - 1);
    return p_.bsfc_g_per_kWh[a * nt + c] * p_.torque_Nm[c];
  };
  const double lo = q(i, j) + sj * (q(i, j + 1) - q(i, j));
  const double hi = q(i + 1, j) + sj * (q(i + 1, j + 1) - q(i + 1, j));
  const double Tc = std::clamp(T, p_.torque_Nm.front(), p_.torque_Nm.back());
  return (lo + si * (hi - lo)) * (T / Tc);  // beyond the last row: the last BSFC
}

double FuelMap::bsfc(double n, double T) const { return fuelPerRad(n, T) / T; }

double FuelMap::rateLph(double n, double Ti, double Tf) const {
  if (!(n > 0) || !(Ti > 0)) return 0.0;
  const double noLoad = interpolateTable(p_.speed_rpm, p_.no_load_rate_lph, n);
  const double T = Ti - Tf;
  if (T < 0) return Tf > 0 ? noLoad * Ti / Tf : noLoad;
  auto rate = [&](double t) {  // g/kWh x Nm x rad/s / 1000 = g/h -> l/h
    return fuelPerRad(n, t) * n * kRadpsPerRpm / 1000 / 1000 / p_.density_kg_per_l;
  };
  const double T1 = p_.torque_Nm.front();
  if (T >= T1) return rate(T);
  return noLoad + (rate(T1) - noLoad) * T / T1;
}

}  // namespace gs
