#include "powertrain/brake.h"

#include <algorithm>

namespace gs {

BrakeParams BrakeParams::from(const ParamSet& ps) {
  BrakeParams p;
  p.max_torque_per_wheel_Nm = ps.get("brake.max_torque_per_wheel_Nm");
  p.stiffness_Nm_per_rad = ps.get("brake.stiffness_Nm_per_rad");
  p.damping_Nms_per_rad = ps.get("brake.damping_Nms_per_rad");
  return p;
}

double ServiceBrake::capacityNm(double brake_pct) const {
  return std::clamp(brake_pct, 0.0, 100.0) / 100.0 * p_.max_torque_per_wheel_Nm;
}

double ServiceBrake::torque(double wheel_speed_radps, double brake_pct, double dt_s) {
  // Element from wheel (a) to axle holder (b): the holder gets +T, the wheel -T.
  return -e_.step(wheel_speed_radps, capacityNm(brake_pct), dt_s);
}

}  // namespace gs
