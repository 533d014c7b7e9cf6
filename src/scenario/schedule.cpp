#include "scenario/schedule.h"

namespace gs {

const char* toString(Mode m) {
  switch (m) {
    case Mode::Park: return "park";
    case Mode::Work: return "work";
    case Mode::Travel: return "travel";
    case Mode::Creep: return "creep";
  }
  return "?";
}

OperatorInputs Schedule::at(double t, std::size_t* hint) const {
  if (rows_.empty()) return OperatorInputs{};
  std::size_t i = hint ? *hint : 0;
  if (i >= rows_.size() || rows_[i].t_s > t) i = 0;
  // Last row with t_s <= t (for equal times the later row wins).
  while (i + 1 < rows_.size() && rows_[i + 1].t_s <= t) ++i;
  if (hint) *hint = i;
  OperatorInputs out = rows_[i].in;
  if (i + 1 < rows_.size()) {
    const ScheduleRow& a = rows_[i];
    const ScheduleRow& b = rows_[i + 1];
    const double span = b.t_s - a.t_s;
    const double w = span > 0 ? (t - a.t_s) / span : 0.0;
    auto lerp = [w](double x, double y) { return x + w * (y - x); };
    out.throttle_pct = lerp(a.in.throttle_pct, b.in.throttle_pct);
    out.brake_pct = lerp(a.in.brake_pct, b.in.brake_pct);
    out.inching_pct = lerp(a.in.inching_pct, b.in.inching_pct);
    out.steer_deg = lerp(a.in.steer_deg, b.in.steer_deg);
    out.wheel_steer_deg = lerp(a.in.wheel_steer_deg, b.in.wheel_steer_deg);
    out.lean_deg = lerp(a.in.lean_deg, b.in.lean_deg);
    out.blade_force_N = lerp(a.in.blade_force_N, b.in.blade_force_N);
    out.load_speed_kmh = lerp(a.in.load_speed_kmh, b.in.load_speed_kmh);
    out.pump_cmd_pct = lerp(a.in.pump_cmd_pct, b.in.pump_cmd_pct);
    out.motor_cmd_pct = lerp(a.in.motor_cmd_pct, b.in.motor_cmd_pct);
    out.front_load_Nm = lerp(a.in.front_load_Nm, b.in.front_load_Nm);
  }
  return out;
}

}  // namespace gs
