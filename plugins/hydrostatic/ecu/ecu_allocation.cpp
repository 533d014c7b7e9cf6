// The allocation (README.md "Allocation"): each loop's pressures, speeds and torque estimate, and
// the front's torque from the rear's torque on the ground (steps 10 and 11 of ecuStep).
#include <algorithm>
#include <cmath>

#include "hydrostatic/ecu/ecu_cycle.h"

namespace gs::ecu::cycle {

// ---- 10. The loops, their torques from the measured pressures ---------------------------------
// T = N_F eta_f V_M dp (eq. 4.3, 4.13). With one pump the sensor sits upstream of the divider
// valve: the motors see the pump's dp less the valve's loss at the pump flow (eq. 4.12, the
// flow from the swashplate and the engine speed, eq. 2.12).
void measureLoops(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& cy, EcuOutput& o) {
  const double dt = cy.dt, we = cy.we, Vm_each = cy.Vm_each, Vm_rate = cy.Vm_rate;
  const double w_scale = cy.w_scale, w_ref_centre = cy.w_ref_centre;
  const TurnRatios& tr = cy.tr;
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double eta_p = p.pump_volumetric_efficiency;
  const int nloops = cy.nloops = p.pump_loops >= 2 ? 2 : 1;
  const double c = cy.c = p.hub_ratio * p.front_torque_efficiency;
  // Signed sensors, read along the drive direction: a motor turning against it is negative.
  const double nL = cy.nL = cy.frame * in.motor_speed_left_rpm * kRadpsPerRpm;
  const double nR = cy.nR = cy.frame * in.motor_speed_right_rpm * kRadpsPerRpm;
  // Sync closes the clutches onto the front wheels: its reference is their own speed (hub
  // sensors, signed along the drive direction), not the rear's. With the clutches open the
  // front wheels roll with the ground, so a spinning rear (ice) or a machine rolling back against
  // the drive is seen as it is: a reference at or below zero keeps the pump at zero and the
  // clutches open (Sync closes only with the motors at the aim and at or above the wheels).
  const bool sync_on_wheels = cy.st == AwdState::Sync && cy.wheel_sensors;
  Loop* L = cy.L;
  const double hi[2] = {in.pump_pressure_high_bar, in.pump2_pressure_high_bar};
  const double lo[2] = {in.pump_pressure_low_bar, in.pump2_pressure_low_bar};
  const double sw[2] = {in.swash_position, in.swash2_position};
  double& T_est_total = cy.T_est_total;
  for (int k = 0; k < nloops; ++k) {
    Loop& l = L[k];
    l.VM = nloops == 1 ? 2.0 * Vm_each : Vm_each;  // eq. 4.9
    l.w_meas = nloops == 1 ? 0.5 * (nL + nR) : (k == 0 ? nL : nR);
    l.w_ref = nloops == 1 ? w_ref_centre : w_scale * (k == 0 ? tr.front_left : tr.front_right);
    if (sync_on_wheels) {
      l.w_ref = nloops == 1 ? 0.5 * (cy.w_wheel[0] + cy.w_wheel[1]) : cy.w_wheel[k];
      // At rest (within the sync band, a sensor count or two) or, in creep, rolling back slowly
      // (a start from rest on a grade, where the front is the only drive): aim at rest, i.e. the
      // motors' own speed once they are stopped or dragged back, so the clutches close with the
      // motors stopped and the stopped pump holds the wheels hydrostatically; the motors never
      // turn against them. In work mode the rear drives: a machine already rolling back is left
      // to it (held by the dragged motors at minimum displacement against a stopped pump, a 30 %
      // grade cavitated the low side: the charge pump at idle cannot make up the leakage at
      // 370 bar), and Sync closes once it rolls the drive's way.
      // Braked (a hill start, a machine parked on the grade with its drive engaged: the tandem
      // brakes hold most of it) the front engages onto the slow creep back as in creep mode, so
      // it holds its share hydrostatically from the start.
      const bool braked_hold = cy.brake && cy.kmh <= p.brake_standstill_kmh;
      const double back_limit = s.creep_drive || braked_hold ? p.sync_rollback_limit_rpm : p.sync_band_rpm;
      if (l.w_ref < p.sync_band_rpm * kRadpsPerRpm && l.w_ref > -back_limit * kRadpsPerRpm)
        l.w_ref = std::fmin(0.0, l.w_meas);
    }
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
    const double w_floor = p.skid_speed_floor_rpm * kRadpsPerRpm;
    const double turning = std::fabs(l.w_meas) > w_floor ? (l.w_meas > 0 ? 1.0 : -1.0) : l.w_meas / w_floor;
    l.T_est = c * l.VM * dp_motor_bar * kPaPerBar - turning * p.front_friction_torque_Nm / nloops;
    // Where the torque is heading (the landing, ecu_torque_loop.cpp): its filtered rate.
    if (!s.est_init) s.est_filt_Nm[k] = l.T_est;
    l.T_ahead = l.T_est + p.torque_landing_lead_s * rateOf(s.est_filt_Nm[k], l.T_est, p.torque_rate_filter_time_s, dt);
    T_est_total += l.T_est;
  }
  s.est_init = true;
  o.front_torque_estimate_Nm = T_est_total;
  o.motor_speed_ref_rpm = w_ref_centre * kRpmPerRadps;
}

namespace {
// The front's torque answers its target with the swashplate's lag and the torque loop's 1/k
// (0.08 + 0.067 s): where the rear's torque falls (a take-up's end as the engine reaches its
// governed speed, the driveline's swing at light load) a front following the present value
// still pushed 4-9 kNm a moment later against a rear that was already braking: power
// circulated. So a falling rear torque is taken rear_torque_lead_s ahead along its filtered
// rate (a rising one as it is: a late rise only costs traction, not power).
double leadFalling(const EcuParams& p, EcuState& s, double T_rear, double dt) {
  if (!s.rear_init) s.rear_filt_Nm = T_rear;
  s.rear_init = true;
  const double rate = rateOf(s.rear_filt_Nm, T_rear, p.rear_torque_rate_filter_time_s, dt);
  return T_rear + p.rear_torque_lead_s * std::fmin(0.0, rate);
}

// The take-up's end (issue 25, defect 6): while the transmission clutch slips it passes its
// capacity; once it locks, the engine must accelerate with the machine, and its inertia (J g^2 /
// r^2 at the wheels: 16-40 t in F2-F1, more than the machine) takes most of the torque: the
// rear's torque collapses within ~0.1 s, faster than the front can follow. The lock is seen
// coming: the slip (engine speed less the wheels' x the gear) closes at its rate. When it will
// close within rear_torque_lead_s, the rear's torque is taken toward what it will be locked:
// T_e G m / (m + m_e) + F_res r m_e / (m + m_e), with m_e = J g^2 / (eta r^2) the engine's
// equivalent mass (a rigid engine-machine system sharing the engine's net torque).
double takeUpEnd(const EcuParams& p, EcuState& s, const Cycle& cy, double T_rear, double net, double g, double incl_rad) {
  if (!cy.has_wheel_speed || g <= 0) {
    s.slip_init = false;
    return T_rear;
  }
  const double slip = cy.we - cy.v / p.wheel_radius_m * g;  // engine side [rad/s]
  if (!s.slip_init) s.slip_filt_radps = slip;
  s.slip_init = true;
  const double rate = rateOf(s.slip_filt_radps, slip, p.rear_torque_rate_filter_time_s, cy.dt);
  const double band = p.takeup_slip_band_rpm * kRadpsPerRpm;
  // How far into the last rear_torque_lead_s before the lock (0..1), held while the slip keeps
  // closing (its rate's counts flicker), dropped once it locks or opens again.
  const double ttl = rate < 0 ? slip / -rate : INFINITY;
  if (slip <= band || rate > 0)
    s.takeup_w = 0;
  else
    s.takeup_w = std::fmax(s.takeup_w, 1.0 - std::fmin(1.0, ttl / p.rear_torque_lead_s));
  if (s.takeup_w <= 0) return T_rear;
  const double r = p.wheel_radius_m, m = p.machine_mass_kg;
  const double m_e = p.engine_inertia_kgm2 * g * g / (p.driveline_efficiency * r * r);
  const double F_res = m * kG * (std::sin(incl_rad) + p.rolling_resistance * std::cos(incl_rad));
  const double T_locked = (net * g * p.driveline_efficiency * m + F_res * r * m_e) / (m + m_e);
  return std::fmin(T_rear, T_rear + s.takeup_w * (T_locked - T_rear));
}
}  // namespace

// ---- 11. Allocation: desired front torque from the rear's torque on the ground ----------------
// Net engine torque = indicated (EEC1) - friction (EEC3) - the pump's own load (its stroke and
// pressures: V_p dp / eta_hm, plus its charge pump and drag), through the engaged gear and the driveline: the rear wheels'
// torque. The front gets T_r s / (1 - s): with s the front's share of the normal load, the
// front and rear adhesion utilisation (traction / normal force) are equal.
// The pump's load T_p = T_0 + a T_f: drag and the divider valve's loss do not scale with this
// cycle's front torque; the motors' pressure does (dp = T_f / (c V_M) per loop, T_p = |u| dp /
// eta_hm). Solved with the allocation below as one fixed point, not fed back from the last
// cycle: that loop (gain ~0.5 in F1) rang with the engine governor at ~2 Hz.

void allocate(const EcuParams& p, EcuState& s, const EcuInput& in, Cycle& cy, EcuOutput& o) {
  const double dt = cy.dt, c = cy.c, accel = cy.accel, net_Nm = cy.net_Nm, T_est_total = cy.T_est_total;
  const double Vm_each = cy.Vm_each, w_ref_centre = cy.w_ref_centre;
  const int nloops = cy.nloops, cur = cy.cur;
  const bool shifting = cy.shifting;
  const Loop* L = cy.L;
  const double Vp_max = p.pump_max_displacement_cc * kM3PerRadPerCc;
  const double eta_M = p.motor_volumetric_efficiency;
  double T0 = 0, a_load = 0;
  for (int k = 0; k < nloops; ++k) {
    const double x = std::fabs(L[k].swash) * Vp_max;
    T0 += p.pump_drag_torque_Nm + x * L[k].dp_valve / p.pump_hydromechanical_efficiency;
    a_load += x / (p.pump_hydromechanical_efficiency * c * L[k].VM) / nloops;
  }
  const double share_now = s.share > 0 ? s.share : p.front_torque_share;
  const double kf = share_now / (1.0 - share_now);
  const double g = rearRatio(p, cur);
  double& T_rear = cy.T_rear;
  // The engine's inertia takes J dw_e/dt of its torque before the clutch (thesis eq. 3.2): in the
  // driveline's ~2 Hz swing and at a take-up's end the rear's torque swings through zero while
  // the net torque the frames report does not, and a front following the frames pushed against
  // a rear that was braking.
  const double we_raw = s.we_prev > 0 ? (cy.we - s.we_prev) / dt : 0.0;
  lowPass(s.we_accel, we_raw, p.engine_accel_filter_time_s, dt);
  s.we_prev = cy.we;
  const double inertia_Nm = p.engine_inertia_kgm2 * s.we_accel;
  if (!shifting && g > 0) {
    const double G = g * p.driveline_efficiency;
    const double net = net_Nm - inertia_Nm;
    T_rear = (net - T0) * G / (1.0 + kf * G * a_load);
    if (T_rear < 0 && !p.hydrostatic_retarding) T_rear = (net - T0) * G;  // no front torque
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
  // The traction, the draft and the acceleration act along the drive direction d (+1 / -1): in
  // reverse the draft and the inertia push the machine forward, so they load the front, and the
  // grade resists the drive by d sin(a) (reversing down a nose-up slope it helps). The static
  // grade term is the same either way. (Forward-only, a reverse launch estimated 0.26 for a
  // real 0.39-0.41.)
  {
    const double a = in.inclination_deg * kRadPerDeg;
    const double d = cy.frame;
    const double W = p.machine_mass_kg * kG;
    const double F_total = (T_rear + T_est_total) / p.wheel_radius_m;
    const double draft = std::max(0.0, F_total - W * (d * std::sin(a) + p.rolling_resistance * std::cos(a)) -
                                            p.machine_mass_kg * accel);
    const double s_raw = p.front_torque_share - p.cg_height_m / p.wheelbase_m * std::tan(a) -
                         d * (p.draft_height_m * draft + p.cg_height_m * p.machine_mass_kg * accel) /
                             (p.wheelbase_m * W * std::cos(a));
    const double s_now = clamp(s_raw, p.share_min, p.share_max);
    s.share = s.share > 0 ? s.share + dt / (p.share_filter_time_s + dt) * (s_now - s.share) : s_now;
  }
  o.front_load_share = s.share;
  double& T_alloc = cy.T_alloc;
  const double T_ahead = std::fmin(leadFalling(p, s, T_rear, dt),
                                   takeUpEnd(p, s, cy, T_rear, net_Nm - T0, g, in.inclination_deg * kRadPerDeg));
  T_alloc = T_ahead * s.share / (1.0 - s.share);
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
}

}  // namespace gs::ecu::cycle
