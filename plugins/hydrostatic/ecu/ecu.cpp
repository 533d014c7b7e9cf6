// AWD controller step (thesis 4.1.3-4.1.4, 4.2, Fig 4.27 extended with the engagement states;
// creep mode thesis 1.2). Everything here runs once per control cycle: no heap, no exceptions, no
// I/O; the only library calls are <cmath> functions on doubles.
#include "hydrostatic/ecu/ecu.h"

#include <cmath>

namespace gs::ecu {

namespace {

// Exact unit factors and constants of nature (not parameters).
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadpsPerRpm = 2.0 * kPi / 60.0;
constexpr double kRpmPerRadps = 60.0 / (2.0 * kPi);
constexpr double kPaPerBar = 1e5;
constexpr double kLpmPerM3ps = 60000.0;  // m^3/s -> L/min
constexpr double kM3PerRadPerCc = 1e-6 / (2.0 * kPi);  // cc/rev -> m^3/rad
constexpr double kMpsPerKmh = 1.0 / 3.6;
constexpr double kWPerKw = 1e3;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kG = 9.81;  // standard gravity

double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
int sign(int x) { return (x > 0) - (x < 0); }
double rampToward(double x, double target, double max_step) {
  return x + clamp(target - x, -max_step, max_step);
}

bool gearInRange(int g) { return g >= -kReverseGears && g <= kForwardGears; }

// Total rear ratio |g| of a gear (eq. 3.4); 0 for neutral.
double rearRatio(const EcuParams& p, int g) {
  if (g > 0 && g <= kForwardGears) return p.rear_ratio_forward[g - 1];
  if (g < 0 && -g <= kReverseGears) return p.rear_ratio_reverse[-g - 1];
  return 0;
}

// Motor displacement command of a gear (thesis 4.1.4 look-up table); 0 for neutral.
double motorTable(const EcuParams& p, int g) {
  if (g > 0 && g <= kForwardGears) return p.motor_cmd_forward[g - 1];
  if (g < 0 && -g <= kReverseGears) return p.motor_cmd_reverse[-g - 1];
  return 0;
}

bool gearOk(const j1939::Gear& g) { return g.park || (g.valid() && gearInRange(g.gear)); }

// States in which the hub clutches are commanded closed.
bool clutched(AwdState s) {
  return s == AwdState::Engage || s == AwdState::Ramp || s == AwdState::Active || s == AwdState::Creep ||
         s == AwdState::Release;
}
// States in which the pump is stroked (F/R valve open).
bool stroked(AwdState s) { return clutched(s) || s == AwdState::Sync; }

// One closed loop (a pump and the motor(s) it feeds) as the controller sees it this cycle.
struct Loop {
  double VM = 0;        // motor displacement fed [m^3/rad] (eq. 4.9: both motors on one pump)
  double w_ref = 0;     // synchronous motor speed w_M* [rad/s]
  double w_meas = 0;    // measured motor speed [rad/s] (mean of the loop's motors)
  double w_sync = 0;    // the same, low-passed (Sync)
  double dp_pump = 0;   // measured pump dp [Pa] (high - low)
  double dp_valve = 0;  // divider valve loss at the pump's flow [Pa] (one pump only)
  double swash = 0;     // measured stroke, -1..1
  double T_est = 0;     // wheel torque from the pressures (eq. 4.3, 4.13) [Nm]
  double T_target = 0;  // torque target this cycle [Nm]
  double T_rate = 0;    // its rate, a filtered derivative [Nm/s]
  double dp_motor = 0;  // pressure difference across the motors [Pa]
  double VM_rate = 0;   // rate of VM [m^3/rad/s] (the displacement model's)
};

// Flow a loop's motors draw at speed w and pressure difference dp [m^3/s]: displacement flow
// plus the pump's and motors' leakage, linear in dp (eq. 2.11; the circuit's own leakage law,
// calibrated as (1 - eta_v) of the flow at the nominal point). The pump delivers u w_e.
double loopFlow(const EcuParams& p, const Loop& l, double w, int motors) {
  const double k = (p.pump_leakage_lpm_per_bar + motors * p.motor_leakage_lpm_per_bar) / kLpmPerM3ps / kPaPerBar;
  return l.VM * w + k * l.dp_pump;  // dp < 0 (overrun): the leakage runs the other way
}

// Pump displacement of one loop under torque control [m^3/rad], eq. 4.26 with the line volume of
// eq. 3.20: u = u_ff + u_fb + i; u_ff w_e = the flow the motors draw at their measured speed
// (eq. 4.15 with the measured w_M: the exact linearization; the thesis' K / eta_p of eq. 4.18
// substitutes the kinematic w_M = N_F w_e / g, which makes the front follow the rear wheels'
// speed, their slip included, whatever the torque); u_fb = (V/B) v / w_e with v = (dT*/dt +
// k (T* - T)) / (c V_M) the commanded pressure rate of eq. 4.24 (Fig 4.8): the target's own rate
// as well as the error, so the torque follows a moving target without the 1/k lag (the linearized
// plant is an integrator, eq. 4.25: v = y_ref' + k e is its tracking law); i the integral trim on
// the error alone, frozen while shifting or saturated.
double torqueLaw(const EcuParams& p, const Loop& l, int motors, double c, double we, bool freeze, double dt,
                 double* integ, double* ff, double* fb) {
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double u_ff = loopFlow(p, l, l.w_meas, motors) / we;
  const double u_per_Nm_s = p.line_volume_m3 / p.bulk_modulus_Pa / (c * l.VM) / we;
  const double u_err = u_per_Nm_s * p.torque_error_gain_per_s * (l.T_target - l.T_est);
  // T = c V_M dp: while V_M moves at constant torque the pressure must move the other way
  // (a shift's motor ramp takes V_M x 4 in F1); without this term the torque overshoots by the
  // ramp's rate / k.
  const double u_vm = -p.line_volume_m3 / p.bulk_modulus_Pa * l.VM_rate / l.VM * l.dp_motor / we;
  const double u_fb = u_err + u_per_Nm_s * l.T_rate + u_vm;
  const double u_pi = u_ff + u_fb + *integ;
  const bool saturated = (u_pi >= Vp_max && u_fb > 0) || (u_pi <= 0 && u_fb < 0);
  if (!freeze && !saturated) {
    const double lim = p.torque_integral_limit * Vp_max;
    *integ = clamp(*integ + dt * p.torque_integral_gain_per_s * u_err, -lim, lim);
  }
  *ff = u_ff / Vp_max;
  *fb = u_fb / Vp_max;
  return clamp(u_ff + u_fb + *integ, 0, Vp_max);
}

// Pump displacement of one loop while the clutches are open [m^3/rad]: the flow the unloaded
// motors draw at the synchronous speed, with an integral trim on the measured motor speed, so
// the motors reach wheel speed x N_F before the clutches close (no slip across them at closing).
double syncLaw(const EcuParams& p, const Loop& l, int motors, double we, double dt, double* integ, double* ff) {
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double u_ff = loopFlow(p, l, l.w_ref, motors) / we;
  const double lim = p.torque_integral_limit * Vp_max;
  // Anti-windup: integration only near synchronism, once the swashplate has arrived (the motors'
  // spin-up after a stroke is the feedforward's work; integrating it overshoots).
  const double u_prev = clamp(u_ff + *integ, 0, Vp_max);
  if (std::fabs(std::fabs(l.swash) * Vp_max - u_prev) < p.swash_zero_band * Vp_max &&
      std::fabs(l.w_sync - l.w_ref) < 2.5 * p.sync_band_ratio * l.w_ref)
    *integ = clamp(*integ + dt * p.sync_gain_per_s * (l.w_ref - l.w_sync) * l.VM / we, -lim, lim);
  *ff = u_ff / Vp_max;
  return clamp(u_ff + *integ, 0, Vp_max);
}

// Slip limiter factor on a loop's torque (README.md "Slip limiter"): 1 while the measured motor
// speed is within slip_band of the expected one, falling linearly to 0 over slip_cut_width.
double slipFactor(const EcuParams& p, const Loop& l, double* rel) {
  const double floor = p.skid_speed_floor_rpm * kRadpsPerRpm;
  *rel = (l.w_meas - l.w_ref) / (l.w_ref > floor ? l.w_ref : floor);
  return clamp(1.0 - (*rel - p.slip_band) / p.slip_cut_width, 0, 1);
}

}  // namespace

const char* toString(AwdState s) {
  switch (s) {
    case AwdState::Off: return "off";
    case AwdState::Standby: return "standby";
    case AwdState::Active: return "active";
    case AwdState::Creep: return "creep";
    case AwdState::Fault: return "fault";
    case AwdState::Sync: return "sync";
    case AwdState::Engage: return "engage";
    case AwdState::Ramp: return "ramp";
    case AwdState::Release: return "release";
  }
  return "?";
}

EcuOutput ecuStep(const EcuParams& p, EcuState& s, const EcuInput& in, double dt) {
  EcuOutput o;

  // ---- 1. Inputs: decode the J1939 frames, check the analog sensors ------------------------
  j1939::Eec1 eec1;
  j1939::Eec2 eec2;
  j1939::Eec3 eec3;
  j1939::Etc2 etc2;
  j1939::Ccvs1 ccvs1;
  j1939::decode(in.eec1, &eec1);
  j1939::decode(in.eec2, &eec2);
  j1939::decode(in.eec3, &eec3);
  j1939::decode(in.etc2, &etc2);
  j1939::decode(in.ccvs1, &ccvs1);

  const bool sensors_ok =
      std::isfinite(in.motor_speed_left_rpm) && std::isfinite(in.motor_speed_right_rpm) &&
      std::isfinite(in.pump_pressure_high_bar) && std::isfinite(in.pump_pressure_low_bar) &&
      std::isfinite(in.swash_position) && std::isfinite(in.pump2_pressure_high_bar) &&
      std::isfinite(in.pump2_pressure_low_bar) && std::isfinite(in.swash2_position) &&
      std::isfinite(in.articulation_deg) && std::isfinite(in.wheel_steer_deg) && std::isfinite(in.inclination_deg);
  const bool signals_ok = sensors_ok && eec1.engine_speed_rpm.valid() &&
                          eec1.actual_torque_pct.valid() && gearOk(etc2.selected) &&
                          gearOk(etc2.current);

  const double we_rpm = eec1.engine_speed_rpm.v;
  // The laws divide by the engine speed: never by less than the running minimum (an engine that
  // stalls with the clutches closed is released with finite commands).
  const double we = std::fmax(we_rpm, p.min_engine_speed_rpm) * kRadpsPerRpm;
  const double torque_pct = eec1.actual_torque_pct.v;
  const double Te = torque_pct / 100.0 * p.engine_reference_torque_Nm;
  // No EEC3: friction unknown, taken as 0 (the allocation then over-estimates the rear torque).
  const double Tfric = eec3.nominal_friction_pct.valid() ? eec3.nominal_friction_pct.v / 100.0 * p.engine_reference_torque_Nm : 0.0;
  // Net torque (indicated - friction) for the allocation, averaged within the frames' resolution:
  // EEC1 and EEC3 come in 1 % counts (8 Nm), and at part load in F1 the net torque is a few counts,
  // so one count flipping is a 25 % step of the front's target (which, through the governor, flips
  // the next). The mean of the flipping counts is the true torque; a change beyond the counts'
  // band (a lift-off, a kick-down) passes at once. Resolution 0: the frames taken as exact.
  const double net_raw = Te - Tfric;
  {
    const double band = 2.0 * p.eec1_torque_resolution_pct / 100.0 * p.engine_reference_torque_Nm;
    if (!s.net_init) { s.net_filt_Nm = net_raw; s.net_init = true; }
    s.net_filt_Nm += dt / (p.torque_average_time_s + dt) * (net_raw - s.net_filt_Nm);
    s.net_filt_Nm = clamp(s.net_filt_Nm, net_raw - band, net_raw + band);
  }
  const double net_Nm = s.net_filt_Nm;
  const bool park = etc2.selected.park || etc2.current.park;
  const int sel = signals_ok ? etc2.selected.gear : 0;
  const int cur = signals_ok ? etc2.current.gear : 0;
  const bool brake = ccvs1.brake == j1939::Switch::On;
  o.engine_speed_rpm = we_rpm;
  o.engine_torque_Nm = Te;

  // ---- 2. Rear reference speed: CCVS1 wheel-based speed (the rear wheels' peripheral speed, so
  //         it carries their slip), else eq. 4.14 from the engine -----------------------------
  double v = 0;
  if (ccvs1.wheel_speed_kmh.valid())
    v = ccvs1.wheel_speed_kmh.v * kMpsPerKmh;
  else if (rearRatio(p, cur) > 0)
    v = we * p.wheel_radius_m / rearRatio(p, cur);
  o.vehicle_speed_kmh = v / kMpsPerKmh;

  // ---- 3. Acceleration (first-order filtered derivative, backward Euler: exact on a ramp) ---
  if (!s.speed_init) {
    s.speed_filt_mps = v;
    s.speed_init = true;
  }
  const double tau = p.decel_filter_time_s;
  s.speed_filt_mps += dt / (tau + dt) * (v - s.speed_filt_mps);
  const double accel = (v - s.speed_filt_mps) / tau;
  o.accel_mps2 = accel;
  // The engine speed's rate, filtered the same way (the pump lead, section 13).
  if (s.we_filt <= 0) s.we_filt = we;
  s.we_filt += dt / (tau + dt) * (we - s.we_filt);
  const double we_dot = (we - s.we_filt) / tau;
  // Deceleration in overrun (thesis simulation 3: no pump displacement while the machine slows);
  // a machine slowed by a load keeps a high engine torque and stays driven. Debounced, and not
  // counted while the drive engages, so the engagement's own transient cannot trip it.
  const bool engaging = s.state == AwdState::Sync || s.state == AwdState::Engage || s.state == AwdState::Ramp;
  const bool decel_now = accel < -p.decel_on_mps2 && torque_pct < p.decel_max_engine_torque_pct &&
                         !p.hydrostatic_retarding;
  s.decel_s = decel_now && !engaging ? s.decel_s + dt : 0;
  if (s.decel_s >= p.decel_debounce_s)
    s.decel = true;
  else if (accel > -p.decel_off_mps2)
    s.decel = false;
  const double kmh = o.vehicle_speed_kmh;
  if (kmh > p.max_speed_kmh)
    s.overspeed = true;
  else if (kmh < p.max_speed_kmh - p.speed_hysteresis_kmh)
    s.overspeed = false;

  // ---- 4. What the operator asks, and what stops it (Fig 4.27) ------------------------------
  const bool work = in.mode == Mode::WorkTravel;
  const bool creep = in.mode == Mode::Creep;
  std::uint32_t r = 0;
  int want_dir = 0;
  bool shifting = false;
  if (!work && !creep) {
    r |= kReasonMode;
  } else if (!signals_ok) {
    r |= kReasonSignalFault;
  } else if (work) {
    if (!in.awd_button) r |= kReasonButton;
    want_dir = sign(sel != 0 ? sel : cur);
    shifting = sel != 0 && cur != sel;  // the host reports current gear 0 while the gear is open
    s.shift_s = shifting ? s.shift_s + dt : 0;
    if (park)
      r |= kReasonPark;
    else if (sel == 0 || (shifting && s.shift_s > p.shift_timeout_s))
      r |= kReasonNeutral;
    if (brake) r |= kReasonBrake;
    if (s.decel) r |= kReasonDecel;
    if (s.overspeed) r |= kReasonOverspeed;
    if (we_rpm < p.min_engine_speed_rpm) r |= kReasonEngineStopped;
  } else {  // creep: front-only drive, transmission in neutral, direction from the lever
    if (!eec2.accelerator_pedal_pct.valid()) r |= kReasonSignalFault;
    want_dir = sign(in.direction);
    if (park) r |= kReasonPark;
    if (sel != 0 || cur != 0) r |= kReasonGearInCreep;
    if (want_dir == 0) r |= kReasonNoDirection;
    if (brake) r |= kReasonBrake;
    if (we_rpm < p.min_engine_speed_rpm) r |= kReasonEngineStopped;
  }

  // ---- 5. Direction: swash sign and F/R valves. A change of a latched direction releases the
  //         drive, waits direction_change_time_s with the pump at zero (skipped when the pump was
  //         not stroked), and needs the swashplate at zero and the machine below
  //         reversal_speed_kmh: the CCVS1 speed has no sign, so the machine must have stopped
  //         before the front is driven the other way. -------------------------------------------
  const bool swash_zero = std::fabs(in.swash_position) <= p.swash_zero_band &&
                          (p.pump_loops < 2 || std::fabs(in.swash2_position) <= p.swash_zero_band);
  if (want_dir != 0 && want_dir != s.direction) {
    if (s.direction == 0) {
      s.direction = want_dir;  // first engagement after power-on
    } else {
      if (!s.dir_changing) {
        s.dir_changing = true;
        s.dir_change_s = stroked(s.state) ? 0 : p.direction_change_time_s;
      } else if (!stroked(s.state)) {
        s.dir_change_s += dt;  // the wait counts once the drive has let go
      }
      if (s.dir_change_s >= p.direction_change_time_s && swash_zero && kmh < p.reversal_speed_kmh) {
        s.direction = want_dir;
        s.dir_changing = false;
        s.held_torque_Nm = 0;  // nothing of the old direction's torque survives the change
      } else {
        r |= kReasonDirectionChange;
      }
    }
  } else if (want_dir == s.direction) {
    s.dir_changing = false;  // back to the latched direction: change cancelled
  }

  // ---- 6. Turn geometry: the wheel speeds the machine's kinematics give (turn_geometry.h) -----
  const TurnRatios tr = turnRatios(p.geometry, in.articulation_deg * kRadPerDeg, in.wheel_steer_deg * kRadPerDeg);
  o.turn_front_ratio = tr.front_centre;

  // ---- 7. Motor displacement: per-gear table (thesis 4.1.4) ---------------------------------
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double eta_p = p.pump_volumetric_efficiency;
  const double eta_M = p.motor_volumetric_efficiency;
  // Motor speed per unit of turn ratio that the rear wheels' speed gives (rolling-radius
  // calibration included); x the front centre's ratio: the synchronous speed of both motors.
  const double w_scale = (1.0 + p.front_lead) * v / p.wheel_radius_m * p.hub_ratio;
  const double w_ref_centre = w_scale * tr.front_centre;
  auto motorTarget = [&](bool to_creep) {
    if (to_creep) return p.creep_motor_cmd;
    double m = motorTable(p, sel);
    // Cap: the motors' flow at the present speed must fit the pump (after a downshift the machine
    // still runs at the old gear's speed); V_M <= margin eta_p eta_M Vp_max w_e / w_M* per pump.
    if (w_ref_centre > 0) {
      const double motors_per_pump = p.pump_loops >= 2 ? 1.0 : 2.0;
      const double Vm_fit = p.motor_flow_margin * eta_p * eta_M * Vp_max * we / w_ref_centre / motors_per_pump / kM3PerRadPerCc;
      const double m_fit = (Vm_fit - p.motor_min_displacement_cc) / (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
      if (m_fit < m) m = m_fit;
    }
    return clamp(m, 0, 1);
  };

  // ---- 8. State (README.md: state diagram) --------------------------------------------------
  // The drive is wanted when nothing stops it; it leads to Creep in creep mode, else Active.
  const bool fault = (r & kReasonSignalFault) != 0;
  const bool want = !fault && r == 0;
  const bool want_creep = creep;
  AwdState st = s.state;
  const AwdState rest = fault ? AwdState::Fault : (r & (kReasonMode | kReasonButton)) ? AwdState::Off : AwdState::Standby;
  auto enter = [&](AwdState n) {
    if (n != st) s.phase_s = 0;
    st = n;
  };
  s.phase_s += dt;
  if (fault) {
    enter(AwdState::Fault);  // a lost signal: everything off at once
  } else if (clutched(st) && (!want || s.creep_drive != want_creep)) {
    if (st != AwdState::Release) {
      s.release_from_Nm = s.last_target_Nm;  // ramped down from the last cycle's target
      s.ramp = 1;
      s.release_open = false;
      enter(AwdState::Release);
    }
  } else if (!want) {
    if (!clutched(st)) enter(rest);
  } else {
    switch (st) {
      case AwdState::Off:
      case AwdState::Standby:
      case AwdState::Fault:
        s.creep_drive = want_creep;
        enter(AwdState::Sync);
        break;
      case AwdState::Release:  // wanted again before the clutches opened: ramp back up from 0
        if (!s.release_open) {
          s.ramp = 0;
          enter(s.creep_drive ? AwdState::Creep : AwdState::Ramp);
        }
        break;
      default:
        break;
    }
  }

  // ---- 9. Motor command --------------------------------------------------------------------
  if (st == AwdState::Sync || st == AwdState::Release) {
    // Sync: the motors stay where they are (at minimum from rest), so the pump reaches the
    // synchronous flow in one short stroke; they go to the gear's displacement once the clutches
    // hold, the torque loop following (it uses the controller's model of the displacement).
    // Release: the torque goes to zero at the present displacement.
  } else {
    const double target = clutched(st) ? motorTarget(s.creep_drive) : 0.0;  // at rest: minimum
    s.motor_cmd = rampToward(s.motor_cmd, target, p.motor_ramp_per_s * dt);  // ramp at shifts
  }
  // The motors' displacement follows the command at the actuator's rate: the laws below use the
  // controller's model of that (a rate limiter), so the flows stay right while it moves.
  const double Vm_cmd_cc = p.motor_min_displacement_cc + s.motor_cmd * (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
  if (s.motor_disp_cc <= 0) s.motor_disp_cc = p.motor_min_displacement_cc;
  const double Vm_old_cc = s.motor_disp_cc;
  s.motor_disp_cc = rampToward(s.motor_disp_cc, Vm_cmd_cc, p.motor_displacement_rate_cc_per_s * dt);
  const double Vm_rate = (s.motor_disp_cc - Vm_old_cc) * kM3PerRadPerCc / dt;  // [m^3/rad/s]
  const double Vm_each = s.motor_disp_cc * kM3PerRadPerCc;

  // ---- 10. The loops, their torques from the measured pressures ------------------------------
  // T = N_F eta_f V_M dp (eq. 4.3, 4.13). With one pump the sensor sits upstream of the divider
  // valve: the motors see the pump's dp less the valve's loss at the pump flow (eq. 4.12, the
  // flow from the swashplate and the engine speed, eq. 2.12).
  const int nloops = p.pump_loops >= 2 ? 2 : 1;
  const double c = p.hub_ratio * p.front_torque_efficiency;
  const double nL = std::fabs(in.motor_speed_left_rpm) * kRadpsPerRpm;
  const double nR = std::fabs(in.motor_speed_right_rpm) * kRadpsPerRpm;
  Loop L[2];
  const double hi[2] = {in.pump_pressure_high_bar, in.pump2_pressure_high_bar};
  const double lo[2] = {in.pump_pressure_low_bar, in.pump2_pressure_low_bar};
  const double sw[2] = {in.swash_position, in.swash2_position};
  double T_est_total = 0;
  for (int k = 0; k < nloops; ++k) {
    Loop& l = L[k];
    l.VM = nloops == 1 ? 2.0 * Vm_each : Vm_each;  // eq. 4.9
    l.w_ref = nloops == 1 ? w_ref_centre : w_scale * (k == 0 ? tr.front_left : tr.front_right);
    l.w_meas = nloops == 1 ? 0.5 * (nL + nR) : (k == 0 ? nL : nR);
    // Unloaded motors ring against the oil's compliance (a few Hz): Sync judges the mean speed.
    s.w_filt[k] = stroked(s.state) ? s.w_filt[k] + dt / (p.sync_filter_time_s + dt) * (l.w_meas - s.w_filt[k]) : l.w_meas;
    l.w_sync = s.w_filt[k];
    l.swash = sw[k];
    const double dp_pump_bar = hi[k] - lo[k];
    l.dp_pump = dp_pump_bar * kPaPerBar;
    double dp_valve = 0;
    if (nloops == 1) {
      const double q_lpm = std::fabs(l.swash) * Vp_max * we * eta_p * kLpmPerM3ps;
      if (q_lpm > 0)
        dp_valve = p.divider_loss_a_bar + p.divider_loss_b_bar_per_lpm * q_lpm + p.divider_loss_c_bar_per_lpm2 * q_lpm * q_lpm;
    }
    // The valve's drop is along the flow: forward flow (swash in the drive direction) loses it.
    const double dp_motor_bar = dp_pump_bar - (s.direction * l.swash >= 0 ? dp_valve : -dp_valve);
    l.dp_valve = dp_valve * kPaPerBar;
    l.dp_motor = dp_motor_bar * kPaPerBar;
    l.VM_rate = (nloops == 1 ? 2.0 : 1.0) * Vm_rate;
    // Less the motors' no-load friction while they turn (at part load it is ~10 % of the torque).
    const double turning = l.w_meas > p.skid_speed_floor_rpm * kRadpsPerRpm ? 1.0 : l.w_meas / (p.skid_speed_floor_rpm * kRadpsPerRpm);
    l.T_est = c * l.VM * dp_motor_bar * kPaPerBar - turning * p.front_friction_torque_Nm / nloops;
    T_est_total += l.T_est;
  }
  o.front_torque_estimate_Nm = T_est_total;
  o.motor_speed_ref_rpm = w_ref_centre * kRpmPerRadps;

  // ---- 11. Allocation: desired front torque from the rear's torque on the ground -------------
  // Net engine torque = indicated (EEC1) - friction (EEC3) - the pump's own load (its stroke and
  // pressures: V_p dp / eta_hm, plus its charge pump and drag), through the engaged gear and the driveline: the rear wheels'
  // torque. The front gets T_r s / (1 - s): with s the front's share of the normal load, the
  // front and rear adhesion utilisation (traction / normal force) are equal.
  // The pump's load T_p = T_0 + a T_f: drag and the divider valve's loss do not scale with this
  // cycle's front torque; the motors' pressure does (dp = T_f / (c V_M) per loop, T_p = |u| dp /
  // eta_hm). Solved with the allocation below as one fixed point, not fed back from the last
  // cycle: that loop (gain ~0.5 in F1) rang with the engine governor at ~2 Hz.
  double T0 = 0, a_load = 0;
  for (int k = 0; k < nloops; ++k) {
    const double x = std::fabs(L[k].swash) * Vp_max;
    T0 += p.pump_drag_torque_Nm + x * L[k].dp_valve / p.pump_hydromechanical_efficiency;
    a_load += x / (p.pump_hydromechanical_efficiency * c * L[k].VM) / nloops;
  }
  const double share_now = s.share > 0 ? s.share : p.front_torque_share;
  const double kf = share_now / (1.0 - share_now);
  const double g = rearRatio(p, cur);
  double T_rear;
  if (!shifting && g > 0) {
    const double G = g * p.driveline_efficiency;
    T_rear = (net_Nm - T0) * G / (1.0 + kf * G * a_load);
    if (T_rear < 0 && !p.hydrostatic_retarding) T_rear = (net_Nm - T0) * G;  // no front torque
    s.held_torque_Nm = T_rear;
    o.net_engine_torque_Nm = T_rear / G;
  } else {
    T_rear = s.held_torque_Nm;  // held while the gear is open during a shift
    o.net_engine_torque_Nm = 0;
  }
  o.rear_torque_Nm = T_rear;
  // Load share: static share, less the transfer to the rear by the grade (inclinometer), by the
  // draft at draft_height_m (estimated from the wheels' total traction less the grade, rolling
  // and inertia forces) and by the acceleration at the CG height (moments about the rear axle).
  {
    const double a = in.inclination_deg * kRadPerDeg;
    const double W = p.machine_mass_kg * kG;
    const double F_total = (T_rear + T_est_total) / p.wheel_radius_m;
    const double draft = std::max(0.0, F_total - W * (std::sin(a) + p.rolling_resistance * std::cos(a)) -
                                            p.machine_mass_kg * accel);
    const double s_raw = p.front_torque_share - p.cg_height_m / p.wheelbase_m * std::tan(a) -
                         (p.draft_height_m * draft + p.cg_height_m * p.machine_mass_kg * accel) /
                             (p.wheelbase_m * W * std::cos(a));
    const double s_now = clamp(s_raw, p.share_min, p.share_max);
    s.share = s.share > 0 ? s.share + dt / (p.share_filter_time_s + dt) * (s_now - s.share) : s_now;
  }
  o.front_load_share = s.share;
  double T_alloc = T_rear * s.share / (1.0 - s.share);
  if (!p.hydrostatic_retarding && T_alloc < 0) T_alloc = 0;  // no hydrostatic braking unless asked
  // Caps: maximum pressure, and maximum hydraulic power P = dp Q (dp Q / 600 in bar, L/min).
  {
    const double VM_all = 2.0 * Vm_each;
    const double Q_ff = VM_all * w_ref_centre / eta_M;
    double dp_cap = p.max_pressure_bar * kPaPerBar;
    if (Q_ff * dp_cap > p.max_hydraulic_power_kW * kWPerKw) dp_cap = p.max_hydraulic_power_kW * kWPerKw / Q_ff;
    const double T_cap = c * VM_all * dp_cap;
    T_alloc = clamp(T_alloc, -T_cap, T_cap);
  }

  // ---- 12. Torque targets by state, slip limiter ---------------------------------------------
  double ramp_target = 0;
  if (st == AwdState::Engage) {
    s.ramp = 0;
  } else if (st == AwdState::Ramp) {
    s.ramp = std::fmin(1.0, s.ramp + dt / p.torque_ramp_time_s);
    ramp_target = s.ramp;
  } else if (st == AwdState::Active) {
    s.ramp = 1;
    ramp_target = 1;
  } else if (st == AwdState::Release) {
    s.ramp = std::fmax(0.0, s.ramp - dt / p.release_ramp_time_s);
  }
  double slip_min_factor = 1;
  for (int k = 0; k < nloops; ++k) {
    double rel = 0;
    // Cut at once, restore over slip_recovery_time_s: restored as fast as it cuts, the band and
    // the fast torque loop made a limit cycle (0 <-> 18 kNm in 0.2 s, a full-throttle F1 start).
    const double cut_now = clutched(st) ? 1.0 - slipFactor(p, L[k], &rel) : 0.0;
    if (cut_now > s.slip_cut[k])
      s.slip_cut[k] = cut_now;
    else
      s.slip_cut[k] += dt / (p.slip_recovery_time_s + dt) * (cut_now - s.slip_cut[k]);
    const double f = 1.0 - s.slip_cut[k];
    if (k == 0 || rel > o.slip_relative) o.slip_relative = rel;
    slip_min_factor = std::fmin(slip_min_factor, f);
    const double T_loop = T_alloc / nloops * f;
    L[k].T_target = st == AwdState::Release ? s.ramp * s.release_from_Nm / nloops : ramp_target * T_loop;
    // The target's rate (backward-Euler filtered derivative, like the acceleration's): the EEC1
    // torque comes in 1 % steps, the filter spreads each over torque_rate_filter_time_s.
    // A filter time of 0 turns the rate feedforward off (the pure eq. 4.24 law).
    const double tf = p.torque_rate_filter_time_s;
    if (!clutched(st) || tf <= 0) s.target_filt_Nm[k] = L[k].T_target;
    s.target_filt_Nm[k] += dt / (tf + dt) * (L[k].T_target - s.target_filt_Nm[k]);
    L[k].T_rate = tf > 0 ? (L[k].T_target - s.target_filt_Nm[k]) / tf : 0.0;
  }
  o.slip_factor = slip_min_factor;

  // ---- 13. Pump displacement per loop --------------------------------------------------------
  double u[2] = {0, 0};
  double T_des = 0;
  for (int k = 0; k < nloops; ++k) {
    double ff = 0, fb = 0;
    if (st == AwdState::Sync) {
      // Aim a little above synchronism: whatever slip is left when the clutches bite then drives
      // the wheels instead of braking them.
      Loop ls = L[k];
      ls.w_ref *= 1.0 + p.sync_lead;
      u[k] = syncLaw(p, ls, 2 / nloops, we, dt, &s.pump_int[k], &ff);
    } else if (clutched(st) && st != AwdState::Creep) {
      u[k] = torqueLaw(p, L[k], 2 / nloops, c, we, shifting, dt, &s.pump_int[k], &ff, &fb);
      T_des += L[k].T_target;
    }
    // Lead for the swashplate's lag (pump.displacement_time_constant_s): the motors' flow V_M w_M
    // changes with the displacement model's rate and the machine's filtered acceleration, the
    // pump's with the engine's speed (a lift-off: the same stroke gives less flow); a lagging
    // pump would starve the motors, which then brake the wheels.
    if (clutched(st)) {
      const double w_dot = accel / p.wheel_radius_m * p.hub_ratio * (L[k].w_ref > 0 && w_scale > 0 ? L[k].w_ref / w_scale : 1.0);
      const double q_dot = Vm_rate * (2 / nloops) * L[k].w_meas + L[k].VM * w_dot;
      // Damping of the torque loop: with the swashplate's lag tau the loop is second order,
      // tau s^2 + s + k (zeta = 0.46 at k = 15/s, tau = 0.08 s: a 20 % overshoot through zero on a
      // lift-off). Feeding back the measured stroke's surplus over the motors' flow, with gain
      // tau k h, gives tau s^2 + (1 + tau k h) s + k: h from the damping ratio asked for.
      double damp = 0;
      if (st != AwdState::Creep) {
        const double tk = p.pump_time_constant_s * p.torque_error_gain_per_s;
        const double h = tk > 0 ? std::fmax(0.0, (2.0 * p.torque_loop_damping * std::sqrt(tk) - 1.0) / tk) : 0.0;
        const double surplus = std::fabs(L[k].swash) * Vp_max - loopFlow(p, L[k], L[k].w_meas, 2 / nloops) / we;
        damp = -h * p.torque_error_gain_per_s * surplus;
      }
      u[k] = clamp(u[k] + p.pump_time_constant_s * (q_dot / we - u[k] * we_dot / we + damp), 0, Vp_max);
    }
    if (k == 0) {
      o.pump_ff = ff;
      o.pump_fb = fb;
      o.pump_int = s.pump_int[0] / Vp_max;
    }
  }
  if (st == AwdState::Creep) {
    // Creep (thesis 1.2): front-only drive, front speed proportional to the throttle; flow
    // feedforward at the motors' displacement plus a proportional trim on the measured speed,
    // and a pressure cut-off above max_pressure_bar.
    const double wM_max = p.creep_max_speed_kmh * kMpsPerKmh / p.wheel_radius_m * p.hub_ratio;
    const double wM_ref = clamp(eec2.accelerator_pedal_pct.v / 100.0, 0, 1) * wM_max;
    o.motor_speed_ref_rpm = wM_ref * kRpmPerRadps;
    for (int k = 0; k < nloops; ++k) {
      const double wk = nloops == 1 ? wM_ref * tr.front_centre : wM_ref * (k == 0 ? tr.front_left : tr.front_right);
      const double u_ff = L[k].VM * wk / (eta_M * eta_p * we);
      const double u_fb = p.creep_speed_gain * (wk - L[k].w_meas) / wM_max * Vp_max;
      const double dp = L[k].dp_pump;
      const double cutoff = clamp(1.0 - (dp - p.max_pressure_bar * kPaPerBar) / (p.pressure_cutoff_band_bar * kPaPerBar), 0, 1);
      u[k] = clamp((u_ff + u_fb) * cutoff, 0, Vp_max);
      if (k == 0) {
        o.pump_ff = u_ff / Vp_max;
        o.pump_fb = u_fb / Vp_max;
      }
    }
  }
  if (!stroked(st)) s.pump_int[0] = s.pump_int[1] = 0;
  s.last_target_Nm = T_des;

  // ---- 14. Leaving Sync / Engage / Ramp / Release ---------------------------------------------
  if (st == AwdState::Sync) {
    // Synchronous when every loop's motors turn at the expected speed within the band (the
    // filtered speed, and the instantaneous one within three bands), held for sync_hold_s.
    bool in_band = true;
    for (int k = 0; k < nloops; ++k) {
      const double band = std::fmax(p.sync_band_rpm * kRadpsPerRpm, p.sync_band_ratio * L[k].w_ref);
      const double aim = L[k].w_ref * (1.0 + p.sync_lead);
      in_band = in_band && std::fabs(L[k].w_sync - aim) <= band && std::fabs(L[k].w_meas - aim) <= 3 * band &&
                L[k].w_meas >= L[k].w_ref;  // never slower than the wheels when the clutches bite
    }
    if (!in_band) s.phase_s = 0;
    if (s.phase_s >= p.sync_hold_s) {
      st = AwdState::Engage;
      s.phase_s = 0;
    }
  } else if (st == AwdState::Engage) {
    if (s.phase_s >= p.clutch_fill_time_s) {
      st = s.creep_drive ? AwdState::Creep : AwdState::Ramp;
      s.phase_s = 0;
    }
  } else if (st == AwdState::Ramp) {
    if (s.ramp >= 1.0) st = AwdState::Active;
  } else if (st == AwdState::Release) {
    // Two steps: the torque to zero with the clutches closed; then the clutches open while the
    // pump stays at the freewheel flow (torque target 0) until they have let go, so the wheels
    // never drive the motors against a destroking pump.
    if (!s.release_open &&
        ((s.ramp <= 0 && std::fabs(T_est_total) <= p.release_torque_Nm) || s.phase_s >= p.release_timeout_s)) {
      s.release_open = true;
      s.phase_s = 0;
    } else if (s.release_open && s.phase_s >= p.clutch_release_time_s) {
      st = rest;  // pump exactly zero from this cycle's command on
      s.phase_s = 0;
      s.release_open = false;
    }
  }
  s.state = st;
  o.state = st;
  o.reasons = r;
  o.direction = s.direction;
  o.gear = sel;

  // ---- 15. Skid: the front left/right speed difference beyond the turn geometry's own ->
  //          divider position 2, with hysteresis ------------------------------------------------
  const double mean = 0.5 * (nL + nR);
  const double floor = p.skid_speed_floor_rpm * kRadpsPerRpm;
  const double skid_ratio = std::fabs((nL - nR) / (mean > floor ? mean : floor) - tr.front_difference);
  o.skid_ratio = skid_ratio;
  const bool driving = clutched(st);
  o.skid = driving && skid_ratio > p.skid_on_ratio;
  if (!driving) {
    s.skid_lock = false;
    s.skid_clear_s = 0;
  } else if (o.skid) {
    s.skid_lock = true;
    s.skid_clear_s = 0;
  } else if (s.skid_lock) {
    s.skid_clear_s = skid_ratio < p.skid_off_ratio ? s.skid_clear_s + dt : 0;
    if (s.skid_clear_s >= p.skid_release_time_s) {
      s.skid_lock = false;
      s.skid_clear_s = 0;
    }
  }

  // ---- 16. Commands --------------------------------------------------------------------------
  AwdCommand& cmd = o.cmd;
  const bool pump_on = stroked(st);
  cmd.active = driving;
  cmd.pump_cmd = pump_on ? s.direction * (u[0] / Vp_max) : 0.0;
  cmd.pump_cmd_2 = nloops == 2 ? (pump_on ? s.direction * (u[1] / Vp_max) : 0.0) : cmd.pump_cmd;
  cmd.motor_cmd_left = cmd.motor_cmd_right = s.motor_cmd;
  cmd.clutch_valve = driving && !s.release_open;  // closed only after the motors are in sync
  cmd.fr_valve = pump_on ? s.direction : 0;
  cmd.divider_position = s.skid_lock ? 2 : 1;
  cmd.front_torque_desired_Nm = st == AwdState::Creep ? 0.0 : T_des;
  return o;
}

}  // namespace gs::ecu
