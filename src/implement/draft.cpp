#include "implement/draft.h"

#include <algorithm>
#include <cmath>

namespace gs {

double draftForce(double demand_N, double speed_mps, double reg_speed_mps) {
  return std::max(demand_N, 0.0) * std::tanh(speed_mps / reg_speed_mps);
}

double LoadCar::step(double set_speed_mps, double speed_mps, double dt_s) {
  const double e = speed_mps - set_speed_mps;  // too fast -> pull harder
  const double p = p_.kp_N_per_mps * e;
  const double trial = integral_N_ + p_.ki_N_per_m * e * dt_s;
  // Integrate only while the output is inside its range, or when the step brings it back in.
  const double out = p + trial;
  if ((out < p_.max_force_N || e < 0) && (out > 0 || e > 0)) integral_N_ = trial;
  return std::clamp(p + integral_N_, 0.0, p_.max_force_N);
}

}  // namespace gs
