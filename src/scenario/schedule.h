#pragma once
// Operator input schedule. Every row fixes all channels at its time (an attribute a row leaves out
// keeps the value it had at that time). Throttle, brake, inching, steering (articulation, wheel steer,
// lean), blade force and load-car speed are
// linear between consecutive rows; gear, AWD button, mode, diff lock, direction and divider_pos are held until the next
// row that sets them. Two rows at the same time make a step.
#include <cstddef>
#include <vector>

namespace gs {

// creep (thesis 1.2): front-only hydrostatic drive with the transmission in neutral.
enum class Mode { Park, Work, Travel, Creep };
const char* toString(Mode m);

// The steering channels' ranges [deg], the machine's joints' (models/grader.xml; a test reads them
// back): articulation +-25 deg (joint articulation); lean +-18 deg (joints lean_fl/lean_fr). The
// mean wheel steer is held to +-35 deg so that the inner wheel's Ackermann angle stays inside its
// +-45 deg knuckle (joints steer_fl/steer_fr) even at full articulation (42.5 deg; sim/steering.h).
constexpr double kArticulationMaxDeg = 25, kWheelSteerMaxDeg = 35, kLeanMaxDeg = 18;

struct OperatorInputs {
  double throttle_pct = 0;
  double brake_pct = 0;
  double inching_pct = 0;
  double steer_deg = 0;        // articulation angle, positive = front frame to the left
  double wheel_steer_deg = 0;  // front wheels' mean (bicycle) steer relative to the front frame, + = left
  double lean_deg = 0;         // front wheels' lean, + = tops to the left
  double blade_force_N = 0;    // demanded draft at the blade edge (the most it resists with; 0 at rest)
  double load_speed_kmh = 0;   // > 0: a load car on the drawbar regulates the draft to this speed
  // Hydrostatic drive in manual control (<hydraulics control="manual">: rigs, replays):
  double pump_cmd_pct = 0;     // swashplate command, -100..100 % of full stroke (sign = direction)
  double motor_cmd_pct = 100;  // wheel-motor displacement command, 0..100 % from min to max
  double front_load_Nm = 0;    // dynamometer torque on each front wheel, opposing its spin (rigs)
  int gear = 0;                // -3..-1 reverse, 0 neutral, 1..6 forward
  bool awd = false;
  bool hill_start = false;     // the operator's hill start overrides brake and inching (operator/hill_start.h)
  bool diff_lock = false;      // rear differential lock
  int direction = 1;           // F/R lever for creep (+1 / -1), used while the gear is neutral
  int divider_pos = 0;         // front differential-lock valve override: 0 = ECU decides, 1, 2
  Mode mode = Mode::Work;
};

// Every channel, for checkpoints (core/archive.h): listed once, beside the fields.
template <class Ar>
void visit(Ar& ar, OperatorInputs& x) {
  ar(x.throttle_pct, x.brake_pct, x.inching_pct, x.steer_deg, x.blade_force_N, x.load_speed_kmh, x.pump_cmd_pct,
     x.motor_cmd_pct, x.front_load_Nm, x.gear, x.awd, x.hill_start, x.diff_lock, x.direction, x.divider_pos, x.mode);
  ar(x.wheel_steer_deg, x.lean_deg);
}

struct ScheduleRow {
  double t_s = 0;
  OperatorInputs in;           // the full state after applying this row
};

class Schedule {
 public:
  void add(const ScheduleRow& r) { rows_.push_back(r); }
  const std::vector<ScheduleRow>& rows() const { return rows_; }
  // Inputs at time t; `hint` speeds up monotone queries (index of the last row used).
  OperatorInputs at(double t_s, std::size_t* hint = nullptr) const;

 private:
  std::vector<ScheduleRow> rows_;  // non-decreasing t; the first at t = 0
};

}  // namespace gs
