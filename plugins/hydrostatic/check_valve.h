#pragma once
// Check valve (make-up check from the charge gallery into a main line): opens when the inlet
// exceeds the outlet by the cracking pressure, opening linear in the excess (thesis 2.5: "valve
// opening linearly proportional to the pressure difference"); closed in reverse. Same smoothed
// knee as the relief valve.
#include "hydrostatic/smooth.h"

namespace gs::hyd {

class CheckValve {
 public:
  CheckValve() = default;
  CheckValve(double cracking_Pa, double gain_m3ps_per_Pa, double smoothing_Pa)
      : crack_(cracking_Pa), k_(gain_m3ps_per_Pa), w_(smoothing_Pa) {}
  ValueSlope flow(double dp_Pa) const {
    const ValueSlope s = softplus(dp_Pa - crack_, w_);
    return {k_ * s.v, k_ * s.dv};
  }

 private:
  double crack_ = 0, k_ = 0, w_ = 1;
};

}  // namespace gs::hyd
