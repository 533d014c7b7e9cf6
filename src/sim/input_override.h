#pragma once
// Live operator inputs layered on the schedule (the Python module's set_inputs, the drive
// window's keys): a channel that is set replaces the schedule's value from then on; the others
// keep following the schedule. One way only: the caller sets it, Simulation::step() reads it.
#include <optional>

#include "scenario/schedule.h"

namespace gs {

struct InputOverride {
  std::optional<double> throttle_pct, brake_pct, inching_pct, steer_deg, blade_force_N;
  std::optional<double> wheel_steer_deg, lean_deg;
  std::optional<int> gear, direction;
  std::optional<bool> awd, diff_lock;
  std::optional<Mode> mode;

  // Channel by channel, the values set in `o` win.
  void merge(const InputOverride& o);
  void applyTo(OperatorInputs& in) const;
  // Throws std::invalid_argument "steer_deg out of range (got 40, expected -25 .. 25)" when a
  // value is outside the range a schedule row accepts.
  void check() const;
  template <class Ar>
  void visit(Ar& ar) {  // for checkpoints (core/archive.h)
    ar(throttle_pct, brake_pct, inching_pct, steer_deg, blade_force_N, gear, direction, awd, diff_lock, mode);
    ar(wheel_steer_deg, lean_deg);
  }
};

}  // namespace gs
