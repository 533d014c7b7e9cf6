#pragma once
// Differential-lock valve (flow divider/combiner) between the pump's A line and the two motor
// A-ports, single-pump configuration only (thesis sec. 2.3.4, 2.5 Fig 2.18, 3.5 Fig 3.18).
//
// Pressure loss of the valve path, eq. 4.12 / Fig 3.18 (supplier curve): dp = a + b Q + c Q^2
// (Q total through the valve), inverted exactly: Q(dp) = (-b + sqrt(b^2 + 4 c (|dp| - a))) / 2c.
//
// Position 1 (de-energised, drive): each branch is an open path carrying half the rated curve
// (equal split gives the Fig 3.18 loss at the total flow), and a balance orifice (eq. 2.20)
// joins the two motor lines. The motor lines share one pressure, so the flow goes where the
// wheels take it: a differential, wheels free to differ in turns.
// Position 2 (energised, lock): a pressure-compensated divider. The inlet sees the higher branch
// pressure plus the curve (p_A = max(p_L, p_R) + dp(Q)), the compensator throttles the lighter
// branch, and the split is Q_L = Q/2 (1 - e), Q_R = Q/2 (1 + e) with the division error
// e = e_max tanh((p_L - p_R) / dp_ref) (|e| <= e_max; docs/design.md 6: +-3 %). Flow back from the
// motors (combining, reverse travel) sees min(p_L, p_R) - dp(Q) and the same split. The max/min
// are smoothed over valve.smoothing_bar. Switching between the positions takes
// divider.switch_time_s (the lock's solenoid valve): the circuit passes the blend of the two
// splits meanwhile (circuit.cpp); in one step, a lock onto a wheel spinning at twice the other's
// speed starved its motor's inlet (7.8 L/min of cavitation).
#include "core/params.h"
#include "hydrostatic/orifice.h"

namespace gs::hyd {

struct DividerValveParams {
  int position_manual = 1;
  double division_error = 0.02, error_pressure_ref_Pa = 100e5;
  double a_Pa = 0, b_Pa_per_m3ps = 0, c_Pa_per_m3ps2 = 0;  // eq. 4.12 in SI
  double balance_area_m2 = 0, smoothing_Pa = 0.2e5;
  double switch_time_s = 0.04;  // the lock's solenoid valve goes over (a ramp of the split)
  static DividerValveParams from(const ParamSet& ps);
};

// Flows into the three ports (inlet A, left, right) and their slopes d q_k / d p_j (order A, L, R).
struct DividerFlows {
  double q[3] = {0, 0, 0};
  double dq[3][3] = {};
  double balance = 0;  // position 1: balance-orifice flow L -> R
};

class DividerValve {
 public:
  DividerValve(const DividerValveParams& p, const FluidParams& f);
  const DividerValveParams& params() const { return p_; }
  // eq. 4.12 inverted: total flow for a valve pressure drop dp (odd in dp), and its slope.
  ValueSlope curveFlow(double dp) const;
  double curveLoss(double q) const;  // eq. 4.12 forward: dp for a total flow q (odd in q)
  DividerFlows flows(int position, double p_a, double p_l, double p_r) const;

 private:
  DividerValveParams p_;
  Orifice balance_;
};

}  // namespace gs::hyd
