#pragma once
// Loop-flushing valve (thesis sec. 2.3.6, 2.5 Fig 2.15-2.17): a three-position shuttle moved by
// dp = p_A - p_B through a valve actuator, eq. 2.23 (first-order lag, time constant T):
//   T ds/dt = s*(dp) - s,   s* = sign(dp) * clamp((|dp| - dp_start) / (dp_full - dp_start), 0, 1).
// s > 0 opens the B (low-pressure) side to tank, s < 0 the A side, s = 0 (centre) is closed.
// The open port (area |s| S_spool) is in series with the flushing orifice (eq. 2.20-2.22); for
// two turbulent orifices in series 1/S^2 = 1/S_spool^2 + 1/S_orifice^2. With the orifice
// removed (flushing.orifice_enabled = 0, thesis 2.6.2) only the spool port limits the flow.
#include "core/params.h"
#include "hydrostatic/orifice.h"

namespace gs::hyd {

struct FlushingValveParams {
  double shift_start_Pa = 8e5, shift_full_Pa = 12e5, time_constant_s = 0.02;
  double spool_area_m2 = 0, orifice_area_m2 = 0;
  bool orifice_enabled = true;
  static FlushingValveParams from(const ParamSet& ps);
};

class FlushingValve {
 public:
  FlushingValve(const FlushingValveParams& p, const FluidParams& f);
  double target(double dp_ab_Pa) const;
  // eq. 2.23 integrated exactly over the step with dp held.
  double advance(double s, double dp_ab_Pa, double dt_s) const;
  // Drain flows to tank from A and from B at spool position s.
  ValueSlope drainA(double s, double p_a) const { return port(-s).flow(p_a); }
  ValueSlope drainB(double s, double p_b) const { return port(s).flow(p_b); }

 private:
  Orifice port(double opening) const;
  FlushingValveParams p_;
  FluidParams f_;
};

}  // namespace gs::hyd
