#pragma once
// Pressure-relief valve, thesis eq. 3.22: Q = k_v (p - p_set) above the setting, 0 below. The knee
// is a softplus over valve.smoothing_bar so the implicit solve sees a continuous slope; the gain
// k_v is the full valve stiffness (no artificial softening: the solve is implicit).
// Used as the cross-port relief (A->B and B->A, discharging into the opposite line through the
// make-up check side of the combined relief/check cartridge) and as the charge relief (to tank).
#include "hydrostatic/smooth.h"

namespace gs::hyd {

class ReliefValve {
 public:
  ReliefValve() = default;
  ReliefValve(double setting_Pa, double gain_m3ps_per_Pa, double smoothing_Pa)
      : set_(setting_Pa), k_(gain_m3ps_per_Pa), w_(smoothing_Pa) {}
  // Flow from the inlet to the outlet for dp = p_in - p_out, with dq/d(dp).
  ValueSlope flow(double dp_Pa) const {
    const ValueSlope s = softplus(dp_Pa - set_, w_);
    return {k_ * s.v, k_ * s.dv};
  }

 private:
  double set_ = 0, k_ = 0, w_ = 1;
};

}  // namespace gs::hyd
