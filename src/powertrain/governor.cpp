#include "powertrain/governor.h"

#include <algorithm>
#include <cstdlib>

#include "powertrain/param_check.h"
#include "core/units.h"

namespace gs {

GovernorParams GovernorParams::from(const ParamSet& ps, size_t n_forward_gears) {
  GovernorParams p;
  pt_detail::requireSize(ps, "governor.kp_Nm_per_rpm", n_forward_gears + 1);
  pt_detail::requireSize(ps, "governor.ki_Nm_per_rpm_s", n_forward_gears + 1);
  p.kp_Nm_per_rpm = ps.vec("governor.kp_Nm_per_rpm");
  p.ki_Nm_per_rpm_s = ps.vec("governor.ki_Nm_per_rpm_s");
  return p;
}

size_t Governor::index(int gear) const {
  const size_t k = static_cast<size_t>(std::abs(gear));
  return std::min(k, p_.kp_Nm_per_rpm.size() - 1);
}

// Nm per rpm -> Nm per rad/s: multiply by rpm per rad/s.
double Governor::kp(int gear) const { return p_.kp_Nm_per_rpm[index(gear)] * kRpmPerRadps; }
double Governor::ki(int gear) const { return p_.ki_Nm_per_rpm_s[index(gear)] * kRpmPerRadps; }

ClampedAffine Governor::torqueLaw(int gear, double desired_radps, double tmax_Nm) const {
  const double k = kp(gear);
  return ClampedAffine{k * desired_radps + i_, -k, 0.0, std::max(tmax_Nm, 0.0)};
}

void Governor::update(int gear, double desired_radps, double speed_radps, double tmax_Nm,
                      double dt_s) {
  const double tmax = std::max(tmax_Nm, 0.0);
  const double e = desired_radps - speed_radps;
  const double u = kp(gear) * e + i_;
  const bool windup = (u >= tmax && e > 0.0) || (u <= 0.0 && e < 0.0);
  if (!windup) i_ += ki(gear) * e * dt_s;
  i_ = std::clamp(i_, 0.0, tmax);
}

}  // namespace gs
