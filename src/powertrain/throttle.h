#pragma once
// Throttle pedal -> desired engine speed (thesis eq. 3.1): we = 800 + 14 * throttle% [rpm].
#include <algorithm>

#include "core/params.h"
#include "core/units.h"

namespace gs {

struct ThrottleParams {
  double idle_speed_rpm = 800;     // throttle 0 %
  double speed_per_pct_rpm = 14;   // slope
  static ThrottleParams from(const ParamSet& ps) {
    ThrottleParams p;
    p.idle_speed_rpm = ps.get("throttle.idle_speed_rpm");
    p.speed_per_pct_rpm = ps.get("throttle.speed_per_pct_rpm");
    return p;
  }
};

// Desired engine speed in rpm for a throttle in % (clamped to 0..100).
inline double desiredEngineSpeedRpm(const ThrottleParams& p, double throttle_pct) {
  const double t = std::clamp(throttle_pct, 0.0, 100.0);
  return p.idle_speed_rpm + p.speed_per_pct_rpm * t;
}

}  // namespace gs
