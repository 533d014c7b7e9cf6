// The inner torque loop (README.md "Inner torque loop"; thesis 4.1.3-4.1.4, eq. 4.15-4.26): the
// torque targets by state with the slip limiter, and the pump displacement per loop (steps 12 and
// 13 of ecuStep), with the laws they use.
#include <cmath>

#include "hydrostatic/ecu/ecu_cycle.h"

namespace gs::ecu::cycle {

namespace {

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
  double u_fb = u_err + u_per_Nm_s * l.T_rate + u_vm;
  // Landing (issue 25, defect 6): with no hydrostatic braking asked for, the torque is never
  // brought down faster than T / torque_landing_time_s, so it settles onto zero instead of
  // overshooting through it (a take-up's end dropped the target 15 kNm in 0.15 s and the front
  // swung to -5 kNm, braking against a rear still driving: 13 kW circulated).
  if (!p.hydrostatic_retarding && l.T_target >= 0)
    u_fb = std::fmax(u_fb, u_per_Nm_s * -l.T_ahead / p.torque_landing_time_s + u_vm - *integ);
  const double u_pi = u_ff + u_fb + *integ;
  const bool saturated = (u_pi >= Vp_max && u_fb > 0) || (u_pi <= 0 && u_fb < 0);
  if (!freeze && !saturated) {
    const double lim = p.torque_integral_limit * Vp_max;
    *integ = clamp(*integ + dt * p.torque_integral_gain_per_s * u_err, -lim, lim);
  }
  *ff = u_ff;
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
  *ff = u_ff;
  return clamp(u_ff + *integ, 0, Vp_max);
}

// Slip limiter factor on a loop's torque (README.md "Slip limiter"): 1 while the measured motor
// speed is within slip_band of the expected one, falling linearly to 0 over slip_cut_width.
double slipFactor(const EcuParams& p, const Loop& l, double* rel) {
  const double floor = p.skid_speed_floor_rpm * kRadpsPerRpm;
  *rel = (l.w_meas - l.w_ref) / (l.w_ref > floor ? l.w_ref : floor);
  return clamp(1.0 - (*rel - p.slip_band) / p.slip_cut_width, 0, 1);
}

// Pressure cut-off factor of one loop (issue 25): 1 below max_pressure_bar - the band, 0 at
// max_pressure_bar, below the relief setting (thesis eq. 3.22: 420 bar), on the pressure
// predicted pressure_cutoff_rate_time_s ahead by its filtered rate (rising only: the
// swashplate lags 0.08 s, and on the present pressure a stall overshot through the relief to
// 445 bar). Updates the loop's rate filter: called once per loop and cycle.
double cutoffFactor(const EcuParams& p, EcuState& s, const Loop& l, int k, double dt) {
  const double tau = p.pressure_cutoff_rate_time_s, dp = l.dp_pump;
  if (!s.dp_init) s.dp_filt_Pa[k] = dp;
  lowPass(s.dp_filt_Pa[k], dp, tau, dt);
  const double dp_pred = dp + (tau > 0 ? std::fmax(0.0, dp - s.dp_filt_Pa[k]) : 0.0);
  const double band = p.pressure_cutoff_band_bar * kPaPerBar;
  return clamp(1.0 - (dp_pred - (p.max_pressure_bar * kPaPerBar - band)) / band, 0, 1);
}

// Creep (thesis 1.2): front-only drive, front speed proportional to the throttle. The speed
// reference is ramped (creep_accel_mps2) and held within a slip band of the ground speed: in
// creep the transmission is in neutral and the rear wheels roll free, so their CCVS1 speed is
// the ground's. The band is creep_slip_max of it, never narrower than creep_slip_floor_kmh (from
// rest the front must be allowed to turn a little faster than the ground to break away); a
// pedal step then neither spins the front (+0.62 on main) nor skids it (-0.88). Pump: the flow
// the motors draw at the reference plus the leakage at the measured dp (eq. 2.11, as the torque
// law's feedforward), a proportional trim on the measured speed, and the pressure cut-off
// (cutoffFactor: the pump fully destroked at max_pressure_bar, below the relief).
void creepPump(const EcuParams& p, EcuState& s, Cycle& cy, const double* cut, EcuOutput& o) {
  const double we = cy.we, dt = cy.dt;
  const int nloops = cy.nloops;
  const TurnRatios& tr = cy.tr;
  const Loop* L = cy.L;
  double* u = cy.u;
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double motor_per_mps = p.hub_ratio / p.wheel_radius_m;  // motor rad/s per m/s at the wheel
  const double wM_max = p.creep_max_speed_kmh * kMpsPerKmh * motor_per_mps;
  const double wM_pedal = clamp(cy.eec2.accelerator_pedal_pct.v / 100.0, 0, 1) * wM_max;
  // Ramp, then the slip band around the ground speed (the rear wheels' when CCVS1 has it).
  double wM_ref = rampToward(s.creep_ref_radps, wM_pedal, p.creep_accel_mps2 * motor_per_mps * dt);
  if (cy.has_wheel_speed) {
    const double w_ground = cy.w_scale;  // v / r x N_F (rolling-radius calibration included)
    const double band = std::fmax(p.creep_slip_max * w_ground, p.creep_slip_floor_kmh * kMpsPerKmh * motor_per_mps);
    wM_ref = clamp(wM_ref, std::fmax(0.0, w_ground - band), w_ground + band);
  }
  s.creep_ref_radps = wM_ref;
  o.motor_speed_ref_rpm = wM_ref * kRpmPerRadps;
  for (int k = 0; k < nloops; ++k) {
    const double wk = nloops == 1 ? wM_ref * tr.front_centre : wM_ref * (k == 0 ? tr.front_left : tr.front_right);
    const double u_ff = loopFlow(p, L[k], wk, 2 / nloops) / we;
    const double u_fb = p.creep_speed_gain * (wk - L[k].w_meas) / wM_max * Vp_max;
    u[k] = clamp((u_ff + u_fb) * cut[k], 0, Vp_max);
    if (k == 0) {
      o.pump_ff = u_ff / Vp_max;
      o.pump_fb = u_fb / Vp_max;
    }
  }
}

}  // namespace

// ---- 12. Torque targets by state, slip limiter -------------------------------------------------
void torqueTargets(const EcuParams& p, EcuState& s, Cycle& cy, EcuOutput& o) {
  const double dt = cy.dt, T_alloc = cy.T_alloc;
  const int nloops = cy.nloops;
  const AwdState st = cy.st;
  Loop* L = cy.L;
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
  // Power regulation (thesis 2.1, eq. 2.7: the share of the engine's power the AWD may take):
  // the front's torque gives way as the engine nears its lug speed, so the pump's load never
  // drags it below (under the load car at 1 km/h it lugged to 549 rpm, the anti-stall slipped the
  // transmission clutch and the machine pulled 62 kN where RWD pulls 87). Lug speed: the
  // peak-torque speed, or at part pedal the set speed (eq. 3.1) less lug_droop_rpm less the band
  // (the governor's droop under load stays clear of the band). Cut at once, restored over
  // slip_recovery_time_s, as the slip limiter.
  {
    const bool pedal_ok = cy.eec2.accelerator_pedal_pct.valid();
    const double n_set = p.engine_idle_speed_rpm + p.engine_speed_per_pedal_pct_rpm * (pedal_ok ? cy.eec2.accelerator_pedal_pct.v : 100.0);
    const double n_lug = std::fmin(p.lug_speed_rpm, n_set - p.lug_droop_rpm - p.lug_band_rpm);
    const double cut_now = clutched(st) ? 1.0 - clamp((cy.we_rpm - n_lug) / p.lug_band_rpm, 0, 1) : 0.0;
    if (cut_now > s.lug_cut)
      s.lug_cut = cut_now;
    else
      lowPass(s.lug_cut, cut_now, p.slip_recovery_time_s, dt);
  }
  const double lug_factor = 1.0 - s.lug_cut;
  double slip_min_factor = 1;
  for (int k = 0; k < nloops; ++k) {
    double rel = 0;
    // Cut at once, restore over slip_recovery_time_s: restored as fast as it cuts, the band and
    // the fast torque loop made a limit cycle (0 <-> 18 kNm in 0.2 s, a full-throttle F1 start).
    const double cut_now = clutched(st) ? 1.0 - slipFactor(p, L[k], &rel) : 0.0;
    if (cut_now > s.slip_cut[k])
      s.slip_cut[k] = cut_now;
    else
      lowPass(s.slip_cut[k], cut_now, p.slip_recovery_time_s, dt);
    const double f = 1.0 - s.slip_cut[k];
    if (k == 0 || rel > o.slip_relative) o.slip_relative = rel;
    slip_min_factor = std::fmin(slip_min_factor, f);
    const double T_loop = T_alloc / nloops * f * lug_factor;
    L[k].T_target = st == AwdState::Release ? s.ramp * s.release_from_Nm / nloops : ramp_target * T_loop;
    // The target's rate (backward-Euler filtered derivative, like the acceleration's): the EEC1
    // torque comes in 1 % steps, the filter spreads each over torque_rate_filter_time_s.
    // A filter time of 0 turns the rate feedforward off (the pure eq. 4.24 law).
    const double tf = p.torque_rate_filter_time_s;
    if (!clutched(st) || tf <= 0) s.target_filt_Nm[k] = L[k].T_target;
    lowPass(s.target_filt_Nm[k], L[k].T_target, tf, dt);
    L[k].T_rate = tf > 0 ? (L[k].T_target - s.target_filt_Nm[k]) / tf : 0.0;
  }
  o.slip_factor = slip_min_factor * lug_factor;
}

// ---- 13. Pump displacement per loop -----------------------------------------------------------
void pumpCommands(const EcuParams& p, EcuState& s, Cycle& cy, EcuOutput& o) {
  const double dt = cy.dt, we = cy.we, we_dot = cy.we_dot, accel = cy.accel_lead, c = cy.c;
  const double w_scale = cy.w_scale, Vm_rate = cy.Vm_rate;
  const int nloops = cy.nloops;
  const bool shifting = cy.shifting;
  const AwdState st = cy.st;
  Loop* L = cy.L;
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  double* u = cy.u;
  double& T_des = cy.T_des;
  // Hydrostatic hold at rest (issue 25: hill starts): braked at a standstill with the drive
  // engaged, the pump never gives less than the flow the motors draw at zero speed (the leakage
  // at the measured dp, eq. 2.11), so the closed loop holds the front wheels where they are as a
  // parked AWD machine's does: a wheel the slope turns back pumps into the high side and meets
  // the pressure it makes. The torque law's integral is frozen meanwhile.
  const bool hold = clutched(st) && st != AwdState::Creep && st != AwdState::Release && cy.brake &&
                    cy.kmh <= p.brake_standstill_kmh;
  double cut[2] = {1, 1};  // pressure cut-off per loop (cutoffFactor), while the pump strokes
  for (int k = 0; k < nloops; ++k)
    if (stroked(st)) cut[k] = cutoffFactor(p, s, L[k], k, dt);
  s.dp_init = stroked(st);
  for (int k = 0; k < nloops; ++k) {
    double ff = 0, fb = 0;  // ff: the law's flow feedforward [m^3/rad]; fb: fraction of full stroke
    if (st == AwdState::Sync) {
      // Aim a little above synchronism: whatever slip is left when the clutches bite then drives
      // the wheels instead of braking them.
      Loop ls = L[k];
      ls.w_ref *= 1.0 + p.sync_lead;
      u[k] = syncLaw(p, ls, 2 / nloops, we, dt, &s.pump_int[k], &ff);
    } else if (clutched(st) && st != AwdState::Creep) {
      u[k] = torqueLaw(p, L[k], 2 / nloops, c, we, shifting || hold, dt, &s.pump_int[k], &ff, &fb);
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
        const double surplus = std::fabs(L[k].swash) * Vp_max - ff;  // ff: the torque law's u_ff
        damp = -h * p.torque_error_gain_per_s * surplus;
      }
      u[k] = clamp(u[k] + p.pump_time_constant_s * (q_dot / we - u[k] * we_dot / we + damp), 0, Vp_max);
      // Under torque control the cut-off takes away only the surplus over the flow the motors
      // draw at their measured speed (which holds the pressure): cutting it all would starve
      // motors in motion, which then brake their wheels. A launch with the motors still at
      // minimum displacement overshot the 400 bar cap to 442 bar through the relief.
      if (st != AwdState::Creep) {
        const double u_keep = clamp(loopFlow(p, L[k], L[k].w_meas, 2 / nloops) / we, 0, Vp_max);
        if (u[k] > u_keep) u[k] = u_keep + (u[k] - u_keep) * cut[k];
      }
      if (hold) u[k] = std::fmax(u[k], clamp(loopFlow(p, L[k], 0.0, 2 / nloops) / we, 0, Vp_max));
    }
    if (k == 0) {
      o.pump_ff = ff / Vp_max;
      o.pump_fb = fb;
      o.pump_int = s.pump_int[0] / Vp_max;
    }
  }
  if (st == AwdState::Creep)
    creepPump(p, s, cy, cut, o);
  else
    s.creep_ref_radps = 0;  // the next creep starts from the ground speed
  if (!stroked(st)) s.pump_int[0] = s.pump_int[1] = 0;
  s.last_target_Nm = T_des;
}

}  // namespace gs::ecu::cycle
