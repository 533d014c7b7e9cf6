#include "hydrostatic/divider_valve.h"

#include <algorithm>
#include <cmath>

#include "hydrostatic/hydro_units.h"
#include "hydrostatic/smooth.h"

namespace gs::hyd {

DividerValveParams DividerValveParams::from(const ParamSet& ps) {
  DividerValveParams p;
  p.position_manual = static_cast<int>(std::lround(ps.get("divider.position_manual")));
  p.division_error = ps.get("divider.division_error");
  p.error_pressure_ref_Pa = ps.get("divider.error_pressure_ref_bar") * kPaPerBar;
  p.a_Pa = ps.get("divider.loss_a_bar") * kPaPerBar;
  p.b_Pa_per_m3ps = ps.get("divider.loss_b_bar_per_lpm") * kPaPerBar * kLpmPerM3ps;
  p.c_Pa_per_m3ps2 = ps.get("divider.loss_c_bar_per_lpm2") * kPaPerBar * kLpmPerM3ps * kLpmPerM3ps;
  p.balance_area_m2 = Orifice::areaFromDiameter(ps.get("divider.balance_orifice_diameter_mm") * 1e-3);
  p.smoothing_Pa = ps.get("valve.smoothing_bar") * kPaPerBar;
  p.switch_time_s = ps.get("divider.switch_time_s");
  return p;
}

DividerValve::DividerValve(const DividerValveParams& p, const FluidParams& f)
    : p_(p), balance_(f, p.balance_area_m2) {}

ValueSlope DividerValve::curveFlow(double dp) const {
  const double x = std::fabs(dp) - p_.a_Pa;
  if (x <= 0) return {0, 0};
  const double b = p_.b_Pa_per_m3ps, c = p_.c_Pa_per_m3ps2;
  const double r = std::sqrt(b * b + 4 * c * x);
  const double q = (r - b) / (2 * c);  // root of c q^2 + b q + a = |dp|
  return {std::copysign(q, dp), 1.0 / r};
}

double DividerValve::curveLoss(double q) const {
  const double a = std::fabs(q);
  return std::copysign(p_.a_Pa + p_.b_Pa_per_m3ps * a + p_.c_Pa_per_m3ps2 * a * a, q);
}

DividerFlows DividerValve::flows(int position, double pa, double pl, double pr) const {
  DividerFlows f;
  enum { A = 0, L = 1, R = 2 };
  if (position != 2) {
    // Two open paths, each half of the curve, plus the balance orifice L <-> R.
    const ValueSlope ql = curveFlow(pa - pl), qr = curveFlow(pa - pr), qb = balance_.flow(pl - pr);
    const double gl = 0.5 * ql.dv, gr = 0.5 * qr.dv;
    f.q[A] = -0.5 * (ql.v + qr.v);
    f.q[L] = 0.5 * ql.v - qb.v;
    f.q[R] = 0.5 * qr.v + qb.v;
    f.dq[A][A] = -(gl + gr); f.dq[A][L] = gl; f.dq[A][R] = gr;
    f.dq[L][A] = gl; f.dq[L][L] = -gl - qb.dv; f.dq[L][R] = qb.dv;
    f.dq[R][A] = gr; f.dq[R][L] = qb.dv; f.dq[R][R] = -gr - qb.dv;
    f.balance = qb.v;
    return f;
  }
  // Position 2: compensated divider/combiner.
  const Smooth2 hi = smoothMax(pl, pr, p_.smoothing_Pa), lo = smoothMin(pl, pr, p_.smoothing_Pa);
  double q = 0, dqa = 0, dql = 0, dqr = 0;
  if (pa > hi.v) {
    const ValueSlope c = curveFlow(pa - hi.v);
    q = c.v; dqa = c.dv; dql = -c.dv * hi.dx; dqr = -c.dv * hi.dy;
  } else if (pa < lo.v) {
    const ValueSlope c = curveFlow(pa - lo.v);
    q = c.v; dqa = c.dv; dql = -c.dv * lo.dx; dqr = -c.dv * lo.dy;
  }
  const double t = std::tanh((pl - pr) / p_.error_pressure_ref_Pa);
  const double e = p_.division_error * t;
  const double de = p_.division_error * (1 - t * t) / p_.error_pressure_ref_Pa;  // d e / d(pl - pr)
  f.q[A] = -q;
  f.q[L] = 0.5 * q * (1 - e);
  f.q[R] = 0.5 * q * (1 + e);
  f.dq[A][A] = -dqa; f.dq[A][L] = -dql; f.dq[A][R] = -dqr;
  f.dq[L][A] = 0.5 * dqa * (1 - e);
  f.dq[L][L] = 0.5 * (dql * (1 - e) - q * de);
  f.dq[L][R] = 0.5 * (dqr * (1 - e) + q * de);
  f.dq[R][A] = 0.5 * dqa * (1 + e);
  f.dq[R][L] = 0.5 * (dql * (1 + e) + q * de);
  f.dq[R][R] = 0.5 * (dqr * (1 + e) - q * de);
  return f;
}

}  // namespace gs::hyd
