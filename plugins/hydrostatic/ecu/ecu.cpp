// AWD controller step (thesis 4.1.3-4.1.4, 4.2, Fig 4.27 extended with the engagement states;
// creep mode thesis 1.2): the orchestrator, and the steps that read the inputs and run the state
// machine. The allocation is in ecu_allocation.cpp, the torque loop in ecu_torque_loop.cpp.
// Everything here runs once per control cycle: no heap, no exceptions, no I/O; the only library
// calls are <cmath> functions on doubles.
#include "hydrostatic/ecu/ecu.h"

#include <cmath>

#include "hydrostatic/ecu/ecu_cycle.h"

namespace gs::ecu {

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

const char* reasonName(std::uint32_t bit) {
  switch (bit) {
    case kReasonMode: return "mode";
    case kReasonButton: return "button off";
    case kReasonNeutral: return "neutral";
    case kReasonPark: return "park";
    case kReasonBrake: return "brake";
    case kReasonDecel: return "decelerating";
    case kReasonOverspeed: return "overspeed";
    case kReasonDirectionChange: return "direction change";
    case kReasonEngineStopped: return "engine stopped";
    case kReasonGearInCreep: return "gear in creep";
    case kReasonNoDirection: return "no direction";
    case kReasonSignalFault: return "signal fault";
    default: return "?";
  }
}

EcuOutput ecuStep(const EcuParams& p, EcuState& s, const EcuInput& in, double dt) {
  using namespace cycle;
  EcuOutput o;
  Cycle c;
  c.dt = dt;
  readInputs(p, s, in, c, o);        // 1. J1939 frames and sensors
  referenceSpeed(p, c, o);           // 2. the rear wheels' speed
  motion(p, s, c, o);                // 3. acceleration, deceleration and overspeed latches
  reasons(p, s, in, c);              // 4. what the operator asks, and what stops it
  direction(p, s, in, c);            // 5. the latched drive direction
  kinematics(p, s, in, c, o);        // 6-7. turn geometry, synchronous motor speed
  nextState(s, in, c);               // 8. the state diagram
  motorDisplacement(p, s, c);        // 9. motor command and the model of its displacement
  measureLoops(p, s, in, c, o);      // 10. each loop's pressures, speeds and torque
  allocate(p, s, in, c, o);          // 11. the front's torque from the rear's
  torqueTargets(p, s, c, o);         // 12. by state, slip limiter
  pumpCommands(p, s, c, o);          // 13. pump displacement per loop
  leaveTransientStates(p, s, c);     // 14. Sync / Engage / Ramp / Release exits
  s.state = c.st;
  o.state = c.st;
  o.reasons = c.reasons;
  o.direction = s.direction;
  o.gear = c.sel;
  skid(p, s, in, c, o);              // 15. divider lock on a skid
  commands(p, s, c, o);              // 16. valves, pumps, motors
  return o;
}

namespace cycle {

namespace {

int sign(int x) { return (x > 0) - (x < 0); }
bool gearInRange(int g) { return g >= -kReverseGears && g <= kForwardGears; }
bool gearOk(const j1939::Gear& g) { return g.park || (g.valid() && gearInRange(g.gear)); }

// Motor displacement command of a gear (thesis 4.1.4 look-up table); 0 for neutral.
double motorTable(const EcuParams& p, int g) {
  if (g > 0 && g <= kForwardGears) return p.motor_cmd_forward[g - 1];
  if (g < 0 && -g <= kReverseGears) return p.motor_cmd_reverse[-g - 1];
  return 0;
}

}  // namespace

// The front wheels' mean peripheral speed from their hub sensors, signed (+ = forward) [m/s].
double frontWheelsSpeed(const EcuParams& p, const EcuInput& in) {
  return 0.5 * (in.front_wheel_speed_left_rpm + in.front_wheel_speed_right_rpm) * kRadpsPerRpm * p.wheel_radius_m;
}

double rearRatio(const EcuParams& p, int g) {
  if (g > 0 && g <= kForwardGears) return p.rear_ratio_forward[g - 1];
  if (g < 0 && -g <= kReverseGears) return p.rear_ratio_reverse[-g - 1];
  return 0;
}

// ---- 1. Inputs: decode the J1939 frames, check the analog sensors --------------------------
void readInputs(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c, EcuOutput& o) {
  j1939::Eec1 eec1;
  j1939::Eec3 eec3;
  j1939::Etc2 etc2;
  j1939::Ccvs1 ccvs1;
  j1939::decode(in.eec1, &eec1);
  j1939::decode(in.eec2, &c.eec2);
  j1939::decode(in.eec3, &eec3);
  j1939::decode(in.etc2, &etc2);
  j1939::decode(in.ccvs1, &ccvs1);

  const bool sensors_ok =
      std::isfinite(in.motor_speed_left_rpm) && std::isfinite(in.motor_speed_right_rpm) &&
      std::isfinite(in.pump_pressure_high_bar) && std::isfinite(in.pump_pressure_low_bar) &&
      std::isfinite(in.swash_position) && std::isfinite(in.pump2_pressure_high_bar) &&
      std::isfinite(in.pump2_pressure_low_bar) && std::isfinite(in.swash2_position) &&
      std::isfinite(in.articulation_deg) && std::isfinite(in.wheel_steer_deg) && std::isfinite(in.inclination_deg) &&
      std::isfinite(in.front_wheel_speed_left_rpm) && std::isfinite(in.front_wheel_speed_right_rpm);
  c.signals_ok = sensors_ok && eec1.engine_speed_rpm.valid() && eec1.actual_torque_pct.valid() &&
                 gearOk(etc2.selected) && gearOk(etc2.current);

  c.we_rpm = eec1.engine_speed_rpm.v;
  // The laws divide by the engine speed: never by less than the running minimum (an engine that
  // stalls with the clutches closed is released with finite commands).
  c.we = std::fmax(c.we_rpm, p.min_engine_speed_rpm) * kRadpsPerRpm;
  c.torque_pct = eec1.actual_torque_pct.v;
  const double Te = c.torque_pct / 100.0 * p.engine_reference_torque_Nm;
  // No EEC3: friction unknown, taken as 0 (the allocation then over-estimates the rear torque).
  const double Tfric = eec3.nominal_friction_pct.valid() ? eec3.nominal_friction_pct.v / 100.0 * p.engine_reference_torque_Nm : 0.0;
  // Net torque (indicated - friction) for the allocation, averaged within the frames' resolution:
  // EEC1 and EEC3 come in 1 % counts (8 Nm), and at part load in F1 the net torque is a few counts,
  // so one count flipping is a 25 % step of the front's target (which, through the governor, flips
  // the next). The mean of the flipping counts is the true torque; a change beyond the counts'
  // band (a lift-off, a kick-down) passes at once. Resolution 0: the frames taken as exact.
  const double net_raw = Te - Tfric;
  const double band = 2.0 * p.eec1_torque_resolution_pct / 100.0 * p.engine_reference_torque_Nm;
  if (!s.net_init) {
    s.net_filt_Nm = net_raw;
    s.net_init = true;
  }
  s.net_filt_Nm += c.dt / (p.torque_average_time_s + c.dt) * (net_raw - s.net_filt_Nm);
  s.net_filt_Nm = clamp(s.net_filt_Nm, net_raw - band, net_raw + band);
  c.net_Nm = s.net_filt_Nm;
  c.park = etc2.selected.park || etc2.current.park;
  c.sel = c.signals_ok ? etc2.selected.gear : 0;
  c.cur = c.signals_ok ? etc2.current.gear : 0;
  c.brake = ccvs1.brake == j1939::Switch::On;
  o.engine_speed_rpm = c.we_rpm;
  o.engine_torque_Nm = Te;
  c.has_wheel_speed = ccvs1.wheel_speed_kmh.valid();
  if (c.has_wheel_speed) c.v = ccvs1.wheel_speed_kmh.v * kMpsPerKmh;
}

// ---- 2. Rear reference speed: CCVS1 wheel-based speed (the rear wheels' peripheral speed, so it
//         carries their slip), else eq. 4.14 from the engine ------------------------------------
void referenceSpeed(const EcuParams& p, Cycle& c, EcuOutput& o) {
  if (!c.has_wheel_speed && rearRatio(p, c.cur) > 0) c.v = c.we * p.wheel_radius_m / rearRatio(p, c.cur);
  o.vehicle_speed_kmh = c.v / kMpsPerKmh;
  c.kmh = o.vehicle_speed_kmh;
}

// ---- 3. Acceleration (first-order filtered derivative, backward Euler: exact on a ramp) -----
void motion(const EcuParams& p, EcuState& s, Cycle& c, EcuOutput& o) {
  const double dt = c.dt;
  if (!s.speed_init) {
    s.speed_filt_mps = c.v;
    s.speed_init = true;
  }
  const double tau = p.decel_filter_time_s;
  lowPass(s.speed_filt_mps, c.v, tau, dt);
  c.accel = (c.v - s.speed_filt_mps) / tau;
  o.accel_mps2 = c.accel;
  // The pump lead (step 13) makes up the swashplate's 0.08 s lag: on rates filtered over 0.2 s it
  // went on stroking for the launch's acceleration 0.15 s after a take-up's end, and held the front's
  // torque at 5 kNm with its target at 0. Its own, faster filter, for the ground's and the engine's.
  const double tl = p.pump_lead_filter_time_s;
  if (s.we_filt <= 0) s.we_filt = c.we;
  if (!s.lead_init) s.speed_lead_mps = c.v;
  s.lead_init = true;
  lowPass(s.we_filt, c.we, tl, dt);
  lowPass(s.speed_lead_mps, c.v, tl, dt);
  c.we_dot = (c.we - s.we_filt) / tl;
  c.accel_lead = (c.v - s.speed_lead_mps) / tl;
  // Deceleration in overrun (thesis simulation 3: no pump displacement while the machine slows);
  // a machine slowed by a load keeps a high engine torque and stays driven. Debounced, and not
  // counted while the drive engages, so the engagement's own transient cannot trip it; nor while
  // a shift has the gear open: the engine is then unloaded (low torque) and a machine under
  // draft slows, which is not overrun (a loaded F1 -> F2 upshift released the AWD for 1.65 s).
  c.gear_open = c.signals_ok && c.sel != 0 && c.cur != c.sel;
  const bool decel_now = c.accel < -p.decel_on_mps2 && c.torque_pct < p.decel_max_engine_torque_pct &&
                         !p.hydrostatic_retarding;
  s.decel_s = decel_now && !engaging(s.state) && !c.gear_open ? s.decel_s + dt : 0;
  if (s.decel_s >= p.decel_debounce_s)
    s.decel = true;
  else if (c.accel > -p.decel_off_mps2)
    s.decel = false;
  if (c.kmh > p.max_speed_kmh)
    s.overspeed = true;
  else if (c.kmh < p.max_speed_kmh - p.speed_hysteresis_kmh)
    s.overspeed = false;
}

// ---- 4. What the operator asks, and what stops it (Fig 4.27) --------------------------------
void reasons(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c) {
  const bool work = in.mode == Mode::WorkTravel;
  const bool creep = in.mode == Mode::Creep;
  // The service brake stops the front drive in motion (Fig 4.27: the front must not push against
  // the braking); at a standstill it does not, so in a hill start the front takes up its torque
  // against the held brakes, as the rear does, before the operator lets go.
  const bool braking = c.brake && c.kmh > p.brake_standstill_kmh;
  std::uint32_t r = 0;
  if (!work && !creep) {
    r |= kReasonMode;
  } else if (!c.signals_ok) {
    r |= kReasonSignalFault;
  } else if (work) {
    if (!in.awd_button) r |= kReasonButton;
    c.want_dir = sign(c.sel != 0 ? c.sel : c.cur);
    c.shifting = c.sel != 0 && c.cur != c.sel;  // the host reports current gear 0 while the gear is open
    s.shift_s = c.shifting ? s.shift_s + c.dt : 0;
    if (c.park)
      r |= kReasonPark;
    else if (c.sel == 0 || (c.shifting && s.shift_s > p.shift_timeout_s))
      r |= kReasonNeutral;
    if (braking) r |= kReasonBrake;
    if (s.decel) r |= kReasonDecel;
    if (s.overspeed) r |= kReasonOverspeed;
    if (c.we_rpm < p.min_engine_speed_rpm) r |= kReasonEngineStopped;
  } else {  // creep: front-only drive, transmission in neutral, direction from the lever
    if (!c.eec2.accelerator_pedal_pct.valid()) r |= kReasonSignalFault;
    c.want_dir = sign(in.direction);
    if (c.park) r |= kReasonPark;
    if (c.sel != 0 || c.cur != 0) r |= kReasonGearInCreep;
    if (c.want_dir == 0) r |= kReasonNoDirection;
    if (braking) r |= kReasonBrake;
    if (c.we_rpm < p.min_engine_speed_rpm) r |= kReasonEngineStopped;
  }
  c.reasons = r;
}

// ---- 5. Direction: swash sign and F/R valves. A change of a latched direction releases the
//         drive, waits direction_change_time_s with the pump at zero (skipped when the pump was
//         not stroked), and needs the swashplate at zero and the machine not moving against the
//         new direction faster than reversal_speed_kmh: the front wheels' dual-channel sensors
//         give the machine's speed with its sign, so a machine that already rolls the new way
//         (a shuttle at speed passes zero while the drive lets go) takes the new direction at
//         once, and one still rolling the old way is not driven against its rotation. ------------
void direction(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& c) {
  const bool swash_zero = std::fabs(in.swash_position) <= p.swash_zero_band &&
                          (p.pump_loops < 2 || std::fabs(in.swash2_position) <= p.swash_zero_band);
  if (c.want_dir != 0 && c.want_dir != s.direction) {
    if (s.direction == 0) {
      s.direction = c.want_dir;  // first engagement after power-on
    } else {
      if (!s.dir_changing) {
        s.dir_changing = true;
        s.dir_change_s = stroked(s.state) ? 0 : p.direction_change_time_s;
      } else if (!stroked(s.state)) {
        s.dir_change_s += c.dt;  // the wait counts once the drive has let go
      }
      // The machine's speed along the new direction (front wheels, mean, signed); without the
      // wheel sensors the unsigned CCVS1 speed, taken as still along the old direction.
      const double v_new = in.front_wheel_sensors ? c.want_dir * frontWheelsSpeed(p, in) : -c.v;
      if (s.dir_change_s >= p.direction_change_time_s && swash_zero && v_new > -p.reversal_speed_kmh * kMpsPerKmh) {
        s.direction = c.want_dir;
        s.dir_changing = false;
        s.held_torque_Nm = 0;  // nothing of the old direction's torque survives the change
      } else {
        c.reasons |= kReasonDirectionChange;
      }
    }
  } else if (c.want_dir == s.direction) {
    s.dir_changing = false;  // back to the latched direction: change cancelled
  }
}

// ---- 6. Turn geometry: the wheel speeds the machine's kinematics give (turn_geometry.h);
//      7. the synchronous motor speed --------------------------------------------------------
void kinematics(const EcuParams& p, const EcuState& s, const EcuInput& in, Cycle& c, EcuOutput& o) {
  // The signed sensors are read along the latched drive direction (+ = turning the way the drive
  // pushes), before the first latch along the one asked.
  c.frame = s.direction != 0 ? s.direction : (c.want_dir != 0 ? c.want_dir : 1);
  const double wheel_to_motor = kRadpsPerRpm * p.hub_ratio * c.frame;
  c.tr = turnRatios(p.geometry, in.articulation_deg * kRadPerDeg, in.wheel_steer_deg * kRadPerDeg);
  c.wheel_sensors = in.front_wheel_sensors;
  c.w_wheel[0] = in.front_wheel_speed_left_rpm * wheel_to_motor;
  c.w_wheel[1] = in.front_wheel_speed_right_rpm * wheel_to_motor;
  o.turn_front_ratio = c.tr.front_centre;
  // Motor speed per unit of turn ratio that the rear wheels' speed gives (rolling-radius
  // calibration included); x the front centre's ratio: the synchronous speed of both motors.
  c.w_scale = (1.0 + p.front_lead) * c.v / p.wheel_radius_m * p.hub_ratio;
  c.w_ref_centre = c.w_scale * c.tr.front_centre;
}

// ---- 8. State (README.md: state diagram) ----------------------------------------------------
// The drive is wanted when nothing stops it; it leads to Creep in creep mode, else Active.
void nextState(EcuState& s, const EcuInput& in, Cycle& c) {
  const std::uint32_t r = c.reasons;
  const bool fault = (r & kReasonSignalFault) != 0;
  const bool want = !fault && r == 0;
  const bool want_creep = in.mode == Mode::Creep;
  AwdState st = s.state;
  c.rest = fault ? AwdState::Fault : (r & (kReasonMode | kReasonButton)) ? AwdState::Off : AwdState::Standby;
  auto enter = [&](AwdState n) {
    if (n != st) s.phase_s = 0;
    st = n;
  };
  s.phase_s += c.dt;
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
    if (!clutched(st)) enter(c.rest);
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
  c.st = st;
}

// ---- 9. Motor command: per-gear table (thesis 4.1.4), and the model of the displacement -----
void motorDisplacement(const EcuParams& p, EcuState& s, Cycle& c) {
  const double dt = c.dt;
  if (c.st == AwdState::Sync || c.st == AwdState::Release) {
    // Sync: the motors stay where they are (at minimum from rest), so the pump reaches the
    // synchronous flow in one short stroke; they go to the gear's displacement once the clutches
    // hold, the torque loop following (it uses the controller's model of the displacement).
    // Release: the torque goes to zero at the present displacement.
  } else {
    double target = 0;  // at rest: minimum
    if (clutched(c.st) && s.creep_drive) {
      target = p.creep_motor_cmd;
    } else if (clutched(c.st)) {
      target = motorTable(p, c.sel);
      // Cap: the motors' flow at the present speed must fit the pump (after a downshift the
      // machine still runs at the old gear's speed); V_M <= margin eta_p eta_M Vp_max w_e / w_M*
      // per pump.
      if (c.w_ref_centre > 0) {
        const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
        const double motors_per_pump = p.pump_loops >= 2 ? 1.0 : 2.0;
        const double Vm_fit = p.motor_flow_margin * p.pump_volumetric_efficiency * p.motor_volumetric_efficiency *
                              Vp_max * c.we / c.w_ref_centre / motors_per_pump / kM3PerRadPerCc;
        const double m_fit = (Vm_fit - p.motor_min_displacement_cc) / (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
        if (m_fit < target) target = m_fit;
      }
      target = clamp(target, 0, 1);
    }
    s.motor_cmd = rampToward(s.motor_cmd, target, p.motor_ramp_per_s * dt);  // ramp at shifts
  }
  // The motors' displacement follows the command at the actuator's rate: the laws use the
  // controller's model of that (a rate limiter), so the flows stay right while it moves.
  const double Vm_cmd_cc = p.motor_min_displacement_cc + s.motor_cmd * (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
  if (s.motor_disp_cc <= 0) s.motor_disp_cc = p.motor_min_displacement_cc;
  const double Vm_old_cc = s.motor_disp_cc;
  s.motor_disp_cc = rampToward(s.motor_disp_cc, Vm_cmd_cc, p.motor_displacement_rate_cc_per_s * dt);
  c.Vm_rate = (s.motor_disp_cc - Vm_old_cc) * kM3PerRadPerCc / dt;
  c.Vm_each = s.motor_disp_cc * kM3PerRadPerCc;
}

// ---- 14. Leaving Sync / Engage / Ramp / Release -----------------------------------------------
void leaveTransientStates(const EcuParams& p, EcuState& s, Cycle& c) {
  if (c.st == AwdState::Sync) {
    // Synchronous when every loop's motors turn at the expected speed within the band (the
    // filtered speed, and the instantaneous one within three bands), held for sync_hold_s.
    bool in_band = true;
    for (int k = 0; k < c.nloops; ++k) {
      const Loop& l = c.L[k];
      const double band = std::fmax(p.sync_band_rpm * kRadpsPerRpm, p.sync_band_ratio * l.w_ref);
      const double aim = l.w_ref * (1.0 + p.sync_lead);
      in_band = in_band && std::fabs(l.w_sync - aim) <= band && std::fabs(l.w_meas - aim) <= 3 * band &&
                l.w_meas >= l.w_ref;  // never slower than the wheels when the clutches bite
    }
    if (!in_band) s.phase_s = 0;
    if (s.phase_s >= p.sync_hold_s) {
      c.st = AwdState::Engage;
      s.phase_s = 0;
    }
  } else if (c.st == AwdState::Engage) {
    if (s.phase_s >= p.clutch_fill_time_s) {
      c.st = s.creep_drive ? AwdState::Creep : AwdState::Ramp;
      s.phase_s = 0;
    }
  } else if (c.st == AwdState::Ramp) {
    if (s.ramp >= 1.0) c.st = AwdState::Active;
  } else if (c.st == AwdState::Release) {
    // Two steps: the torque to zero with the clutches closed; then the clutches open while the
    // pump stays at the freewheel flow (torque target 0) until they have let go, so the wheels
    // never drive the motors against a destroking pump.
    if (!s.release_open &&
        ((s.ramp <= 0 && std::fabs(c.T_est_total) <= p.release_torque_Nm) || s.phase_s >= p.release_timeout_s)) {
      s.release_open = true;
      s.phase_s = 0;
    } else if (s.release_open && s.phase_s >= p.clutch_release_time_s) {
      c.st = c.rest;  // pump exactly zero from this cycle's command on
      s.phase_s = 0;
      s.release_open = false;
    }
  }
}

// ---- 15. Skid: the front left/right speed difference beyond the one the divider's position and
//          the turn give -> divider position 2, with hysteresis --------------------------------
// What the two front motors' speeds should differ by: with the divider open (position 1, a
// differential), the turn's own difference (turn_geometry.h) at the wheels' measured mean speed,
// plus the part a changing articulation adds (the front frame yaws about the pin: at low speed a
// turn-in alone made a 0.15 "skid"). Locked (position 2, equal flow), anything between none and
// the turn's: the valve pulls the speeds together, but its division error grows with the branch
// pressures' difference (measured 0.10 apart at 25 deg and 250 bar, against the geometry's 0.19),
// so a lock holds while the difference stays within that interval (plus skid_off_ratio) and opens
// after skid_release_time_s. Against the geometry alone (0.19 at 25 deg) a held lock could never
// fall below skid_off_ratio: in a turn it never opened. A skid must hold for skid_on_time_s
// (the trapped pressure spinning up the outer wheel at an unlock relocked it 8-12 ms later), and
// no lock is taken while the clutches close, or for skid_blank_time_s after they have closed or
// the lock has opened: the motors then snap onto the wheels' speeds and the wheels settle back
// to the geometry, a transient of the drive's own making, not a wheel losing its grip.
void skid(const EcuParams& p, EcuState& s, const EcuInput& in, const Cycle& c, EcuOutput& o) {
  const double dt = c.dt;
  const double gam = in.articulation_deg * kRadPerDeg, del = in.wheel_steer_deg * kRadPerDeg;
  if (!s.art_init) {
    s.art_filt_rad = gam;
    s.art_init = true;
  }
  const double tau = p.articulation_rate_filter_time_s;
  lowPass(s.art_filt_rad, gam, tau, dt);
  const double gam_rate = (gam - s.art_filt_rad) / tau;
  const double mean = 0.5 * (c.nL + c.nR);
  const double floor = p.skid_min_speed_rpm * kRadpsPerRpm;
  // The sensors give magnitudes: reversing, the turn-in's velocity difference changes sign.
  const double travel = s.direction < 0 ? -1.0 : 1.0;
  const double expected = c.tr.front_difference * mean +
                          travel * turnInDifference_mps(p.geometry, gam, del, gam_rate) * p.hub_ratio / p.wheel_radius_m;
  const double dn = c.nL - c.nR;
  const double lo = std::fmin(0.0, expected), hi = std::fmax(0.0, expected);
  const double departure = s.skid_lock ? (dn < lo ? lo - dn : (dn > hi ? dn - hi : 0.0)) : std::fabs(dn - expected);
  const double skid_ratio = departure / (mean > floor ? mean : floor);
  o.skid_ratio = skid_ratio;
  const bool driving = clutched(c.st);
  o.skid = driving && skid_ratio > p.skid_on_ratio;
  if (!driving || c.st == AwdState::Engage) {
    s.skid_lock = false;
    s.skid_clear_s = 0;
    s.skid_on_s = 0;
    s.skid_blank_s = p.skid_blank_time_s;
  } else if (s.skid_lock) {
    s.skid_clear_s = skid_ratio < p.skid_off_ratio ? s.skid_clear_s + dt : 0;
    if (s.skid_clear_s >= p.skid_release_time_s) {
      s.skid_lock = false;
      s.skid_clear_s = 0;
      s.skid_on_s = 0;
      s.skid_blank_s = p.skid_blank_time_s;
    }
  } else {
    s.skid_blank_s = std::fmax(0.0, s.skid_blank_s - dt);
    s.skid_on_s = o.skid && s.skid_blank_s <= 0 ? s.skid_on_s + dt : 0;
    if (s.skid_on_s >= p.skid_on_time_s) {
      s.skid_lock = true;
      s.skid_on_s = 0;
      s.skid_clear_s = 0;
    }
  }
}

// ---- 16. Commands ------------------------------------------------------------------------------
void commands(const EcuParams& p, const EcuState& s, const Cycle& c, EcuOutput& o) {
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  AwdCommand& cmd = o.cmd;
  const bool pump_on = stroked(c.st);
  const bool driving = clutched(c.st);
  cmd.active = driving;
  cmd.pump_cmd = pump_on ? s.direction * (c.u[0] / Vp_max) : 0.0;
  cmd.pump_cmd_2 = c.nloops == 2 ? (pump_on ? s.direction * (c.u[1] / Vp_max) : 0.0) : cmd.pump_cmd;
  cmd.motor_cmd_left = cmd.motor_cmd_right = s.motor_cmd;
  cmd.clutch_valve = driving && !s.release_open;  // closed only after the motors are in sync
  cmd.fr_valve = pump_on ? s.direction : 0;
  cmd.divider_position = s.skid_lock ? 2 : 1;
  cmd.front_torque_desired_Nm = c.st == AwdState::Creep ? 0.0 : c.T_des;
}

}  // namespace cycle
}  // namespace gs::ecu
