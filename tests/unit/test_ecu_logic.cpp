// ECU state machine and control-law tests (thesis 4.1.4, 4.2 / Fig 4.27, simulation 3, sec. 1.2;
// plugins/hydrostatic/ecu/README.md for the allocation and the engagement states). Expected values
// are recomputed here from the documented formulas in the thesis' own units (cc, bar, rpm, L/min)
// and the calibration numbers, not read back from the controller's internals.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/input_error.h"
#include "ecu_test_util.h"

namespace gs::ecu {
namespace {

using test::defaultParams;
using test::kPi;
using test::Machine;
using test::run;
using test::runUntil;
using test::syncRpm;

constexpr double kDt = 0.002;
constexpr double kG = 9.81;
// The J1939 wheel speed has 1/256 km/h per count and the ECU's formulas are exact otherwise, so
// values derived from a speed agree to the quantisation: half a count, 1/512 km/h, relative.
double speedRel(double kmh) { return 0.5 / 256 / kmh + 1e-9; }
// Pure round-off (same formula in other units / order).
constexpr double kRoundRel = 1e-9;
// The engagement and release phases are counted by summing dt: a comparison with a duration can
// fall one cycle either side of it.
constexpr double kPhaseTol = 1.01 * kDt;

// Time the whole engagement takes from a wanted drive: one cycle to enter Sync, then the sync
// hold (motors already in band), the clutch fill and the torque ramp.
double engagementTime(const EcuParams& p) {
  return kDt + p.sync_hold_s + p.clutch_fill_time_s + p.torque_ramp_time_s;
}
// Time a release takes: the torque ramp down, then the clutches letting go with the pump stroked.
double releaseTime(const EcuParams& p) { return p.release_ramp_time_s + p.clutch_release_time_s; }

// Rear total ratio of a gear (eq. 3.4) and its motor table entry (thesis 4.1.4).
double rearRatio(const EcuParams& p, int g) {
  return g > 0 ? p.rear_ratio_forward[g - 1] : p.rear_ratio_reverse[-g - 1];
}
double tableEntry(const EcuParams& p, int g) {
  return g > 0 ? p.motor_cmd_forward[g - 1] : p.motor_cmd_reverse[-g - 1];
}

// Displacement of each motor [cc] once the motor command has settled: the gear's table entry,
// capped so that both motors' flow at the reference speed n* fits motor_flow_margin of the
// pump's (README step 1): 2 V_m n* <= margin eta_p eta_M V_p n_e.
double motorCc(const EcuParams& p, int g, double engine_rpm, double kmh) {
  const double span = p.motor_max_displacement_cc - p.motor_min_displacement_cc;
  double m = tableEntry(p, g);
  const double n_ref = (1 + p.front_lead) * syncRpm(p, kmh);
  if (n_ref > 0) {
    const double fit = p.motor_flow_margin * p.pump_volumetric_efficiency * p.motor_volumetric_efficiency *
                       p.pump_max_displacement_cc * engine_rpm / (2 * n_ref);
    m = std::fmin(m, (fit - p.motor_min_displacement_cc) / span);
  }
  m = std::fmax(0.0, std::fmin(1.0, m));
  return p.motor_min_displacement_cc + m * span;
}

// Wheel torque of both motors at a pressure difference [Nm, cc, bar]: T = N_F eta_f V dp / (20 pi)
// (eq. 2.27, 4.3, 4.13; V = 2 V_m, eq. 4.9).
double torqueAt(const EcuParams& p, double VM_cc, double dp_bar) {
  return p.hub_ratio * p.front_torque_efficiency * VM_cc * dp_bar / (20 * kPi);
}

// Torque cap: maximum pressure, and maximum hydraulic power P = dp Q / 600 (kW, bar, L/min) with
// Q = V_M n* / (1000 eta_M) the motors' flow at the reference speed.
double torqueCap(const EcuParams& p, double VM_cc, double n_ref_rpm) {
  const double Q_lpm = VM_cc * n_ref_rpm / 1000 / p.motor_volumetric_efficiency;
  const double dp = std::fmin(p.max_pressure_bar, 600 * p.max_hydraulic_power_kW / Q_lpm);
  return torqueAt(p, VM_cc, dp);
}

// Divider valve loss [bar] at the pump's flow Q = |x| V_p n_e eta_p [L/min] (eq. 4.12, 2.12).
double valveLoss(const EcuParams& p, double swash, double engine_rpm) {
  const double Q = std::fabs(swash) * p.pump_max_displacement_cc * engine_rpm * p.pump_volumetric_efficiency / 1000;
  return Q > 0 ? p.divider_loss_a_bar + p.divider_loss_b_bar_per_lpm * Q + p.divider_loss_c_bar_per_lpm2 * Q * Q : 0;
}

// Pump load on the engine [Nm] at a pump dp: the stroke's ideal torque V_p dp / (2 pi) / eta_hm
// plus the drag at zero stroke (cc, bar -> Nm: x 0.1).
double pumpLoad(const EcuParams& p, double swash, double dp_bar) {
  return std::fabs(swash) * p.pump_max_displacement_cc * dp_bar * 0.1 / (2 * kPi) /
             p.pump_hydromechanical_efficiency +
         p.pump_drag_torque_Nm;
}
// The same at the front torque T_f (both motors, displacement VM_cc together, one pump): the pump
// delivers the motors' dp, T_f / (N_F eta_f V_M) (eq. 4.3), plus the divider valve's loss.
double pumpLoadAt(const EcuParams& p, const Machine& m, double VM_cc, double T_front) {
  return pumpLoad(p, m.swash, T_front * 20 * kPi / (p.hub_ratio * p.front_torque_efficiency * VM_cc) +
                                  valveLoss(p, m.swash, m.engine_rpm));
}

// Rear wheel torque T_r = (T_ind - T_friction - T_pump) g eta_d (README "Allocation"), with the
// pump's load taken at the front torque the allocation asks, T* = k T_r, k = s / (1 - s): one
// fixed point. The load is T_0 + a T* (pumpLoadAt: T_0 = drag + |x| V_p dp_valve / eta_hm, a =
// |x| V_p / (eta_hm N_F eta_f V_M), the 2 pi of cc/rev cancelling), so T_r = (T_ind - T_fric -
// T_0) G / (1 + k G a), G = g eta_d. A negative T_r asks no front torque (unless retarding): then
// T_r = (T_ind - T_fric - T_0) G. VM_cc and s matter only with the pump stroked (swash 0: a = 0).
double rearTorque(const EcuParams& p, const Machine& m, int g, double VM_cc = 0, double share = 0) {
  const double Te = m.torque_pct / 100 * p.engine_reference_torque_Nm;
  const double Tf = m.friction_pct / 100 * p.engine_reference_torque_Nm;
  const double G = rearRatio(p, g) * p.driveline_efficiency;
  const double T0 = pumpLoad(p, m.swash, valveLoss(p, m.swash, m.engine_rpm));
  const double a = m.swash == 0 ? 0
                                : std::fabs(m.swash) * p.pump_max_displacement_cc /
                                      (p.pump_hydromechanical_efficiency * p.hub_ratio * p.front_torque_efficiency * VM_cc);
  const double T_r = (Te - Tf - T0) * G / (1 + share / (1 - share) * G * a);
  return T_r < 0 && !p.hydrostatic_retarding ? (Te - Tf - T0) * G : T_r;
}

// Front load share estimate s (README "Allocation"): static share, less the transfer by the grade
// (h/L tan a), by the draft at its height and by the acceleration at the CG height, clamped.
// draft = traction of all wheels (T_r + T_front) / r less grade, rolling and inertia forces.
double shareEstimate(const EcuParams& p, double T_rear, double T_front, double incl_deg, double accel) {
  const double a = incl_deg * kPi / 180, W = p.machine_mass_kg * kG;
  const double draft = std::fmax(0.0, (T_rear + T_front) / p.wheel_radius_m -
                                          W * (std::sin(a) + p.rolling_resistance * std::cos(a)) -
                                          p.machine_mass_kg * accel);
  const double s = p.front_torque_share - p.cg_height_m / p.wheelbase_m * std::tan(a) -
                   (p.draft_height_m * draft + p.cg_height_m * p.machine_mass_kg * accel) /
                       (p.wheelbase_m * W * std::cos(a));
  return std::fmax(p.share_min, std::fmin(p.share_max, s));
}

// Drives the machine from power-on to Active (fails the test if it does not get there).
EcuOutput engage(const EcuParams& p, EcuState& s, const Machine& m) {
  EcuOutput o;
  EXPECT_GT(runUntil(p, s, m, AwdState::Active, 2 * engagementTime(p), &o), 0) << "no engagement";
  return run(p, s, m, 1.2);  // motor command settled (0 -> 1 at motor_ramp_per_s = 1 /s)
}

TEST(EcuLogic, ParametersLoadFromTheModelsFolder) {
  // The whole models/params folder loads together (ecu.* names unique), and the controller's
  // copy of the plant agrees with the circuit's and driveline's where ecu.xml says "=".
  ParamSet ps;
  ps.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  const EcuParams p = loadEcuParams(ps);
  const struct { const char* ecu; const char* plant; } same[] = {
      {"ecu.pump_max_displacement_cc", "pump.max_displacement_cc"},
      {"ecu.pump_volumetric_efficiency", "pump.volumetric_efficiency"},
      {"ecu.pump_hydromechanical_efficiency", "pump.hydromechanical_efficiency"},
      {"ecu.pump_time_constant_s", "pump.displacement_time_constant_s"},
      {"ecu.motor_max_displacement_cc", "motor.max_displacement_cc"},
      {"ecu.motor_min_displacement_cc", "motor.min_displacement_cc"},
      {"ecu.motor_volumetric_efficiency", "motor.volumetric_efficiency"},
      {"ecu.motor_displacement_rate_cc_per_s", "motor.displacement_rate_cc_per_s"},
      {"ecu.hub_ratio", "hub.ratio"},
      {"ecu.bulk_modulus_Pa", "fluid.bulk_modulus_Pa"},
      {"ecu.line_volume_m3", "line.volume_m3"},
      {"ecu.driveline_efficiency", "driveline.efficiency"},
      {"ecu.rear_ratio_forward", "transmission.ratio_forward"},
      {"ecu.rear_ratio_reverse", "transmission.ratio_reverse"},
      {"ecu.machine_mass_kg", "vehicle.mass_kg"},
      {"ecu.wheel_radius_m", "tyre.rolling_radius_m"},
  };
  for (const auto& s : same) {
    if (ps.has(s.plant)) {
      EXPECT_EQ(ps.vec(s.ecu), ps.vec(s.plant)) << s.ecu;
    }
  }
  // Leakage laws (eq. 2.11, linear in dp): (1 - eta_v) of the flow at the nominal point, per bar
  // of the nominal pressure; the motor's flow is V n / eta_v, so its leak is (1/eta_v - 1) V n.
  // 1 % tolerance: ecu.xml rounds the coefficients to 3 digits (0.2 %).
  if (ps.has("pump.nominal_speed_rpm") && ps.has("motor.nominal_speed_rpm")) {
    const double kp = (1 - ps.get("pump.volumetric_efficiency")) * ps.get("pump.max_displacement_cc") *
                      ps.get("pump.nominal_speed_rpm") / 1000 / ps.get("pump.nominal_pressure_bar");
    const double km = (1 / ps.get("motor.volumetric_efficiency") - 1) * ps.get("motor.max_displacement_cc") *
                      ps.get("motor.nominal_speed_rpm") / 1000 / ps.get("motor.nominal_pressure_bar");
    EXPECT_NEAR(p.pump_leakage_lpm_per_bar, kp, 0.01 * kp);
    EXPECT_NEAR(p.motor_leakage_lpm_per_bar, km, 0.01 * km);
  }
  EXPECT_EQ(p.rear_ratio_forward[2], 47.6);
  EXPECT_EQ(p.motor_cmd_reverse[1], p.motor_cmd_forward[2]);  // R2 = F3
  // The geometry's wheelbase is the one the load share uses.
  EXPECT_NEAR(p.geometry.articulation_to_rear_axle_m + p.geometry.articulation_to_front_axle_m, p.wheelbase_m,
              1e-12);

  ParamSet bad = ps;
  bad.set("ecu.skid_off_ratio", "0.5", "test", 1);  // above the on-threshold: no hysteresis
  EXPECT_THROW(loadEcuParams(bad), InputError);
  ParamSet bad2 = ps;
  bad2.set("ecu.front_torque_share", "0.5", "test", 1);  // outside share_min..share_max
  EXPECT_THROW(loadEcuParams(bad2), InputError);
  // A cross-parameter error names the line the user wrote, whichever of the two it set (issue
  // 26), not the models file's declaration of the other.
  ParamSet bad3 = ps;
  bad3.set("ecu.share_max", "0.05", "user.xml", 7);  // below share_min (0.10), inside its own range
  try {
    loadEcuParams(bad3);
    ADD_FAILURE() << "share_max below share_min accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("user.xml:7: parameter ecu.share_min must be below ecu.share_max (got 0.1 and 0.05)", 0), 0u)
        << e.what();
  }
}

TEST(EcuLogic, ModesAndButton) {
  const EcuParams& p = defaultParams();
  for (Mode m : {Mode::Park, Mode::Travel}) {
    EcuState s{};
    Machine mc;
    mc.mode = m;
    const EcuOutput o = run(p, s, mc, 0.5);
    EXPECT_EQ(o.state, AwdState::Off);
    EXPECT_TRUE(o.reasons & kReasonMode);
    EXPECT_FALSE(o.cmd.active);
    EXPECT_EQ(o.cmd.pump_cmd, 0.0);
    EXPECT_FALSE(o.cmd.clutch_valve);
    EXPECT_EQ(o.cmd.fr_valve, 0);
  }
  EcuState s{};
  Machine mc;
  mc.awd_button = false;
  EcuOutput o = run(p, s, mc, 0.5);
  EXPECT_EQ(o.state, AwdState::Off);
  EXPECT_EQ(o.reasons, kReasonButton);
  mc.awd_button = true;  // work & travel + button + gear engaged: the engagement starts at once
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Sync);
  EXPECT_EQ(o.reasons, 0u);
  EXPECT_FALSE(o.cmd.active);
  EXPECT_FALSE(o.cmd.clutch_valve);  // clutches open until the motors are in sync
  EXPECT_EQ(o.cmd.fr_valve, 1);
  EXPECT_GT(o.cmd.pump_cmd, 0.0);
  ASSERT_GT(runUntil(p, s, mc, AwdState::Active, 2 * engagementTime(p), &o), 0);
  EXPECT_TRUE(o.cmd.active);
  EXPECT_TRUE(o.cmd.clutch_valve);
  EXPECT_EQ(o.cmd.fr_valve, 1);
  EXPECT_GT(o.cmd.pump_cmd, 0.0);
  EXPECT_EQ(o.cmd.divider_position, 1);
  mc.mode = Mode::Travel;  // travel mode switches it off, through a release
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Release);
  EXPECT_TRUE(o.reasons & kReasonMode);
  EXPECT_GT(runUntil(p, s, mc, AwdState::Off, releaseTime(p) + 0.1, &o), 0);
  EXPECT_FALSE(o.cmd.clutch_valve);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
}

// Engagement (README state diagram): Off -> Sync (clutches open, pump at the synchronous flow of
// the motors at minimum displacement) -> Engage after sync_hold_s in band (clutches close, torque
// target 0) -> Ramp after clutch_fill_time_s (target 0 -> T* linearly over torque_ramp_time_s)
// -> Active.
TEST(EcuLogic, EngagementSequenceAndTiming) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.torque_pct = 20;  // below the pressure cap at the minimum displacement (the ramp stays linear)
  const EcuInput in = test::inputs(mc);
  std::vector<EcuOutput> out;
  for (int i = 0; i < static_cast<int>(1.0 / kDt); ++i) out.push_back(ecuStep(p, s, in, kDt));
  auto first = [&](AwdState st) {
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].state == st) return static_cast<int>(i);
    return -1;
  };
  const int iS = first(AwdState::Sync), iE = first(AwdState::Engage), iR = first(AwdState::Ramp),
            iA = first(AwdState::Active);
  ASSERT_EQ(iS, 0);
  ASSERT_GT(iE, iS);
  ASSERT_GT(iR, iE);
  ASSERT_GT(iA, iR);
  // Nothing else in between, and Active holds from then on.
  for (int i = 0; i < static_cast<int>(out.size()); ++i) {
    const AwdState want = i < iE ? AwdState::Sync : i < iR ? AwdState::Engage : i < iA ? AwdState::Ramp : AwdState::Active;
    ASSERT_EQ(out[i].state, want) << i;
  }
  EXPECT_NEAR((iE - iS) * kDt, p.sync_hold_s, kPhaseTol);
  EXPECT_NEAR((iR - iE) * kDt, p.clutch_fill_time_s, kPhaseTol);
  EXPECT_NEAR((iA - iR) * kDt, p.torque_ramp_time_s, kPhaseTol);

  // Sync: clutches open, motors held at minimum, pump at the flow the unloaded motors draw at the
  // speed Sync aims at, sync_lead above the synchronous one: x V_p n_e = 2 V_min n* (1 + sync_lead)
  // (no pressure, so no leakage; the motors turn at the aim, so the speed trim stays 0). 5 km/h is
  // a whole number of CCVS1 counts (1280), so only round-off separates the two.
  const double n_aim = (1 + p.sync_lead) * syncRpm(p, mc.speed_kmh);
  const double x_sync = 2 * p.motor_min_displacement_cc * n_aim / (p.pump_max_displacement_cc * mc.engine_rpm);
  for (int i = iS; i < iE; ++i) {
    EXPECT_FALSE(out[i].cmd.clutch_valve) << i;
    EXPECT_FALSE(out[i].cmd.active) << i;
    EXPECT_EQ(out[i].cmd.motor_cmd_left, 0.0) << i;
    EXPECT_EQ(out[i].cmd.front_torque_desired_Nm, 0.0) << i;
    EXPECT_NEAR(out[i].cmd.pump_cmd, x_sync, 1e-6 * x_sync) << i;
  }
  // Engage: clutches closed, no torque target; the motors start for the gear's displacement at
  // motor_ramp_per_s from the first cycle in Engage.
  for (int i = iE; i < iR; ++i) {
    EXPECT_TRUE(out[i].cmd.clutch_valve) << i;
    EXPECT_TRUE(out[i].cmd.active) << i;
    EXPECT_EQ(out[i].cmd.front_torque_desired_Nm, 0.0) << i;
    EXPECT_GT(out[i].cmd.pump_cmd, 0.0) << i;
  }
  // Ramp: linear from 0 to the desired torque, n dt / t_ramp of it n cycles after the output that
  // first reports Ramp (a state change shows in the output of the cycle that made it, whose
  // target was still the old state's).
  const double T_final = out.back().cmd.front_torque_desired_Nm;
  ASSERT_GT(T_final, 1000.0);
  for (int i = iR; i < iA; ++i) {
    EXPECT_TRUE(out[i].cmd.clutch_valve);
    const double frac = std::fmin(1.0, (i - iR) * kDt / p.torque_ramp_time_s);
    EXPECT_NEAR(out[i].cmd.front_torque_desired_Nm, frac * T_final, 1e-6 * T_final) << i;
  }
  EXPECT_NEAR(out[iA].cmd.front_torque_desired_Nm, T_final, 1e-6 * T_final);
}

// Sync waits for the motors (README state table): the aim is n* (1 + sync_lead), the band
// max(15 rpm, 2 % of n*). Slower than the wheels it never closes the clutches, even inside the
// band of the aim (a clutch biting there would brake the wheels); out of band (10 % slow) neither.
// Once the motors reach the aim, the filtered speed enters the band after tau ln(err0 / band) of
// the first-order filter (sync_filter_time_s), then sync_hold_s later the clutches close.
TEST(EcuLogic, SyncWaitsForTheFilteredMotorSpeedInBand) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  const double n_star = syncRpm(p, mc.speed_kmh), n_aim = (1 + p.sync_lead) * n_star;
  const double band = std::fmax(p.sync_band_rpm, p.sync_band_ratio * n_star);
  mc.nL_rpm = mc.nR_rpm = 0.995 * n_star;  // 0.5 % slow: within the band of the aim, below n*
  ASSERT_LE(n_aim - mc.nL_rpm, band);
  EcuOutput o = run(p, s, mc, 1.0);
  EXPECT_EQ(o.state, AwdState::Sync);
  EXPECT_FALSE(o.cmd.clutch_valve);
  mc.nL_rpm = mc.nR_rpm = 0.9 * n_star;  // 1 s = 10 filter time constants: the filter settles here
  o = run(p, s, mc, 1.0);
  EXPECT_EQ(o.state, AwdState::Sync);
  EXPECT_FALSE(o.cmd.clutch_valve);
  mc.nL_rpm = mc.nR_rpm = n_aim;
  // Discrete filter y += dt / (tau + dt) (u - y): the error falls by tau / (tau + dt) per cycle.
  const double n_in = std::ceil(std::log((n_aim - 0.9 * n_star) / band) / std::log(1 + kDt / p.sync_filter_time_s));
  const double t = runUntil(p, s, mc, AwdState::Engage, 1.0, &o);
  // Tolerance: the band crossing and the hold each count whole cycles (2 dt), plus the quantisation
  // of the CCVS1 speed in the reference (far below one cycle).
  EXPECT_NEAR(t, n_in * kDt + p.sync_hold_s, 2 * kDt + kPhaseTol);
  EXPECT_TRUE(o.cmd.clutch_valve);
  // As far above the aim as the 0.5 %-slow motors were below it: faster than the wheels, so it
  // closes after the hold (the filter starts at the measured speed: in band at once).
  EcuState s2{};
  mc.nL_rpm = mc.nR_rpm = n_aim + (n_aim - 0.995 * n_star);
  EXPECT_NEAR(runUntil(p, s2, mc, AwdState::Engage, 1.0), kDt + p.sync_hold_s, kPhaseTol);
}

// In a turn the synchronous flow is that of the front axle centre's speed from the geometry:
// n* x R_f / R_r (articulated steering, front wheels straight: R_r = (a_f + a_r cos g) / sin g,
// R_f = (a_r + a_f cos g) / sin g), aimed sync_lead above it as straight ahead.
TEST(EcuLogic, SyncFlowFollowsTheTurnGeometry) {
  const EcuParams& p = defaultParams();
  const double g = 30 * kPi / 180, ar = p.geometry.articulation_to_rear_axle_m, af = p.geometry.articulation_to_front_axle_m;
  const double ratio = (ar + af * std::cos(g)) / (af + ar * std::cos(g));
  EcuState s{};
  Machine mc;
  mc.articulation_deg = 30;
  const EcuOutput o = run(p, s, mc, kDt);
  ASSERT_EQ(o.state, AwdState::Sync);
  const double x = 2 * p.motor_min_displacement_cc * (1 + p.sync_lead) * syncRpm(p, mc.speed_kmh) * ratio /
                   (p.pump_max_displacement_cc * mc.engine_rpm);
  EXPECT_NEAR(o.cmd.pump_cmd, x, 1e-6 * x);
  EXPECT_NEAR(o.turn_front_ratio, ratio, 1e-12);
}

TEST(EcuLogic, NeutralParkBrakeEngineStopReleaseTheDrive) {
  const EcuParams& p = defaultParams();
  struct Case {
    const char* what;
    void (*apply)(Machine&);
    std::uint32_t reason;
  } cases[] = {
      {"neutral", [](Machine& m) { m.selected_gear = m.current_gear = 0; }, kReasonNeutral},
      {"park", [](Machine& m) { m.park = true; }, kReasonPark},
      {"brake", [](Machine& m) { m.brake = true; }, kReasonBrake},
      // A stalling engine passes below the minimum running speed before it stops.
      {"engine stopping", [](Machine& m) { m.engine_rpm = 400; }, kReasonEngineStopped},
  };
  for (const Case& c : cases) {
    EcuState s{};
    Machine mc;
    engage(p, s, mc);
    ASSERT_EQ(run(p, s, mc, kDt).state, AwdState::Active) << c.what;
    c.apply(mc);
    EcuOutput o = run(p, s, mc, kDt);
    EXPECT_EQ(o.state, AwdState::Release) << c.what;
    EXPECT_TRUE(o.reasons & c.reason) << c.what;
    EXPECT_TRUE(o.cmd.clutch_valve) << c.what;  // the torque goes to zero first
    const double t = runUntil(p, s, mc, AwdState::Standby, 2 * releaseTime(p), &o);
    EXPECT_NEAR(t, releaseTime(p), 2 * kPhaseTol) << c.what;
    EXPECT_TRUE(o.reasons & c.reason) << c.what;
    EXPECT_EQ(o.cmd.pump_cmd, 0.0) << c.what;
    EXPECT_FALSE(o.cmd.clutch_valve) << c.what;
    EXPECT_FALSE(o.cmd.active) << c.what;
    EXPECT_EQ(o.cmd.fr_valve, 0) << c.what;
    EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0) << c.what;
  }
}

// The service brake stops the front drive in motion only: at a standstill (at or below
// brake_standstill_kmh, a hill start with the brakes held) the drive engages and stays engaged;
// above it the brake releases it (the case above, at 5 km/h).
TEST(EcuLogic, BrakeAtAStandstillLetsTheDriveEngage) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.speed_kmh = 0;
  mc.brake = true;
  const EcuOutput o = engage(p, s, mc);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_FALSE(o.reasons & kReasonBrake);
  EXPECT_TRUE(o.cmd.clutch_valve);
  mc.speed_kmh = p.brake_standstill_kmh + 0.1;  // the machine moves with the brake on
  const EcuOutput m = run(p, s, mc, kDt);
  EXPECT_EQ(m.state, AwdState::Release);
  EXPECT_TRUE(m.reasons & kReasonBrake);
}

// Release (README): the torque target ramps down over release_ramp_time_s with the clutches
// closed; the clutch valve opens only once the target is 0 (and the estimate below
// release_torque_Nm), the pump staying stroked for clutch_release_time_s; then the pump is 0.
TEST(EcuLogic, ReleaseRampsTheTorqueDownBeforeTheClutchesOpen) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.torque_pct = 20;
  const EcuOutput active = engage(p, s, mc);
  const double T0 = active.cmd.front_torque_desired_Nm;
  ASSERT_GT(T0, 1000.0);
  mc.brake = true;
  const EcuInput in = test::inputs(mc);
  int i_open = -1, i_rest = -1;
  for (int i = 1; i <= static_cast<int>(1.0 / kDt); ++i) {
    const EcuOutput o = ecuStep(p, s, in, kDt);
    if (o.state != AwdState::Release) {
      i_rest = i;
      EXPECT_EQ(o.state, AwdState::Standby);
      EXPECT_EQ(o.cmd.pump_cmd, 0.0);
      EXPECT_EQ(o.cmd.fr_valve, 0);
      break;
    }
    EXPECT_GT(o.cmd.pump_cmd, 0.0) << i;  // never 0 while the clutches may still hold
    EXPECT_EQ(o.cmd.fr_valve, 1) << i;
    const double ramp = std::fmax(0.0, 1 - i * kDt / p.release_ramp_time_s);
    if (o.cmd.clutch_valve) {
      EXPECT_LT(i_open, 0) << "the clutch valve closed again at " << i;
      EXPECT_NEAR(o.cmd.front_torque_desired_Nm, ramp * T0, 1e-9 * T0 + 1e-9) << i;
    } else {
      if (i_open < 0) i_open = i;
      EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0) << i;  // opens only with the target at 0
    }
  }
  ASSERT_GT(i_open, 0);
  ASSERT_GT(i_rest, i_open);
  EXPECT_NEAR(i_open * kDt, p.release_ramp_time_s, kPhaseTol);
  EXPECT_NEAR((i_rest - i_open) * kDt, p.clutch_release_time_s, kPhaseTol);
}

TEST(EcuLogic, ReleaseOpensAfterTheTimeoutWhenThePressureStays) {
  // A stuck pressure (the estimate never falls below release_torque_Nm): the clutch valve opens
  // release_timeout_s after the release began.
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.p_high_bar = 300;
  engage(p, s, mc);
  mc.brake = true;
  const EcuInput in = test::inputs(mc);
  int i_open = -1;
  for (int i = 1; i <= static_cast<int>(1.0 / kDt) && i_open < 0; ++i) {
    const EcuOutput o = ecuStep(p, s, in, kDt);
    ASSERT_EQ(o.state, AwdState::Release) << i;
    ASSERT_GT(std::fabs(o.front_torque_estimate_Nm), p.release_torque_Nm);
    if (!o.cmd.clutch_valve) i_open = i;
  }
  EXPECT_NEAR(i_open * kDt, p.release_timeout_s, kPhaseTol);
  EXPECT_GT(runUntil(p, s, mc, AwdState::Standby, p.clutch_release_time_s + 0.01), 0);
}

TEST(EcuLogic, WantedAgainDuringReleaseRampsBackUp) {
  // The brake tapped for 50 ms: the clutches never opened, so the drive ramps up again from 0
  // (Ramp, not a new synchronisation).
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  engage(p, s, mc);
  mc.brake = true;
  EXPECT_EQ(run(p, s, mc, 0.05).state, AwdState::Release);
  mc.brake = false;
  EcuOutput o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Ramp);
  EXPECT_TRUE(o.cmd.clutch_valve);
  EXPECT_GT(runUntil(p, s, mc, AwdState::Active, p.torque_ramp_time_s + 0.01), 0);
}

TEST(EcuLogic, MissingEngineFrameIsAFaultAtOnce) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  engage(p, s, mc);
  mc.eec1_present = false;
  EcuOutput o = run(p, s, mc, kDt);  // no release: a lost signal stops everything now
  EXPECT_EQ(o.state, AwdState::Fault);
  EXPECT_TRUE(o.reasons & kReasonSignalFault);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  EXPECT_FALSE(o.cmd.clutch_valve);
  EXPECT_FALSE(o.cmd.active);
  mc.eec1_present = true;
  EXPECT_EQ(run(p, s, mc, kDt).state, AwdState::Sync);  // back: a new engagement
  mc.p_high_bar = NAN;  // a pressure sensor gone bad
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Fault);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  mc.p_high_bar = 0;
  ASSERT_GT(runUntil(p, s, mc, AwdState::Active, 2 * engagementTime(p), &o), 0);
  o = run(p, s, mc, 0.5);
  EXPECT_TRUE(std::isfinite(o.cmd.pump_cmd));
  EXPECT_TRUE(std::isfinite(o.cmd.front_torque_desired_Nm));
  EXPECT_GT(o.cmd.front_torque_desired_Nm, 0.0);
}

TEST(EcuLogic, MotorDisplacementHeldInSyncThenRamped) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;  // F3: table entry 0.35
  mc.awd_button = false;
  EXPECT_EQ(run(p, s, mc, 1.0).cmd.motor_cmd_left, 0.0);  // at rest: minimum displacement
  mc.awd_button = true;
  const EcuInput in = test::inputs(mc);
  int iE = -1;
  for (int i = 0; i < static_cast<int>(1.0 / kDt); ++i) {
    const EcuOutput o = ecuStep(p, s, in, kDt);
    EXPECT_EQ(o.cmd.motor_cmd_right, o.cmd.motor_cmd_left);
    if (o.state == AwdState::Sync) {
      EXPECT_EQ(o.cmd.motor_cmd_left, 0.0) << i;  // held: the pump strokes to the minimum's flow
    } else if (iE < 0) {
      ASSERT_EQ(o.state, AwdState::Engage);
      iE = i;
      EXPECT_EQ(o.cmd.motor_cmd_left, 0.0);
    } else {
      // From the cycle after the clutches closed: motor_ramp_per_s towards the table entry.
      const double m = std::fmin(p.motor_cmd_forward[2], (i - iE) * kDt * p.motor_ramp_per_s);
      EXPECT_NEAR(o.cmd.motor_cmd_left, m, 1e-9) << i;
    }
  }
  // Down to F2 (0.70): ramps up at the same rate.
  mc.selected_gear = mc.current_gear = 2;
  EcuOutput o = run(p, s, mc, 0.1);
  EXPECT_NEAR(o.cmd.motor_cmd_left, p.motor_cmd_forward[2] + 0.1 * p.motor_ramp_per_s, 1e-9);
  o = run(p, s, mc, 1.0);
  EXPECT_NEAR(o.cmd.motor_cmd_left, p.motor_cmd_forward[1], 1e-12);

  // A re-engagement after a release starts from wherever the command was: Sync holds it.
  mc.brake = true;
  ASSERT_GT(runUntil(p, s, mc, AwdState::Standby, 1.0, &o), 0);
  o = run(p, s, mc, 0.1);  // standby: ramping down to the minimum
  const double held = o.cmd.motor_cmd_left;
  ASSERT_GT(held, 0.0);
  mc.brake = false;
  o = run(p, s, mc, kDt);
  ASSERT_EQ(o.state, AwdState::Sync);
  EXPECT_EQ(o.cmd.motor_cmd_left, held);
}

// Torque-loop feedforward (README "Control law"; eq. 4.15 with the measured motor speed, the exact
// linearization): u_ff w_e = the flow the motors draw at their MEASURED speed plus the pump's and
// motors' linear leakage, Q = 2 V_m n_M + (k_p + 2 k_m) dp [L/min, cc, rpm, bar], divided by the
// engine speed. With the error gain and the integral at zero this is the whole pump command
// (machine at constant speed, motor displacement settled: the swashplate lead is zero).
TEST(EcuLogic, FeedforwardIsTheMeasuredMotorFlowPlusLeakage) {
  EcuParams p = defaultParams();
  p.torque_error_gain_per_s = 0;
  p.torque_integral_limit = 0;
  for (int g : {1, 2, 3, -1, -2}) {
    for (double rpm : {1000.0, 1600.0, 2200.0}) {
      EcuState s{};
      Machine mc;
      mc.selected_gear = mc.current_gear = g;
      mc.lever = g > 0 ? 1 : -1;
      mc.engine_rpm = rpm;
      mc.speed_kmh = 3;
      engage(p, s, mc);
      // Now the measured speeds depart from the reference (tyre slip, a skid in the making) and the
      // line carries pressure: neither changes the reference, both change the flow.
      const double n_star = syncRpm(p, mc.speed_kmh);
      mc.nL_rpm = 0.9 * n_star;
      mc.nR_rpm = 1.02 * n_star;
      mc.p_high_bar = 170;
      mc.p_low_bar = 20;
      const EcuOutput o = run(p, s, mc, 0.1);
      ASSERT_TRUE(o.cmd.active);
      const double Vm = motorCc(p, g, rpm, mc.speed_kmh);
      const double n_meas = 0.5 * (mc.nL_rpm + mc.nR_rpm);
      const double Q_lpm = 2 * Vm * n_meas / 1000 +
                           (p.pump_leakage_lpm_per_bar + 2 * p.motor_leakage_lpm_per_bar) * (170 - 20);
      const double x = Q_lpm * 1000 / (p.pump_max_displacement_cc * rpm);
      // Tolerance: the CCVS1 quantisation enters only through the motor flow cap (motorCc), where
      // it binds (F1 at 1000 rpm).
      EXPECT_NEAR(o.pump_ff, x, x * (speedRel(mc.speed_kmh) + kRoundRel)) << "gear " << g << " rpm " << rpm;
      EXPECT_NEAR(o.cmd.pump_cmd, std::fmin(x, 1.0) * (g > 0 ? 1 : -1), x * (speedRel(mc.speed_kmh) + kRoundRel))
          << "gear " << g << " rpm " << rpm;
      EXPECT_EQ(o.cmd.fr_valve, g > 0 ? 1 : -1);
    }
  }
}

// Dual pumps (pump_loops 2, dual_pump_pto): one loop per motor, each with its own pressure, speed
// and synchronous speed from the turn geometry (left / right front wheel), and half the target.
TEST(EcuLogic, DualPumpsRunOneLoopPerMotor) {
  EcuParams p = defaultParams();
  p.pump_loops = 2;
  p.divider_loss_a_bar = p.divider_loss_b_bar_per_lpm = p.divider_loss_c_bar_per_lpm2 = 0;  // no divider
  const double n = syncRpm(p, 5.0), Vmin = p.motor_min_displacement_cc;
  {  // Sync in a left turn, wheels straight on the front frame: loop k aims at n (R_f -+ t/2) / R_r
     // x (1 + sync_lead).
    const double g = 20 * kPi / 180, ar = p.geometry.articulation_to_rear_axle_m,
                 af = p.geometry.articulation_to_front_axle_m, t = p.geometry.front_track_m;
    const double Rr = (af + ar * std::cos(g)) / std::sin(g), Rf = (ar + af * std::cos(g)) / std::sin(g);
    EcuState s{};
    Machine mc;
    mc.articulation_deg = 20;
    const EcuOutput o = run(p, s, mc, kDt);
    ASSERT_EQ(o.state, AwdState::Sync);
    const double n_aim = (1 + p.sync_lead) * n;
    const double xL = Vmin * n_aim * (Rf - t / 2) / Rr / (p.pump_max_displacement_cc * mc.engine_rpm);
    const double xR = Vmin * n_aim * (Rf + t / 2) / Rr / (p.pump_max_displacement_cc * mc.engine_rpm);
    EXPECT_NEAR(o.cmd.pump_cmd, xL, 1e-6 * xL);
    EXPECT_NEAR(o.cmd.pump_cmd_2, xR, 1e-6 * xR);
  }
  // Active, straight: each loop's feedforward from its own motor's measured speed and pressure
  // (one motor's displacement, the pump's leakage plus one motor's).
  p.torque_error_gain_per_s = 0;
  p.torque_integral_limit = 0;
  p.torque_rate_filter_time_s = 0;  // the flow feedforward alone: no rate of the target (the right
                                    // loop's 5 % overspeed cuts its target this cycle)
  EcuState s{};
  Machine mc;
  engage(p, s, mc);
  mc.nL_rpm = 0.9 * n;
  mc.nR_rpm = 1.05 * n;
  mc.p_high_bar = 150;
  mc.p2_high_bar = 60;
  const EcuOutput o = run(p, s, mc, 0.1);
  ASSERT_TRUE(o.cmd.active);
  const double Vm = motorCc(p, 3, mc.engine_rpm, mc.speed_kmh);
  const double k = p.pump_leakage_lpm_per_bar + p.motor_leakage_lpm_per_bar;
  const double xL = (Vm * mc.nL_rpm / 1000 + k * 150) * 1000 / (p.pump_max_displacement_cc * mc.engine_rpm);
  const double xR = (Vm * mc.nR_rpm / 1000 + k * 60) * 1000 / (p.pump_max_displacement_cc * mc.engine_rpm);
  EXPECT_NEAR(o.cmd.pump_cmd, xL, 1e-9 * xL);
  EXPECT_NEAR(o.cmd.pump_cmd_2, xR, 1e-9 * xR);
  // Torque estimate: both loops, each c V_m dp less half the friction.
  const double T = torqueAt(p, Vm, 150) + torqueAt(p, Vm, 60) - p.front_friction_torque_Nm;
  EXPECT_NEAR(o.front_torque_estimate_Nm, T, 1e-9 * T);
}

// Torque estimate (eq. 4.3, 4.13): T = N_F eta_f V_M dp_motor less the motors' no-load friction
// while they turn (scaled down below skid_speed_floor_rpm); dp_motor = the pump's dp less the
// divider valve's loss dp_v = a + b Q + c Q^2 at the pump flow Q = |x| V_p n_e eta_p (eq. 4.12),
// signed along the flow: flow in the drive direction loses it, reversed flow gains it.
TEST(EcuLogic, TorqueEstimateFromPressuresValveLossAndFriction) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  engage(p, s, mc);
  const double VM = 2 * motorCc(p, 3, mc.engine_rpm, mc.speed_kmh);
  mc.p_high_bar = 180;
  mc.p_low_bar = 20;
  for (double x : {0.5, -0.3, 0.0}) {
    mc.swash = x;
    const EcuOutput o = run(p, s, mc, kDt);
    const double loss = valveLoss(p, x, mc.engine_rpm);
    const double dp_motor = 160 - (x >= 0 ? loss : -loss);
    const double T = torqueAt(p, VM, dp_motor) - p.front_friction_torque_Nm;
    EXPECT_NEAR(o.front_torque_estimate_Nm, T, 1e-9 * T) << "swash " << x;
  }
  // Motors slower than the floor: the friction fades in linearly with the speed.
  mc.swash = 0;
  mc.nL_rpm = mc.nR_rpm = 0.5 * p.skid_speed_floor_rpm;
  const EcuOutput o = run(p, s, mc, kDt);
  EXPECT_NEAR(o.front_torque_estimate_Nm, torqueAt(p, VM, 160) - 0.5 * p.front_friction_torque_Nm, 1e-6);
}

// Torque-loop feedback (eq. 4.24-4.26, Fig 4.8): u_fb = (V / B) k (T* - T) / (c V_M) / w_e,
// without eta_p; in SI: V [m^3], B [Pa], c V_M [Nm/Pa], w_e [rad/s], u in m^3/rad.
TEST(EcuLogic, FeedbackIsTheCommandedPressureRate) {
  EcuParams p = defaultParams();
  p.torque_integral_limit = 0;
  p.draft_height_m = 0;  // the target holds still (no rate to feed forward; the motors have settled)
  EcuState s{};
  Machine mc;
  mc.torque_pct = 40;
  engage(p, s, mc);
  mc.p_high_bar = 120;
  const EcuOutput o = run(p, s, mc, kDt);
  const double VM_m3 = 2 * motorCc(p, 3, mc.engine_rpm, mc.speed_kmh) * 1e-6 / (2 * kPi);
  const double c = p.hub_ratio * p.front_torque_efficiency;
  const double we = mc.engine_rpm * 2 * kPi / 60;
  const double Vp_m3 = p.pump_max_displacement_cc * 1e-6 / (2 * kPi);
  const double err = o.cmd.front_torque_desired_Nm - o.front_torque_estimate_Nm;
  ASSERT_GT(std::fabs(err), 100.0);
  const double u_fb = p.line_volume_m3 / p.bulk_modulus_Pa * p.torque_error_gain_per_s * err / (c * VM_m3) / we;
  EXPECT_NEAR(o.pump_fb, u_fb / Vp_m3, 1e-9 * std::fabs(u_fb / Vp_m3));
}

// Allocation (README "Allocation"): T* = T_r s / (1 - s), T_r = (T_ind - T_friction(EEC3) -
// T_pump) g eta_d, T_pump = |x| V_p dp / eta_hm + drag with dp the pressure that T* itself needs
// (solved as one fixed point, rearTorque; the measured pressure does not enter); capped by the
// maximum pressure (T = N_F eta_f V_M dp / (20 pi)) and the maximum hydraulic power P = dp Q / 600
// with Q the motors' flow at the reference speed. The draft term is isolated in its own test
// (draft_height_m = 0 here: the share is the static one on level ground at constant speed).
TEST(EcuLogic, DesiredTorqueAndItsCaps) {
  EcuParams p = defaultParams();
  p.draft_height_m = 0;
  const double c = p.hub_ratio * p.front_torque_efficiency;
  for (double pct : {10.0, 30.0, 60.0, 100.0}) {
    for (double kmh : {2.0, 5.0, 11.0}) {
      EcuState s{};
      Machine mc;
      mc.torque_pct = pct;
      mc.friction_pct = 4;
      mc.speed_kmh = kmh;
      mc.swash = 0.25;
      mc.p_high_bar = 140;  // measured, but not the allocation's: its pump load is that of T*
      mc.p_low_bar = 20;
      const EcuOutput o = engage(p, s, mc);
      EXPECT_NEAR(o.front_load_share, p.front_torque_share, 1e-12);
      const double VM_cc = 2 * motorCc(p, 3, mc.engine_rpm, kmh);
      const double T_r = rearTorque(p, mc, 3, VM_cc, p.front_torque_share);
      const double T_raw = T_r * p.front_torque_share / (1 - p.front_torque_share);
      // Tolerance: round-off. V_M enters through a, and the flow cap on it (binding at 11 km/h)
      // through the CCVS1 speed, but 2, 5 and 11 km/h are whole numbers of counts.
      EXPECT_NEAR(o.rear_torque_Nm, T_r, kRoundRel * std::fabs(T_r)) << pct << " % " << kmh << " km/h";
      // The fixed point itself: the net torque is the engine's less the pump's load at T_raw (the
      // torque asked before the caps), and the rear gets that through the gear.
      const double Tnet = (pct - 4) / 100 * p.engine_reference_torque_Nm - pumpLoadAt(p, mc, VM_cc, T_raw);
      EXPECT_NEAR(o.net_engine_torque_Nm, Tnet, kRoundRel * std::fabs(Tnet));
      EXPECT_NEAR(o.rear_torque_Nm, Tnet * rearRatio(p, 3) * p.driveline_efficiency, kRoundRel * std::fabs(T_r));
      const double n_ref = (1 + p.front_lead) * syncRpm(p, kmh);
      const double expected = std::fmin(T_raw, torqueCap(p, VM_cc, n_ref));
      // Tolerance: the speed enters through the CCVS1 counts (the power cap and the flow cap of
      // the displacement), to their quantisation.
      EXPECT_NEAR(o.cmd.front_torque_desired_Nm, expected, 2 * expected * speedRel(kmh))
          << pct << " % " << kmh << " km/h";
      // The hydraulic power at the desired torque never exceeds the cap.
      const double dp_des = o.cmd.front_torque_desired_Nm * 20 * kPi / (c * VM_cc);
      const double Q_lpm = VM_cc * n_ref / 1000 / p.motor_volumetric_efficiency;
      EXPECT_LE(dp_des * Q_lpm / 600, p.max_hydraulic_power_kW * (1 + 3 * speedRel(kmh)));
      EXPECT_LE(dp_des, p.max_pressure_bar * (1 + 3 * speedRel(kmh)));
    }
  }
}

// Load share estimate: grade, draft and acceleration move load to the rear (moments about the
// rear axle); the estimate is clamped to share_min..share_max and low-passed.
TEST(EcuLogic, LoadShareFromGradeDraftAndAcceleration) {
  EcuParams p = defaultParams();
  const double T_fric = -p.front_friction_torque_Nm;  // estimate at zero pressure, motors turning
  for (double incl : {0.0, 10.0, -10.0, 45.0, -45.0}) {
    EcuState s{};
    Machine mc;
    mc.inclination_deg = incl;
    const EcuOutput o = engage(p, s, mc);
    const double expected = shareEstimate(p, rearTorque(p, mc, 3), T_fric, incl, 0);
    EXPECT_NEAR(o.front_load_share, expected, 1e-9) << incl << " deg";
    // The torque asked follows it (to the cap).
    const double T_r = rearTorque(p, mc, 3);
    const double VM = 2 * motorCc(p, 3, mc.engine_rpm, mc.speed_kmh);
    const double T = std::fmin(T_r * expected / (1 - expected), torqueCap(p, VM, syncRpm(p, mc.speed_kmh)));
    EXPECT_NEAR(o.cmd.front_torque_desired_Nm, T, 1e-9 * T_r) << incl;
  }
  {  // the clamps, independently: 45 deg up and down fall outside share_min..share_max
    const double h_L = p.cg_height_m / p.wheelbase_m;
    ASSERT_LT(p.front_torque_share - h_L, p.share_min);
    ASSERT_GT(p.front_torque_share + h_L, p.share_max);
  }
  {  // draft: a drawbar pull at 0.5 m with the front loaded (200 bar)
    p.draft_height_m = 0.5;
    EcuState s{};
    Machine mc;
    mc.p_high_bar = 200;
    engage(p, s, mc);
    // The estimate moved while the motors' displacement ramped: 3 s = 10 filter time constants
    // leave e^-10 of that (1e-6 of the share).
    const EcuOutput o = run(p, s, mc, 3.0);
    const double T_front = torqueAt(p, 2 * motorCc(p, 3, mc.engine_rpm, mc.speed_kmh), 200) - p.front_friction_torque_Nm;
    const double expected = shareEstimate(p, rearTorque(p, mc, 3), T_front, 0, 0);
    EXPECT_LT(expected, p.front_torque_share - 0.01);  // a real transfer
    EXPECT_NEAR(o.front_load_share, expected, 1e-6);
    p.draft_height_m = defaultParams().draft_height_m;
  }
  {  // acceleration 0.5 m/s^2 (draft term off: the acceleration enters it too)
    p.draft_height_m = 0;
    EcuState s{};
    Machine mc;
    mc.speed_kmh = 3;
    EcuOutput o;
    for (int i = 0; i < static_cast<int>(2.5 / kDt); ++i) {
      mc.speed_kmh += 0.5 * kDt * 3.6;
      o = run(p, s, mc, kDt);
    }
    const double expected = p.front_torque_share - p.cg_height_m * 0.5 / (p.wheelbase_m * kG);
    // Tolerance: the acceleration estimate carries the CCVS1 quantisation, one count per
    // decel_filter_time_s (0.0054 m/s^2), times h / (L g).
    const double tol = (1.0 / 256 / 3.6) / p.decel_filter_time_s * p.cg_height_m / (p.wheelbase_m * kG);
    EXPECT_NEAR(o.accel_mps2, 0.5, 1.0 / 256 / 3.6 / p.decel_filter_time_s);
    EXPECT_NEAR(o.front_load_share, expected, tol);
  }
  {  // filter: a step of the grade reaches 1 - 1/e of the step after share_filter_time_s
    p = defaultParams();
    EcuState s{};
    Machine mc;
    const double s0 = engage(p, s, mc).front_load_share;
    mc.inclination_deg = 10;
    const double s1 = shareEstimate(p, rearTorque(p, mc, 3), T_fric, 10, 0);
    const EcuOutput o = run(p, s, mc, p.share_filter_time_s);
    // Discrete filter: 1 - (tau / (tau + dt))^(tau / dt) = 0.6327 vs 1 - 1/e = 0.6321.
    EXPECT_NEAR((o.front_load_share - s0) / (s1 - s0), 1 - std::exp(-1.0), 2e-3);
  }
}

TEST(EcuLogic, NegativeEngineTorqueAsksNoFrontTorqueUnlessRetarding) {
  EcuParams p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.torque_pct = -10;  // overrun at constant speed (no deceleration)
  EcuOutput o = engage(p, s, mc);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0);  // no hydrostatic braking
  // Asked for: the front brakes in proportion, T* = T_r s / (1 - s) < 0; a negative traction has
  // no draft, so the share is the static one.
  p.hydrostatic_retarding = true;
  EcuState s2{};
  o = engage(p, s2, mc);
  const double T_r = rearTorque(p, mc, 3);
  ASSERT_LT(T_r, 0.0);
  EXPECT_NEAR(o.front_load_share, p.front_torque_share, 1e-12);
  EXPECT_NEAR(o.cmd.front_torque_desired_Nm, T_r * p.front_torque_share / (1 - p.front_torque_share), 1e-9 * -T_r);
}

TEST(EcuLogic, DirectionChangeReleasesThenStrokesThePumpToZero) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  EcuOutput o = engage(p, s, mc);
  ASSERT_EQ(o.cmd.fr_valve, 1);
  mc.swash = o.cmd.pump_cmd;  // the swashplate is still stroked forward
  // Shuttle to R1: the transmission opens (current 0), selected -1; the machine still rolls
  // forward (its motors turn forward).
  mc.travel = 1;
  mc.selected_gear = -1;
  mc.current_gear = 0;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Release);
  EXPECT_TRUE(o.reasons & kReasonDirectionChange);
  EXPECT_GT(o.cmd.pump_cmd, 0.0);  // still forward while the torque goes
  EXPECT_EQ(o.cmd.fr_valve, 1);
  EXPECT_EQ(o.direction, 1);
  ASSERT_GT(runUntil(p, s, mc, AwdState::Standby, 2 * releaseTime(p), &o), 0);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  EXPECT_EQ(o.cmd.fr_valve, 0);
  // The dwell passes but the swashplate has not come back: keep waiting.
  o = run(p, s, mc, p.direction_change_time_s + 0.1);
  EXPECT_TRUE(o.reasons & kReasonDirectionChange);
  // Swashplate at zero, but the machine still rolls at 5 km/h (CCVS1 has no sign): wait.
  mc.swash = 0;
  o = run(p, s, mc, kDt);
  EXPECT_TRUE(o.reasons & kReasonDirectionChange);
  EXPECT_EQ(o.direction, 1);
  // Stopped: the new direction is latched and the engagement starts in reverse; nothing of the
  // old direction's torque is held (the gear is still open).
  mc.speed_kmh = 0.5 * p.reversal_speed_kmh;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.direction, -1);
  EXPECT_FALSE(o.reasons & kReasonDirectionChange);
  EXPECT_EQ(o.state, AwdState::Sync);
  EXPECT_EQ(o.cmd.fr_valve, -1);
  EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0);
  mc.current_gear = -1;
  mc.travel = -1;  // reversing now
  ASSERT_GT(runUntil(p, s, mc, AwdState::Active, 2 * engagementTime(p), &o), 0);
  EXPECT_EQ(o.cmd.fr_valve, -1);
  EXPECT_LT(o.cmd.pump_cmd, 0.0);
}

// With the front wheel hub sensors (signed), a shuttle takes the new direction as soon as the
// machine no longer moves against it, whatever its speed: one that already reverses at 2 km/h
// (above reversal_speed_kmh) is not left waiting (issue 25, defect 3), one still rolling the old
// way at 2 km/h waits.
// Sync closes the clutches onto the front wheels: with their hub sensors its reference is their
// own signed speed, not the rear's CCVS1 speed (issue 25, defects 2 and 7). A rear spinning at 5
// km/h over front wheels at rest: the motors at rest are in sync and the engagement completes
// within its hold; front wheels sliding back at 1 km/h in work mode: the pump stays at zero and
// the clutches open (never closed against the rotation); the same slide in creep, within
// sync_rollback_limit_rpm: closed with the motors at rest.
TEST(EcuLogic, SyncAimsAtTheFrontWheelsOwnSignedSpeed) {
  const EcuParams& p = defaultParams();
  auto wheelRpm = [&](double kmh) { return kmh / 3.6 / p.wheel_radius_m * 60 / (2 * kPi); };
  struct Case { Mode mode; int gear; double front_kmh; bool closes; } cases[] = {
      {Mode::WorkTravel, 1, 0.0, true}, {Mode::WorkTravel, 1, -1.0, false}, {Mode::Creep, 0, -1.0, true}};
  for (const Case& c : cases) {
    EcuState s{};
    Machine mc;
    mc.mode = c.mode;
    mc.selected_gear = mc.current_gear = c.gear;
    mc.lever = 1;
    mc.speed_kmh = 5.0;            // the rear wheels' speed, spinning
    mc.nL_rpm = mc.nR_rpm = 0.0;   // the motors at rest
    EcuInput in = inputs(mc);
    in.front_wheel_sensors = true;
    in.front_wheel_speed_left_rpm = in.front_wheel_speed_right_rpm = wheelRpm(c.front_kmh);
    bool closed = false, stroked = false;
    const int n = static_cast<int>((p.sync_hold_s + p.clutch_fill_time_s + 0.2) / kDt);
    for (int i = 0; i < n; ++i) {
      const EcuOutput o = ecuStep(p, s, in, kDt);
      closed = closed || o.cmd.clutch_valve;
      stroked = stroked || (o.state == AwdState::Sync && o.cmd.pump_cmd != 0);
    }
    EXPECT_EQ(closed, c.closes) << "mode " << static_cast<int>(c.mode) << ", front " << c.front_kmh << " km/h";
    if (!c.closes) EXPECT_FALSE(stroked) << "the pump must stay at zero while the wheels roll against the drive";
  }
}

TEST(EcuLogic, DirectionChangeWithWheelSensorsFollowsTheSignedSpeed) {
  const EcuParams& p = defaultParams();
  for (const double wheels_kmh : {-2.0, 2.0}) {
    EcuState s{};
    Machine mc;
    engage(p, s, mc);
    mc.selected_gear = -1;
    mc.current_gear = -1;
    mc.speed_kmh = 2.0;  // CCVS1: unsigned
    mc.travel = wheels_kmh > 0 ? 1 : -1;
    mc.swash = 0;
    EcuInput in = inputs(mc);
    in.front_wheel_sensors = true;
    in.front_wheel_speed_left_rpm = in.front_wheel_speed_right_rpm = wheels_kmh / 3.6 / p.wheel_radius_m * 60 / (2 * kPi);
    EcuOutput o;
    const int n = static_cast<int>((releaseTime(p) + p.release_timeout_s + p.direction_change_time_s + 0.1) / kDt);
    for (int i = 0; i < n; ++i) o = ecuStep(p, s, in, kDt);
    if (wheels_kmh < 0) {
      EXPECT_EQ(o.direction, -1) << "already reversing: the new direction at once";
      EXPECT_FALSE(o.reasons & kReasonDirectionChange);
    } else {
      EXPECT_EQ(o.direction, 1) << "still rolling forward faster than reversal_speed_kmh: wait";
      EXPECT_TRUE(o.reasons & kReasonDirectionChange);
    }
  }
}

TEST(EcuLogic, ShiftHoldsTheTorqueThenTimesOut) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  const EcuOutput before = engage(p, s, mc);
  // Upshift F3 -> F4: the gear is open (current 0) and the engine torque falls.
  mc.selected_gear = 4;
  mc.current_gear = 0;
  mc.torque_pct = 5;
  EcuOutput o = run(p, s, mc, 0.4);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_NEAR(o.rear_torque_Nm, before.rear_torque_Nm, 1e-9);
  EXPECT_NEAR(o.cmd.front_torque_desired_Nm, before.cmd.front_torque_desired_Nm, 1e-9);
  EXPECT_EQ(o.gear, 4);  // motor table already follows the selected gear
  EXPECT_LT(o.cmd.motor_cmd_left, before.cmd.motor_cmd_left);
  // Still open after the timeout: neutral, and the drive is released.
  o = run(p, s, mc, p.shift_timeout_s - 0.4 + 2 * kDt);
  EXPECT_EQ(o.state, AwdState::Release);
  EXPECT_TRUE(o.reasons & kReasonNeutral);
  EXPECT_GT(runUntil(p, s, mc, AwdState::Standby, 2 * releaseTime(p)), 0);
}

// Thesis simulation 3: while the machine slows down in overrun the pump gives no displacement;
// when it runs steadily again the AWD re-engages. The deceleration must hold decel_debounce_s.
TEST(EcuLogic, DecelerationReleasesTheDriveAfterTheDebounce) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.speed_kmh = 10;
  engage(p, s, mc);
  // Slow at 1 m/s^2 in overrun (engine torque 5 %).
  mc.torque_pct = 5;
  EcuOutput o;
  double t_decel = -1;
  for (int i = 0; i < static_cast<int>(1.5 / kDt); ++i) {
    mc.speed_kmh -= 1.0 * kDt * 3.6;
    o = run(p, s, mc, kDt);
    if (t_decel < 0 && (o.reasons & kReasonDecel)) {
      t_decel = (i + 1) * kDt;
      EXPECT_EQ(o.state, AwdState::Release);
    }
  }
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_TRUE(o.reasons & kReasonDecel);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  EXPECT_NEAR(o.accel_mps2, -1.0, 0.05);  // the filter's estimate of the ramp (quantisation)
  // First-order filter: the estimate reaches 0.3 of the 1 m/s^2 ramp after -tau ln(0.7) = 71 ms,
  // then it must hold decel_debounce_s. Tolerance 10 ms: the CCVS1 counts make the estimate ripple
  // by 0.005 m/s^2, a few ms of the crossing.
  EXPECT_NEAR(t_decel, -p.decel_filter_time_s * std::log(1 - p.decel_on_mps2) + p.decel_debounce_s, 0.01);
  // Constant speed again: the estimate decays below 0.1 m/s^2 (tau ln 10 = 0.46 s), it re-engages.
  o = run(p, s, mc, 0.6 + engagementTime(p));
  EXPECT_EQ(o.state, AwdState::Active);

  // The same deceleration under a high engine torque (a load slowing the machine): stays driven.
  mc.torque_pct = 80;
  for (int i = 0; i < 500; ++i) {
    mc.speed_kmh -= 1.0 * kDt * 3.6;
    o = run(p, s, mc, kDt);
    ASSERT_EQ(o.state, AwdState::Active) << i;
  }
}

TEST(EcuLogic, ShortDecelerationDoesNotSuspend) {
  // 0.1 s at 1 m/s^2: the estimate passes decel_on_mps2 for well under decel_debounce_s.
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.speed_kmh = 10;
  mc.torque_pct = 5;
  engage(p, s, mc);
  double amin = 0;
  for (int i = 0; i < static_cast<int>(1.0 / kDt); ++i) {
    if (i < static_cast<int>(0.1 / kDt)) mc.speed_kmh -= 1.0 * kDt * 3.6;
    const EcuOutput o = run(p, s, mc, kDt);
    amin = std::fmin(amin, o.accel_mps2);
    ASSERT_EQ(o.state, AwdState::Active) << i;
  }
  EXPECT_LT(amin, -p.decel_on_mps2);  // the threshold was crossed: the debounce kept the drive
}

TEST(EcuLogic, DecelerationDuringTheEngagementIsNotCounted) {
  // Engaging while the machine slows at 1 m/s^2 in overrun: the estimate crosses decel_on_mps2
  // after 71 ms, and decel_debounce_s later (0.37 s) the engagement is still ramping (0.39 s), so
  // counting it would release the drive before it was ever active. Counting starts in Active.
  const EcuParams& p = defaultParams();
  ASSERT_GT(engagementTime(p), -p.decel_filter_time_s * std::log(1 - p.decel_on_mps2) + p.decel_debounce_s);
  EcuState s{};
  Machine mc;
  mc.speed_kmh = 10;
  mc.torque_pct = 5;
  int i_active = -1, i_decel = -1;
  for (int i = 0; i < static_cast<int>(1.5 / kDt) && i_decel < 0; ++i) {
    mc.speed_kmh -= 1.0 * kDt * 3.6;
    const EcuOutput o = run(p, s, mc, kDt);
    if (o.state == AwdState::Active && i_active < 0) i_active = i;
    if (o.reasons & kReasonDecel) i_decel = i;
    if (i_active < 0) ASSERT_NE(o.state, AwdState::Release) << i;
  }
  ASSERT_GT(i_active, 0);
  ASSERT_GT(i_decel, i_active);
  EXPECT_NEAR((i_decel - i_active) * kDt, p.decel_debounce_s, kPhaseTol);
}

TEST(EcuLogic, OverspeedCutOutWithHysteresis) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.selected_gear = mc.current_gear = 5;
  mc.engine_rpm = 2200;
  mc.speed_kmh = p.max_speed_kmh - 0.5;
  EXPECT_EQ(engage(p, s, mc).state, AwdState::Active);
  mc.speed_kmh = p.max_speed_kmh + 0.1;
  EcuOutput o = run(p, s, mc, 0.5 + releaseTime(p));  // a slow rise: no deceleration involved
  EXPECT_TRUE(o.reasons & kReasonOverspeed);
  EXPECT_EQ(o.state, AwdState::Standby);
  mc.speed_kmh = p.max_speed_kmh - 0.5;  // inside the hysteresis band: still off
  EXPECT_TRUE(run(p, s, mc, 2.0).reasons & kReasonOverspeed);
  mc.speed_kmh = p.max_speed_kmh - p.speed_hysteresis_kmh - 0.1;
  EXPECT_EQ(run(p, s, mc, 2.0).state, AwdState::Active);
}

TEST(EcuLogic, SkidLocksTheDividerWithHysteresis) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.speed_kmh = 1000 / test::aimRpm(p, 1.0);  // Sync's aim for the motors: 1000 rpm
  mc.nL_rpm = mc.nR_rpm = 1000;
  EXPECT_EQ(engage(p, s, mc).cmd.divider_position, 1);  // (engage runs 1.2 s: past the blanking)
  mc.nR_rpm = 1200;  // |dn| / mean = 200 / 1100 = 0.18 > 0.15
  EcuOutput o = run(p, s, mc, kDt);
  EXPECT_TRUE(o.skid);
  EXPECT_NEAR(o.skid_ratio, 200.0 / 1100, 1e-12);
  // A skid must last skid_on_time_s (issue 25: transients of a block under a wheel, an unlock).
  o = run(p, s, mc, p.skid_on_time_s - 2 * kDt);
  EXPECT_EQ(o.cmd.divider_position, 1);
  o = run(p, s, mc, 2 * kDt);
  EXPECT_EQ(o.cmd.divider_position, 2);
  mc.nR_rpm = 1100;  // 100 / 1050 = 0.095: between off (0.05) and on: stays locked
  o = run(p, s, mc, 5.0);
  EXPECT_FALSE(o.skid);
  EXPECT_EQ(o.cmd.divider_position, 2);
  mc.nR_rpm = 1030;  // 30 / 1015 = 0.030 < 0.05: released after skid_release_time_s
  o = run(p, s, mc, p.skid_release_time_s - 0.01);
  EXPECT_EQ(o.cmd.divider_position, 2);
  o = run(p, s, mc, 0.02);
  EXPECT_EQ(o.cmd.divider_position, 1);
  // After an unlock no new lock for skid_blank_time_s, then the skid's own skid_on_time_s.
  mc.nR_rpm = 1300;
  EXPECT_EQ(run(p, s, mc, p.skid_blank_time_s - 0.01).cmd.divider_position, 1);
  EXPECT_EQ(run(p, s, mc, p.skid_on_time_s + 0.02).cmd.divider_position, 2);
  // A short rise above off resets the release timer.
  mc.nR_rpm = 1030;
  run(p, s, mc, 0.6);
  mc.nR_rpm = 1100;
  run(p, s, mc, kDt);
  mc.nR_rpm = 1030;
  EXPECT_EQ(run(p, s, mc, 0.6).cmd.divider_position, 2);
  // Near standstill the floor keeps sensor noise from counting: 10 rpm apart at 0..10 rpm.
  EcuState s2{};
  Machine m2;
  m2.speed_kmh = 0;
  m2.nL_rpm = 0;
  m2.nR_rpm = 10;
  EXPECT_EQ(engage(p, s2, m2).cmd.divider_position, 1);
  // Leaving the clutched states opens the lock (it holds through the release).
  m2.nR_rpm = 1300;
  m2.nL_rpm = 1000;
  EXPECT_EQ(run(p, s2, m2, p.skid_on_time_s + kDt).cmd.divider_position, 2);
  m2.brake = true;
  m2.speed_kmh = 2;  // the brake suspends the drive in motion only (brake_standstill_kmh)
  EXPECT_EQ(run(p, s2, m2, kDt).cmd.divider_position, 2);
  o = run(p, s2, m2, releaseTime(p) + 0.02);
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_EQ(o.cmd.divider_position, 1);
}

// Skid in a turn: the front wheels' own inner/outer difference is not a skid. Articulated 30 deg,
// wheels straight on the front frame: the ICR lies on the front axle's line, so the front wheels
// turn on R_f -+ t/2, and the rear axle centre on R_r (closed forms, turn_geometry.h). Their
// difference t / R_f = 0.23 is above skid_on_ratio; only a departure from it counts.
TEST(EcuLogic, SkidIsADepartureFromTheTurnGeometry) {
  const EcuParams& p = defaultParams();
  const double g = 30 * kPi / 180, ar = p.geometry.articulation_to_rear_axle_m,
               af = p.geometry.articulation_to_front_axle_m, t = p.geometry.front_track_m;
  const double Rr = (af + ar * std::cos(g)) / std::sin(g), Rf = (ar + af * std::cos(g)) / std::sin(g);
  ASSERT_GT(t / Rf, p.skid_on_ratio);
  EcuState s{};
  Machine mc;
  mc.articulation_deg = 30;
  const double n = test::aimRpm(p, mc.speed_kmh);  // Sync's aim: the engagement completes
  mc.nL_rpm = n * (Rf - t / 2) / Rr;  // left turn: the left wheel is inner
  mc.nR_rpm = n * (Rf + t / 2) / Rr;
  EcuOutput o = engage(p, s, mc);
  EXPECT_NEAR(o.skid_ratio, 0.0, 1e-9);
  EXPECT_FALSE(o.skid);
  EXPECT_EQ(o.cmd.divider_position, 1);
  mc.nR_rpm *= 1.2;  // the outer wheel spins up 20 %
  o = run(p, s, mc, kDt);
  const double mean = 0.5 * (mc.nL_rpm + mc.nR_rpm);
  EXPECT_NEAR(o.skid_ratio, std::fabs((mc.nL_rpm - mc.nR_rpm) / mean + t / Rf), 1e-9);
  EXPECT_TRUE(o.skid);
  EXPECT_EQ(run(p, s, mc, p.skid_on_time_s + kDt).cmd.divider_position, 2);
  // Locked, the valve pulls the speeds together: any difference between none and the turn's is
  // the lock holding (its division error), not a skid; it opens after skid_release_time_s.
  mc.nR_rpm = mc.nL_rpm * (Rf + t / 2) / (Rf - t / 2) * 0.95;  // a little less than the turn's
  EXPECT_NEAR(run(p, s, mc, kDt).skid_ratio, 0.0, 1e-12);
  EXPECT_EQ(run(p, s, mc, p.skid_release_time_s + kDt).cmd.divider_position, 1);
}

// Creep (thesis 1.2): transmission in neutral, front wheels only; the front speed follows the
// throttle, so at a given engine speed the pump command is proportional to the pedal.
TEST(EcuLogic, CreepIsAFrontOnlyDriveProportionalToThrottle) {
  const EcuParams& p = defaultParams();
  const double VM_cc = 2 * (p.motor_min_displacement_cc +
                            p.creep_motor_cmd * (p.motor_max_displacement_cc - p.motor_min_displacement_cc));
  double cmd_at[2] = {0, 0};
  int k = 0;
  for (double pedal : {20.0, 40.0}) {
    EcuState s{};
    Machine mc;
    mc.mode = Mode::Creep;
    mc.awd_button = false;  // creep is selected by the mode; the AWD button is not needed
    mc.selected_gear = mc.current_gear = 0;
    mc.engine_rpm = 1500;
    mc.pedal_pct = pedal;
    mc.lever = -1;
    // The machine creeps at the pedal's speed (pedal x max creep speed): the rear wheels (CCVS1)
    // and the front motors turn at it, so the synchronisation completes.
    mc.speed_kmh = pedal / 100 * p.creep_max_speed_kmh;
    const double n_M = syncRpm(p, mc.speed_kmh);
    mc.nL_rpm = mc.nR_rpm = n_M;
    ASSERT_GT(runUntil(p, s, mc, AwdState::Creep, 1.0), 0);
    const EcuOutput o = run(p, s, mc, 2.0);  // motors ramped to creep_motor_cmd
    ASSERT_EQ(o.state, AwdState::Creep);
    EXPECT_TRUE(o.cmd.active);
    EXPECT_TRUE(o.cmd.clutch_valve);
    EXPECT_EQ(o.cmd.fr_valve, -1);
    EXPECT_NEAR(o.cmd.motor_cmd_left, p.creep_motor_cmd, 1e-12);
    EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0);  // speed control: no torque target
    // Pump flow = motor flow: x Vp n_e = V_M n_M + leakage (cc, rpm; no pressure here, so no
    // leakage: eq. 2.11 is linear in dp).
    const double x = VM_cc * n_M / (p.pump_max_displacement_cc * 1500);
    EXPECT_NEAR(o.cmd.pump_cmd, -x, x * 1e-6);
    cmd_at[k++] = o.cmd.pump_cmd;
  }
  EXPECT_NEAR(cmd_at[1] / cmd_at[0], 2.0, 1e-6);

  // A stalled front (motors stopped) gets more stroke: creep_speed_gain x the relative speed
  // error (the pedal's fraction); the pressure cut-off (issue 25: it ends at the maximum, below
  // the relief) takes half of it away half a band below the maximum and all of it at the
  // maximum, once the pressure has stood there (the cut-off also looks ahead by its rate).
  EcuState s{};
  Machine mc;
  mc.mode = Mode::Creep;
  mc.selected_gear = mc.current_gear = 0;
  mc.pedal_pct = 40;
  mc.engine_rpm = 1500;
  mc.speed_kmh = 0.4 * p.creep_max_speed_kmh;
  ASSERT_GT(runUntil(p, s, mc, AwdState::Creep, 1.0), 0);
  run(p, s, mc, 2.0);
  mc.nL_rpm = mc.nR_rpm = 0;
  EcuOutput o = run(p, s, mc, kDt);
  const double stall = o.cmd.pump_cmd;  // forward lever (default): positive
  EXPECT_NEAR(stall, std::fmin(1.0, o.pump_ff + p.creep_speed_gain * 0.4), 1e-9);
  mc.p_high_bar = p.max_pressure_bar - 0.5 * p.pressure_cutoff_band_bar;
  const double leak = (p.pump_leakage_lpm_per_bar + 2 * p.motor_leakage_lpm_per_bar) * (mc.p_high_bar - mc.p_low_bar) /
                      (p.pump_max_displacement_cc * 1500 / 1000);  // eq. 2.11 at that dp, of full stroke
  EXPECT_NEAR(run(p, s, mc, 2.0).cmd.pump_cmd, 0.5 * (stall + leak), 1e-6);  // rate filter settled (e^-20)
  mc.p_high_bar = p.max_pressure_bar;
  EXPECT_EQ(run(p, s, mc, 1.0).cmd.pump_cmd, 0.0);
  // A pressure rising fast is cut before it gets there: 10 bar below the band, rising.
  EcuState s3 = s;
  mc.p_high_bar = p.max_pressure_bar - p.pressure_cutoff_band_bar - 10;
  run(p, s3, mc, 1.0);
  const double before = run(p, s3, mc, kDt).cmd.pump_cmd;
  mc.p_high_bar += 30;  // 30 bar in one cycle
  EXPECT_LT(run(p, s3, mc, kDt).cmd.pump_cmd, 0.5 * before);

  // No pedal, no drive, once the machine is at rest (in motion the reference comes down within
  // creep_slip_max of the ground speed: the front brakes the machine without skidding).
  mc.p_high_bar = 0;
  mc.pedal_pct = 0;
  mc.speed_kmh = 0;
  EXPECT_EQ(run(p, s, mc, 0.5).cmd.pump_cmd, 0.0);
}

TEST(EcuLogic, CreepTransitions) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.mode = Mode::Creep;  // gear still engaged: creep waits for neutral
  EcuOutput o = run(p, s, mc, 0.1);
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_TRUE(o.reasons & kReasonGearInCreep);
  mc.selected_gear = mc.current_gear = 0;
  mc.lever = 0;
  o = run(p, s, mc, 0.1);
  EXPECT_TRUE(o.reasons & kReasonNoDirection);
  mc.lever = 1;
  // Sync -> Engage -> Creep (no torque ramp: creep is speed-controlled).
  const double t = runUntil(p, s, mc, AwdState::Creep, 1.0, &o);
  EXPECT_NEAR(t, kDt + p.sync_hold_s + p.clutch_fill_time_s, 2 * kPhaseTol);
  mc.brake = true;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Release);
  EXPECT_TRUE(o.reasons & kReasonBrake);
  ASSERT_GT(runUntil(p, s, mc, AwdState::Standby, 2 * releaseTime(p), &o), 0);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  mc.brake = false;
  EXPECT_GT(runUntil(p, s, mc, AwdState::Creep, 1.0), 0);
  mc.mode = Mode::WorkTravel;  // back to work & travel in neutral: released, standby (neutral)
  ASSERT_GT(runUntil(p, s, mc, AwdState::Standby, 2 * releaseTime(p), &o), 0);
  EXPECT_TRUE(o.reasons & kReasonNeutral);
  mc.mode = Mode::Park;
  EXPECT_EQ(run(p, s, mc, kDt).state, AwdState::Off);
}

TEST(EcuLogic, NoWheelSpeedFrameFallsBackToEq414) {
  // CCVS1 not available: the rear speed comes from the engine speed through the gear.
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.speed_available = false;
  mc.engine_rpm = 2000;
  const double kmh = 2000 * 2 * kPi / 60 * p.wheel_radius_m / 47.6 * 3.6;
  mc.speed_kmh = kmh;  // only for the motors' synchronous speed (the frame is not sent)
  const EcuOutput o = engage(p, s, mc);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_NEAR(o.vehicle_speed_kmh, kmh, 1e-9);
}

// An engine that stops (EEC1 speed 0) with the clutches closed: the drive is released with finite
// commands (the laws divide by at least the running minimum speed, not by w_e = 0).
TEST(EcuLogic, EngineStoppedDuringReleaseGivesAFinitePumpCommand) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  engage(p, s, mc);
  mc.engine_rpm = 0;
  for (int i = 0; i < 300; ++i) {
    const EcuOutput o = run(p, s, mc, kDt);
    ASSERT_TRUE(std::isfinite(o.cmd.pump_cmd)) << i << " " << toString(o.state);
  }
}

}  // namespace
}  // namespace gs::ecu
