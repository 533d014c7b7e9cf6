#include "powertrain/engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "powertrain/param_check.h"
#include "core/units.h"

namespace gs {

EngineParams EngineParams::from(const ParamSet& ps) {
  EngineParams p;
  p.inertia_kgm2 = ps.get("engine.inertia_kgm2");
  p.max_torque_curve_rpm = ps.vec("engine.max_torque_curve_rpm");
  p.max_torque_curve_Nm = ps.vec("engine.max_torque_curve_Nm");
  pt_detail::requireIncreasing(ps, "engine.max_torque_curve_rpm");
  pt_detail::requireSize(ps, "engine.max_torque_curve_Nm", p.max_torque_curve_rpm.size());
  p.friction_ref_speed_rpm = ps.get("engine.friction_ref_speed_rpm");
  p.friction_speed_scale_rpm = ps.get("engine.friction_speed_scale_rpm");
  p.friction_offset = ps.get("engine.friction_offset");
  p.friction_gain_Nm = ps.get("engine.friction_gain_Nm");
  p.friction_fade_speed_rpm = ps.get("engine.friction_fade_speed_rpm");
  p.stall_speed_rpm = ps.get("engine.stall_speed_rpm");
  return p;
}

double ClampedAffine::at(double w) const { return std::clamp(a + b * w, lo, hi); }
bool ClampedAffine::active(double w) const {
  const double v = a + b * w;
  return v > lo && v < hi;
}

double interpolateTable(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (x.empty()) return 0.0;
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const size_t k = std::upper_bound(x.begin(), x.end(), xq) - x.begin();  // x[k-1] <= xq < x[k]
  const double s = (xq - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

void Engine::reset(double speed_radps) {
  w_ = speed_radps;
  stalled_ = std::abs(w_) * kRpmPerRadps < p_.stall_speed_rpm;
}

double Engine::frictionTorqueNm(double speed_radps) const {
  const double n = std::abs(speed_radps) * kRpmPerRadps;
  const double f =
      ((n - p_.friction_ref_speed_rpm) / p_.friction_speed_scale_rpm + p_.friction_offset) *
      p_.friction_gain_Nm;
  const double x = std::min(n / p_.friction_fade_speed_rpm, 1.0);
  const double fade = x * x * (3.0 - 2.0 * x);  // smoothstep: C1, zero at standstill
  return std::copysign(std::max(f, 0.0) * fade, speed_radps);
}

double Engine::maxTorqueNm(double speed_radps) const {
  return interpolateTable(p_.max_torque_curve_rpm, p_.max_torque_curve_Nm,
                          speed_radps * kRpmPerRadps);
}

double Engine::solveImplicit(double inertia, double w0, double dt, double t_const,
                             const ClampedAffine& drive, const ClampedAffine& load) {
  const double m = inertia / dt;
  auto residual = [&](double w) { return m * (w - w0) - drive.at(w) + t_const + load.at(w); };
  std::vector<double> bps;
  auto addBreaks = [&](const ClampedAffine& f) {
    if (f.b == 0.0) return;
    for (double v : {f.lo, f.hi}) {
      const double w = (v - f.a) / f.b;
      if (std::isfinite(w)) bps.push_back(w);
    }
  };
  addBreaks(drive);
  addBreaks(load);
  std::sort(bps.begin(), bps.end());
  // First breakpoint where the residual is >= 0 bounds the segment holding the root.
  size_t k = 0;
  while (k < bps.size() && residual(bps[k]) < 0.0) ++k;
  double lo = -INFINITY, hi = INFINITY, ref;
  if (bps.empty()) {
    ref = w0;
  } else if (k == 0) {
    hi = bps[0];
    ref = hi - 1.0;
  } else if (k == bps.size()) {
    lo = bps.back();
    ref = lo + 1.0;
  } else {
    lo = bps[k - 1];
    hi = bps[k];
    ref = 0.5 * (lo + hi);
  }
  // R is linear on the segment: slope from the clamp states at an interior point.
  const double slope = m - (drive.active(ref) ? drive.b : 0.0) + (load.active(ref) ? load.b : 0.0);
  const double w = ref - residual(ref) / slope;
  return std::clamp(w, lo, hi);
}

double Engine::advance(double dt_s, const ClampedAffine& drive, const ClampedAffine& load,
                       double pump_load_torque_Nm) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("Engine::advance: dt must be > 0");
  if (drive.b > 0.0 || load.b < 0.0)
    throw std::invalid_argument("Engine::advance: drive slope must be <= 0, load slope >= 0");
  const ClampedAffine none{};
  const double t_const = frictionTorqueNm(w_) + pump_load_torque_Nm;
  w_ = solveImplicit(p_.inertia_kgm2, w_, dt_s, t_const, stalled_ ? none : drive, load);
  if (std::abs(w_) * kRpmPerRadps < p_.stall_speed_rpm) stalled_ = true;
  return w_;
}

}  // namespace gs
