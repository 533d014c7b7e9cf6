#include "sim/input_override.h"

#include <sstream>
#include <stdexcept>

namespace gs {

namespace {

template <class T>
void take(std::optional<T>& mine, const std::optional<T>& theirs) {
  if (theirs) mine = theirs;
}

template <class T>
void put(const std::optional<T>& v, T& out) {
  if (v) out = *v;
}

template <class T>
void range(const std::optional<T>& v, const char* name, double lo, double hi) {
  if (!v || (*v >= lo && *v <= hi)) return;  // NaN fails both comparisons and is rejected
  std::ostringstream os;
  os << name << " out of range (got " << *v << ", expected " << lo << " .. " << hi << ")";
  throw std::invalid_argument(os.str());
}

}  // namespace

void InputOverride::merge(const InputOverride& o) {
  take(throttle_pct, o.throttle_pct);
  take(brake_pct, o.brake_pct);
  take(inching_pct, o.inching_pct);
  take(steer_deg, o.steer_deg);
  take(wheel_steer_deg, o.wheel_steer_deg);
  take(lean_deg, o.lean_deg);
  take(blade_force_N, o.blade_force_N);
  take(gear, o.gear);
  take(direction, o.direction);
  take(awd, o.awd);
  take(diff_lock, o.diff_lock);
  take(mode, o.mode);
}

void InputOverride::applyTo(OperatorInputs& in) const {
  put(throttle_pct, in.throttle_pct);
  put(brake_pct, in.brake_pct);
  put(inching_pct, in.inching_pct);
  put(steer_deg, in.steer_deg);
  put(wheel_steer_deg, in.wheel_steer_deg);
  put(lean_deg, in.lean_deg);
  put(blade_force_N, in.blade_force_N);
  put(gear, in.gear);
  put(direction, in.direction);
  put(awd, in.awd);
  put(diff_lock, in.diff_lock);
  put(mode, in.mode);
}

void InputOverride::check() const {
  // The ranges of a schedule row (scenario.cpp, parseSchedule).
  range(throttle_pct, "throttle", 0, 100);
  range(brake_pct, "brake", 0, 100);
  range(inching_pct, "inching", 0, 100);
  range(steer_deg, "steer_deg", -kArticulationMaxDeg, kArticulationMaxDeg);
  range(wheel_steer_deg, "wheel_steer_deg", -kWheelSteerMaxDeg, kWheelSteerMaxDeg);
  range(lean_deg, "lean_deg", -kLeanMaxDeg, kLeanMaxDeg);
  range(blade_force_N, "blade_force_N", 0, 5e5);
  range(gear, "gear", -3, 6);
  if (direction && *direction != 1 && *direction != -1)
    throw std::invalid_argument("direction out of range (got " + std::to_string(*direction) + ", expected 1 or -1)");
}

}  // namespace gs
