#pragma once
// Whole-run statistics for the turn, obstacle and creep acceptance runs (issue 25): every step of
// the run is looked at, from t = 0 to the end, from the simulator's ground truth (the tyres' true
// slips, the circuit's true flows), never from the ECU's own view.
#include <algorithm>
#include <cmath>
#include <vector>

#include "awd_run.h"

namespace gs::test {

// A front wheel "really skids" when its true longitudinal slip departs from the other front
// wheel's by more than this: the ECU's own skid threshold is a 0.15 speed difference
// (ecu.skid_on_ratio); 0.10 of slip is already a wheel well beyond the tyres' peak (0.15-0.25
// slip_peak on soil) while its partner grips, so a lock after it is warranted, and an open
// differential in a turn keeps the two slips within a few hundredths (measured 0.00-0.03).
constexpr double kRealSkidSlipDifference = 0.10;
// A lock counts as warranted if the real skid was seen within this time before it: the ECU's
// debounce (ecu.skid_on_time_s 0.1 s) plus its speed filter, with margin.
constexpr double kWarrantWindow_s = 0.5;

struct RunStats {
  int n = 0, locked = 0, active = 0;
  int lock_onsets = 0, unwarranted_locks = 0;
  bool was_locked = false;
  double last_real_skid_t = -1e9;
  double hyd_in_kJ = 0, motor_out_kJ = 0;   // over the steps with the AWD active
  double max_cavitation_lpm = 0, max_relief_lpm = 0, max_pressure_bar = 0;
  double speed_sum = 0, heading0 = 0, heading1 = 0, max_articulation_deg = 0;
  double max_front_slip_moving = 0;  // |true slip| of a front wheel while the machine moves
  double dt = 0.002;
  void add(const Signals& s) {
    if (n == 0) heading0 = s.heading_deg;
    heading1 = s.heading_deg;
    max_articulation_deg = std::max(max_articulation_deg, std::fabs(s.articulation_deg));
    ++n;
    const HydraulicSignals h = hydraulicSignals(s);
    if (std::fabs(s.slip[FL] - s.slip[FR]) > kRealSkidSlipDifference) last_real_skid_t = s.t_s;
    const bool lock = s.hyd.diff_lock;  // divider in position 2 (the ECU's command with one pump)
    if (lock) ++locked;
    if (lock && !was_locked) {
      ++lock_onsets;
      if (s.t_s - last_real_skid_t > kWarrantWindow_s) ++unwarranted_locks;
    }
    was_locked = lock;
    if (s.hyd.awd_active) {
      ++active;
      hyd_in_kJ += s.hyd.hydraulic_power_in_kW * dt;
      motor_out_kJ += s.hyd.motor_shaft_power_kW * dt;
    }
    max_cavitation_lpm = std::max(max_cavitation_lpm, h.cavitation_flow_lpm);
    max_relief_lpm = std::max(max_relief_lpm, s.hyd.relief_flow_lpm);
    max_pressure_bar = std::max(max_pressure_bar, s.hyd.pressure_high_bar);
    speed_sum += s.vehicle_speed_kmh;
    if (s.vehicle_speed_kmh > 0.3)
      max_front_slip_moving = std::max({max_front_slip_moving, std::fabs(s.slip[FL]), std::fabs(s.slip[FR])});
  }
  double lockedFraction() const { return double(locked) / std::max(1, n); }
  double eta() const { return motor_out_kJ / std::max(1e-9, hyd_in_kJ); }
  double meanSpeed() const { return speed_sum / std::max(1, n); }
};

inline RunStats runStats(const std::string& name, const std::string& xml,
                         const std::function<void(const Signals&)>& each = nullptr) {
  RunStats r;
  runWindow(name, xml, nullptr, [&](const Signals& s) {
    r.add(s);
    if (each) each(s);
  });
  return r;
}

}  // namespace gs::test
