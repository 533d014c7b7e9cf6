#include "powertrain/transmission.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "powertrain/param_check.h"

namespace gs {

namespace {
// Round-off guard when the accumulated shift time is compared with shift_time_s (not physics).
constexpr double kTimeEps_s = 1e-9;
}  // namespace

TransmissionParams TransmissionParams::from(const ParamSet& ps) {
  TransmissionParams p;
  p.ratio_forward = ps.vec("transmission.ratio_forward");
  p.ratio_reverse = ps.vec("transmission.ratio_reverse");
  p.shift_time_s = ps.get("transmission.shift_time_s");
  p.efficiency = ps.get("driveline.efficiency");
  p.efficiency_blend_power_W = ps.get("driveline.efficiency_blend_power_W");
  return p;
}

double Transmission::ratioOf(int gear) const {
  if (gear > 0 && gear <= forwardGears()) return p_.ratio_forward[gear - 1];
  if (gear < 0 && -gear <= reverseGears()) return -p_.ratio_reverse[-gear - 1];
  if (gear == 0) return 0.0;
  throw std::invalid_argument("gear " + std::to_string(gear) + " out of range (expected " +
                              std::to_string(-reverseGears()) + " .. " +
                              std::to_string(forwardGears()) + ")");
}

void Transmission::reset(int gear) {
  ratioOf(gear);  // validates
  engaged_ = target_ = gear;
  shifting_ = false;
  elapsed_s_ = 0;
}

void Transmission::update(int gear_cmd, double dt_s) {
  ratioOf(gear_cmd);  // validates
  if (gear_cmd != target_) {
    target_ = gear_cmd;
    engaged_ = 0;
    shifting_ = gear_cmd != 0;
    elapsed_s_ = 0;
  } else if (shifting_) {
    elapsed_s_ += dt_s;
  }
  if (shifting_ && elapsed_s_ >= p_.shift_time_s - kTimeEps_s) {
    shifting_ = false;
    engaged_ = target_;
  }
}

double Transmission::inputTorqueFactor(double output_power_W) const {
  const double eta = p_.efficiency;
  const double s = std::clamp(output_power_W / p_.efficiency_blend_power_W, -1.0, 1.0);
  // s = +1: driving, h = 1/eta; s = -1: overrun, h = eta; linear in between.
  return 0.5 * (1.0 + s) / eta + 0.5 * (1.0 - s) * eta;
}

}  // namespace gs
