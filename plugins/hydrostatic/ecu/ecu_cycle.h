#pragma once
// One control cycle of the AWD controller as named steps (ecuStep in ecu.cpp runs them in
// order). What a step derives is kept in Cycle for the steps after it; the persistent state is
// EcuState. Internal to the ECU core: the same rules hold (no heap, no exceptions, no I/O).
#include <cstdint>

#include "hydrostatic/ecu/ecu.h"
#include "hydrostatic/hydro_units.h"
#include "hydrostatic/ecu/j1939.h"
#include "hydrostatic/ecu/turn_geometry.h"

namespace gs::ecu::cycle {

// Exact unit factors and constants of nature (not parameters): pi and rpm from core/units.h, bar
// and L/min from hydro_units.h, the rest here.
using hyd::kLpmPerM3ps;
using hyd::kPaPerBar;
constexpr double kM3PerRadPerCc = 1e-6 / (2.0 * kPi);  // cc/rev -> m^3/rad
constexpr double kMpsPerKmh = 1.0 / 3.6;
constexpr double kWPerKw = 1e3;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kG = 9.81;  // standard gravity

inline double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
inline double rampToward(double x, double target, double max_step) { return x + clamp(target - x, -max_step, max_step); }
// First-order low pass, backward Euler: y follows x with time constant tau over a step dt.
inline void lowPass(double& y, double x, double tau, double dt) { y += dt / (tau + dt) * (x - y); }
// Low-passes x into y (lowPass) and returns the filtered signal's rate this cycle.
inline double rateOf(double& y, double x, double tau, double dt) {
  const double before = y;
  lowPass(y, x, tau, dt);
  return (y - before) / dt;
}

// States in which the hub clutches are commanded closed.
inline bool clutched(AwdState s) {
  return s == AwdState::Engage || s == AwdState::Ramp || s == AwdState::Active || s == AwdState::Creep ||
         s == AwdState::Release;
}
// States in which the pump is stroked (F/R valve open).
inline bool stroked(AwdState s) { return clutched(s) || s == AwdState::Sync; }
inline bool engaging(AwdState s) { return s == AwdState::Sync || s == AwdState::Engage || s == AwdState::Ramp; }

// Total rear ratio |g| of a gear (eq. 3.4); 0 for neutral.
double rearRatio(const EcuParams& p, int g);
// The front wheels' mean speed from their hub sensors, signed (+ = forward) [m/s].
double frontWheelsSpeed(const EcuParams& p, const EcuInput& in);

// One closed loop (a pump and the motor(s) it feeds) as the controller sees it this cycle.
struct Loop {
  double VM = 0;        // motor displacement fed [m^3/rad] (eq. 4.9: both motors on one pump)
  double w_ref = 0;     // synchronous motor speed w_M* [rad/s]
  double w_meas = 0;    // measured motor speed [rad/s] (mean of the loop's motors)
  double w_sync = 0;    // the same, low-passed (Sync)
  double dp_pump = 0;   // measured pump dp [Pa] (high - low)
  double dp_valve = 0;  // divider valve loss at the pump's flow [Pa] (one pump only)
  double dp_motor = 0;  // pressure difference across the motors [Pa]
  double VM_rate = 0;   // rate of VM [m^3/rad/s] (the displacement model's)
  double swash = 0;     // measured stroke, -1..1
  double T_est = 0;     // wheel torque from the pressures (eq. 4.3, 4.13) [Nm]
  double T_ahead = 0;   // the same, pump_time_constant_s ahead along its filtered rate [Nm]
  double T_target = 0;  // torque target this cycle [Nm]
  double T_rate = 0;    // its rate, a filtered derivative [Nm/s]
};

struct Cycle {
  double dt = 0;
  // 1. inputs
  j1939::Eec2 eec2;
  bool signals_ok = false, park = false, brake = false;
  double we_rpm = 0, we = 0;    // engine speed; we floored at the running minimum [rad/s]
  double torque_pct = 0;        // EEC1 actual torque [%]
  double net_Nm = 0;            // indicated - friction, averaged within the frames' counts
  int sel = 0, cur = 0;         // selected / current gear (0 = neutral or no signal)
  bool has_wheel_speed = false;  // CCVS1 wheel-based speed valid (then v is it)
  // 2-3. motion
  double v = 0, kmh = 0;        // rear reference speed [m/s, km/h]
  double accel = 0;              // its filtered derivative
  double accel_lead = 0, we_dot = 0;  // the ground's and the engine's rates for the pump lead
  // 4-5. what is asked
  std::uint32_t reasons = 0;
  int want_dir = 0;
  bool shifting = false;
  // 6-7. kinematics and motors
  TurnRatios tr;
  double w_scale = 0, w_ref_centre = 0;  // motor speed per unit turn ratio; the centre's
  double Vm_each = 0, Vm_rate = 0;       // displacement model per motor [m^3/rad], its rate [m^3/rad/s]
  // 8. state
  AwdState st = AwdState::Off, rest = AwdState::Off;
  // 10. loops
  int nloops = 1;
  double c = 0;                 // N_F eta_f: wheel torque per motor torque
  double nL = 0, nR = 0;        // measured motor speeds [rad/s]
  double T_est_total = 0;
  Loop L[2];
  // 11-13. allocation and commands
  double T_rear = 0, T_alloc = 0;
  double u[2] = {0, 0};         // pump displacement per loop [m^3/rad]
  double T_des = 0;
  // issue 25: direction and shifts
  int frame = 1;                // the drive direction the signed sensors are read in (+1 / -1)
  bool gear_open = false;       // a shift's open gear (selected != current), set in step 3
  bool wheel_sensors = false;   // front wheel hub sensors fitted (EcuInput::front_wheel_sensors)
  double w_wheel[2] = {0, 0};   // front wheels' speeds along `frame`, motor side (x N_F) [rad/s]
};

// The steps, in the order ecuStep runs them (the section numbers of the README's law).
void readInputs(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c, EcuOutput& o);     // 1
void referenceSpeed(const EcuParams& p, Cycle& c, EcuOutput& o);                                // 2
void motion(const EcuParams& p, EcuState& s, Cycle& c, EcuOutput& o);                          // 3
void reasons(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c);                    // 4
void direction(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c);                  // 5
void kinematics(const EcuParams& p, const EcuState& s, const EcuInput& in, Cycle& c, EcuOutput& o);  // 6, 7
void nextState(EcuState& s, const EcuInput& in, Cycle& c);                                      // 8
void motorDisplacement(const EcuParams& p, EcuState& s, Cycle& c);                              // 9
void measureLoops(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c, EcuOutput& o);  // 10
void allocate(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c, EcuOutput& o);     // 11
void torqueTargets(const EcuParams& p, EcuState& s, Cycle& c, EcuOutput& o);                    // 12
void pumpCommands(const EcuParams& p, EcuState& s, Cycle& c, EcuOutput& o);                     // 13
void leaveTransientStates(const EcuParams& p, EcuState& s, Cycle& c);                           // 14
void skid(const EcuParams& p, EcuState& s, const EcuInput& in, const Cycle& c, EcuOutput& o);     // 15
void commands(const EcuParams& p, const EcuState& s, const Cycle& c, EcuOutput& o);             // 16

}  // namespace gs::ecu::cycle
