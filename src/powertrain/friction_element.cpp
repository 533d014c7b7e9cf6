#include "powertrain/friction_element.h"

#include <algorithm>
#include <cmath>

namespace gs {

double FrictionElement::torque(double rel_speed_radps, double capacity_Nm) {
  const double cap = std::max(capacity_Nm, 0.0);
  const double t = stickTorque(rel_speed_radps);
  if (std::abs(t) <= cap) {
    slipping_ = false;
    return t;
  }
  slipping_ = true;
  const double limited = std::copysign(cap, t);
  phi_ = (limited - c_ * rel_speed_radps) / k_;
  return limited;
}

}  // namespace gs
