#include "powertrain/fuel_map.h"

#include <algorithm>
#include <cmath>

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

double FuelMap::bsfc(double n, double T) const {
  std::size_t i, j;
  double si, sj;
  bracket(p_.speed_rpm, n, i, si);
  bracket(p_.torque_Nm, T, j, sj);
  const std::size_t nt = p_.torque_Nm.size();
  auto b = [&](std::size_t a, std::size_t c) { return p_.bsfc_g_per_kWh[std::min(a, p_.speed_rpm.size() - 1) * nt + std::min(c, nt - 1)]; };
  const double lo = b(i, j) + sj * (b(i, j + 1) - b(i, j));
  const double hi = b(i + 1, j) + sj * (b(i + 1, j + 1) - b(i + 1, j));
  return lo + si * (hi - lo);
}

double FuelMap::rateLph(double n, double Ti, double Tf) const {
  if (!(n > 0) || !(Ti > 0)) return 0.0;
  const double noLoad = interpolateTable(p_.speed_rpm, p_.no_load_rate_lph, n);
  const double T = Ti - Tf;
  if (T < 0) return Tf > 0 ? noLoad * Ti / Tf : noLoad;
  auto rate = [&](double t) {  // g/kWh * kW -> g/h -> l/h
    const double P_kW = t * n * (2 * M_PI / 60) / 1000;
    return bsfc(n, t) * P_kW / 1000 / p_.density_kg_per_l;
  };
  const double T1 = p_.torque_Nm.front();
  if (T >= T1) return rate(T);
  return noLoad + (rate(T1) - noLoad) * T / T1;
}

}  // namespace gs
