#include "operator/hill_start.h"

#include <algorithm>

namespace gs {

void HillStart::reset() {
  released_ = false;
  inching_ = 100;
  brake_ = 100;
}

void HillStart::apply(double rearBrakeNm, double rearSlip, double dt, double* brake, double* inching) {
  const double step = p_.inching_rate_pct_per_s * dt;
  if (!released_) {
    inching_ = std::max(0.0, inching_ - step);
    // Holding: the brakes carry no rollback load any more, or the drive has nothing more to give.
    if (rearBrakeNm <= 0 || inching_ == 0) released_ = true;
  } else {
    brake_ = std::max(0.0, brake_ - 100 * dt / p_.brake_release_time_s);
    inching_ = std::clamp(inching_ + (rearSlip > p_.spin_slip ? step : -step), 0.0, 100.0);
  }
  *brake = brake_;
  *inching = inching_;
}

}  // namespace gs
