// AWD controller step (thesis 4.1.3-4.1.4, 4.2, Fig 4.27; creep mode thesis 1.2).
// Everything here runs once per control cycle: no heap, no exceptions, no I/O; the only library
// calls are <cmath> functions on doubles.
#include "hydrostatic/ecu/ecu.h"

#include <cmath>

namespace gs::ecu {

namespace {

// Exact unit factors (not parameters).
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadpsPerRpm = 2.0 * kPi / 60.0;
constexpr double kRpmPerRadps = 60.0 / (2.0 * kPi);
constexpr double kPaPerBar = 1e5;
constexpr double kLpmPerM3ps = 60000.0;  // m^3/s -> L/min
constexpr double kM3PerRadPerCc = 1e-6 / (2.0 * kPi);  // cc/rev -> m^3/rad
constexpr double kMpsPerKmh = 1.0 / 3.6;
constexpr double kWPerKw = 1e3;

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

}  // namespace

const char* toString(AwdState s) {
  switch (s) {
    case AwdState::Off: return "off";
    case AwdState::Standby: return "standby";
    case AwdState::Active: return "active";
    case AwdState::Creep: return "creep";
    case AwdState::Fault: return "fault";
  }
  return "?";
}

EcuOutput ecuStep(const EcuParams& p, EcuState& s, const EcuInput& in, double dt) {
  EcuOutput o;

  // ---- 1. Inputs: decode the J1939 frames, check the analog sensors ------------------------
  j1939::Eec1 eec1;
  j1939::Eec2 eec2;
  j1939::Etc2 etc2;
  j1939::Ccvs1 ccvs1;
  j1939::decode(in.eec1, &eec1);
  j1939::decode(in.eec2, &eec2);
  j1939::decode(in.etc2, &etc2);
  j1939::decode(in.ccvs1, &ccvs1);

  const bool sensors_ok = std::isfinite(in.motor_speed_left_rpm) &&
                          std::isfinite(in.motor_speed_right_rpm) &&
                          std::isfinite(in.pump_pressure_high_bar) &&
                          std::isfinite(in.pump_pressure_low_bar) && std::isfinite(in.swash_position);
  const bool signals_ok = sensors_ok && eec1.engine_speed_rpm.valid() &&
                          eec1.actual_torque_pct.valid() && gearOk(etc2.selected) &&
                          gearOk(etc2.current);

  const double we_rpm = eec1.engine_speed_rpm.v;
  const double we = we_rpm * kRadpsPerRpm;
  const double torque_pct = eec1.actual_torque_pct.v;
  const double Te = torque_pct / 100.0 * p.engine_reference_torque_Nm;
  const bool park = etc2.selected.park || etc2.current.park;
  const int sel = signals_ok ? etc2.selected.gear : 0;
  const int cur = signals_ok ? etc2.current.gear : 0;
  const bool brake = ccvs1.brake == j1939::Switch::On;
  o.engine_speed_rpm = we_rpm;
  o.engine_torque_Nm = Te;

  // ---- 2. Rear reference speed: CCVS1 wheel-based speed, else eq. 4.14 from the engine -------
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
  // Deceleration in overrun (thesis simulation 3: the pump gives no displacement while the
  // machine slows); a machine slowed by a load keeps a high engine torque and stays driven.
  if (accel < -p.decel_on_mps2 && torque_pct < p.decel_max_engine_torque_pct)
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

  // ---- 5. Direction: swash sign and F/R valves. A change of a latched direction strokes the
  //         pump to zero, waits direction_change_time_s with both valves off (skipped when the
  //         pump was not driving), and needs the swashplate at zero and the machine below
  //         reversal_speed_kmh: the CCVS1 speed has no sign, so the machine must have stopped
  //         before the front is driven the other way. -------------------------------------------
  const bool was_driving = s.state == AwdState::Active || s.state == AwdState::Creep;
  const bool swash_zero = std::fabs(in.swash_position) <= p.swash_zero_band;
  if (want_dir != 0 && want_dir != s.direction) {
    if (s.direction == 0) {
      s.direction = want_dir;  // first engagement after power-on
    } else {
      if (!s.dir_changing) {
        s.dir_changing = true;
        s.dir_change_s = was_driving ? 0 : p.direction_change_time_s;
      } else {
        s.dir_change_s += dt;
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

  // ---- 6. State ------------------------------------------------------------------------------
  AwdState next;
  if (r & kReasonSignalFault)
    next = AwdState::Fault;
  else if (r & (kReasonMode | kReasonButton))
    next = AwdState::Off;
  else if (r)
    next = AwdState::Standby;
  else
    next = creep ? AwdState::Creep : AwdState::Active;
  s.state = next;
  const bool driving = next == AwdState::Active || next == AwdState::Creep;
  o.state = next;
  o.reasons = r;
  o.direction = s.direction;
  o.gear = sel;

  // ---- 7. Motor displacement: per-gear table, ramped (thesis 4.1.4) ------------------------
  double motor_target = 0;  // at rest the motors go to minimum displacement
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double eta_p = p.pump_volumetric_efficiency;
  const double eta_M = p.motor_volumetric_efficiency;
  if (next == AwdState::Active) {
    motor_target = motorTable(p, sel);
    // Cap: the motors' flow at the present speed must fit the pump (after a downshift the
    // machine still runs at the old gear's speed); V_M <= margin eta_p eta_M Vp_max w_e / w_M*.
    const double wM = (1.0 + p.front_lead) * v / p.wheel_radius_m * p.hub_ratio;
    if (wM > 0) {
      const double Vm_fit = 0.5 * p.motor_flow_margin * eta_p * eta_M * Vp_max * we / wM / kM3PerRadPerCc;
      const double m_fit = (Vm_fit - p.motor_min_displacement_cc) /
                           (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
      if (m_fit < motor_target) motor_target = m_fit;
    }
  }
  if (next == AwdState::Creep) motor_target = p.creep_motor_cmd;
  s.motor_cmd = rampToward(s.motor_cmd, clamp(motor_target, 0, 1), p.motor_ramp_per_s * dt);
  const double Vm_each = (p.motor_min_displacement_cc +
                          s.motor_cmd * (p.motor_max_displacement_cc - p.motor_min_displacement_cc)) *
                         kM3PerRadPerCc;
  const double VM = 2.0 * Vm_each;  // eq. 4.9

  // Front wheel torque from the measured pressure difference: T = N_F eta_f V_M dp (eq. 4.3, 4.13
  // without the divider loss, which the thesis neglects before eq. 4.22).
  // The pressure sensor sits at the pump, upstream of the divider valve: the motors see the
  // pump's pressure difference less the valve's loss at the pump flow (eq. 4.12; the flow from
  // the swashplate position and engine speed, eq. 2.12 with the volumetric efficiency).
  const double q_lpm = std::fabs(in.swash_position) * Vp_max * we * eta_p * kLpmPerM3ps;
  const double dp_valve = q_lpm > 0 ? p.divider_loss_a_bar + p.divider_loss_b_bar_per_lpm * q_lpm +
                                          p.divider_loss_c_bar_per_lpm2 * q_lpm * q_lpm
                                    : 0.0;
  const double dp_pump_bar = in.pump_pressure_high_bar - in.pump_pressure_low_bar;
  const double dp_motor_bar = dp_pump_bar >= 0 ? std::max(0.0, dp_pump_bar - dp_valve)
                                               : std::min(0.0, dp_pump_bar + dp_valve);
  const double dp = dp_motor_bar * kPaPerBar;
  const double c = p.hub_ratio * p.front_torque_efficiency;
  const double T_est = c * VM * dp;
  o.front_torque_estimate_Nm = T_est;

  // ---- 8. Pump displacement ------------------------------------------------------------------
  double u = 0, T_des = 0;
  if (next == AwdState::Active) {
    // Desired front torque: the engine torque through the rear driveline, times the front share
    // of the power regulation (thesis 4.1.1); held while the gear is open during a shift.
    const double g = rearRatio(p, cur);
    double T_raw;
    if (!shifting && g > 0) {
      T_raw = p.front_torque_share * (Te > 0 ? Te : 0) * g * p.driveline_efficiency;
      s.held_torque_Nm = T_raw;
    } else {
      T_raw = s.held_torque_Nm;
    }
    // Kinematic synchronisation with the front lead: w_M* = (1 + lead) v / r * N_F (eq. 4.14).
    const double wM_ref = (1.0 + p.front_lead) * v / p.wheel_radius_m * p.hub_ratio;
    o.motor_speed_ref_rpm = wM_ref * kRpmPerRadps;
    const double Q_ff = VM * wM_ref / eta_M;  // eq. 4.5-4.8
    // Caps: maximum pressure, and maximum hydraulic power P = dp Q (dp Q / 600 in bar, L/min).
    double dp_cap = p.max_pressure_bar * kPaPerBar;
    if (Q_ff * dp_cap > p.max_hydraulic_power_kW * kWPerKw)
      dp_cap = p.max_hydraulic_power_kW * kWPerKw / Q_ff;
    const double T_cap = c * VM * dp_cap;
    T_des = T_raw < T_cap ? T_raw : T_cap;
    // eq. 4.26: u = (v + B w_e K) / (B w_e eta_p), with the line volume V of eq. 3.20
    // (dp/dt = B/V sum Q) and v = the commanded pressure rate, k (T* - T) / (c V_M) (Fig 4.8).
    const double u_ff = Q_ff / (eta_p * we);  // = K / eta_p when v = w_e r / g (eq. 4.18)
    const double pdot_cmd = p.torque_error_gain_per_s * (T_des - T_est) / (c * VM);
    const double u_fb = p.line_volume_m3 / p.bulk_modulus_Pa * pdot_cmd / (eta_p * we);
    // Integral of the feedback (torque_integral_gain_per_s; 0 = the thesis' law): the plant's
    // flow differs from eq. 4.20's by leakage and slip, which a proportional law leaves as a
    // steady torque error. Frozen while the gear is open and while u saturates (anti-windup).
    const double u_pi = u_ff + u_fb + s.pump_int;
    const bool saturated = (u_pi >= Vp_max && u_fb > 0) || (u_pi <= 0 && u_fb < 0);
    if (!shifting && !saturated) {
      const double lim = p.torque_integral_limit * Vp_max;
      s.pump_int = clamp(s.pump_int + dt * p.torque_integral_gain_per_s * u_fb, -lim, lim);
    }
    u = clamp(u_ff + u_fb + s.pump_int, 0, Vp_max);
    o.pump_ff = u_ff / Vp_max;
    o.pump_fb = u_fb / Vp_max;
    o.pump_int = s.pump_int / Vp_max;
  } else if (next == AwdState::Creep) {
    // Creep (thesis 1.2): front-only drive, front speed proportional to the throttle; flow
    // feedforward at the motors' displacement plus a proportional trim on the measured speed,
    // and a pressure cut-off above max_pressure_bar.
    const double wM_max = p.creep_max_speed_kmh * kMpsPerKmh / p.wheel_radius_m * p.hub_ratio;
    const double wM_ref = clamp(eec2.accelerator_pedal_pct.v / 100.0, 0, 1) * wM_max;
    const double wM_meas =
        0.5 * (std::fabs(in.motor_speed_left_rpm) + std::fabs(in.motor_speed_right_rpm)) * kRadpsPerRpm;
    o.motor_speed_ref_rpm = wM_ref * kRpmPerRadps;
    const double u_ff = VM * wM_ref / (eta_M * eta_p * we);
    const double u_fb = p.creep_speed_gain * (wM_ref - wM_meas) / wM_max * Vp_max;
    const double cutoff =
        clamp(1.0 - (dp - p.max_pressure_bar * kPaPerBar) / (p.pressure_cutoff_band_bar * kPaPerBar), 0, 1);
    u = clamp((u_ff + u_fb) * cutoff, 0, Vp_max);
    o.pump_ff = u_ff / Vp_max;
    o.pump_fb = u_fb / Vp_max;
  }

  if (next != AwdState::Active) s.pump_int = 0;

  // ---- 9. Skid: left/right front speed difference -> divider position 2, with hysteresis ----
  const double nL = std::fabs(in.motor_speed_left_rpm), nR = std::fabs(in.motor_speed_right_rpm);
  const double mean = 0.5 * (nL + nR);
  const double skid_ratio =
      std::fabs(nL - nR) / (mean > p.skid_speed_floor_rpm ? mean : p.skid_speed_floor_rpm);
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

  // ---- 10. Commands --------------------------------------------------------------------------
  AwdCommand& cmd = o.cmd;
  cmd.active = driving;
  cmd.pump_cmd = driving ? s.direction * (u / Vp_max) : 0.0;
  cmd.motor_cmd_left = cmd.motor_cmd_right = s.motor_cmd;
  cmd.clutch_valve = driving;  // freewheel clutches engaged only while driving
  cmd.fr_valve = driving ? s.direction : 0;
  cmd.divider_position = s.skid_lock ? 2 : 1;
  cmd.front_torque_desired_Nm = T_des;
  return o;
}

}  // namespace gs::ecu
