// ECU state machine and control-law tests (thesis 4.1.4, 4.2 / Fig 4.27, simulation 3, sec. 1.2).
// Expected values are recomputed here from the thesis formulas in the thesis' own units (cc, bar,
// rpm, L/min) from the calibration numbers, not read back from the controller's internals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "ecu_test_util.h"

namespace gs::ecu {
namespace {

using test::defaultParams;
using test::kPi;
using test::Machine;
using test::run;

constexpr double kDt = 0.002;
// The J1939 wheel speed has 1/256 km/h per count and the ECU's formulas are exact otherwise, so
// values derived from a speed agree to the quantisation: half a count, 1/512 km/h, relative.
double speedRel(double kmh) { return 0.5 / 256 / kmh + 1e-9; }
// Pure round-off (same formula in other units / order).
constexpr double kRoundRel = 1e-9;

TEST(EcuLogic, ParametersLoadFromTheModelsFolder) {
  // The whole models/params folder loads together (ecu.* names unique), and the controller's
  // copy of the plant agrees with the circuit's and driveline's where ecu.xml says "=".
  ParamSet ps;
  ps.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  const EcuParams p = loadEcuParams(ps);
  const struct { const char* ecu; const char* plant; } same[] = {
      {"ecu.pump_max_displacement_cc", "pump.max_displacement_cc"},
      {"ecu.motor_max_displacement_cc", "motor.max_displacement_cc"},
      {"ecu.motor_min_displacement_cc", "motor.min_displacement_cc"},
      {"ecu.hub_ratio", "hub.ratio"},
      {"ecu.bulk_modulus_Pa", "fluid.bulk_modulus_Pa"},
      {"ecu.line_volume_m3", "line.volume_m3"},
      {"ecu.driveline_efficiency", "driveline.efficiency"},
      {"ecu.rear_ratio_forward", "transmission.ratio_forward"},
      {"ecu.rear_ratio_reverse", "transmission.ratio_reverse"},
  };
  for (const auto& s : same) {
    if (ps.has(s.plant)) {
      EXPECT_EQ(ps.vec(s.ecu), ps.vec(s.plant)) << s.ecu;
    }
  }
  EXPECT_EQ(p.rear_ratio_forward[2], 47.6);
  EXPECT_EQ(p.motor_cmd_reverse[1], p.motor_cmd_forward[2]);  // R2 = F3

  ParamSet bad = ps;
  bad.set("ecu.skid_off_ratio", "0.5", "test", 1);  // above the on-threshold: no hysteresis
  EXPECT_THROW(loadEcuParams(bad), InputError);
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
  mc.awd_button = true;  // work & travel + button + gear engaged: active at once
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_EQ(o.reasons, 0u);
  EXPECT_TRUE(o.cmd.active);
  EXPECT_TRUE(o.cmd.clutch_valve);
  EXPECT_EQ(o.cmd.fr_valve, 1);
  EXPECT_GT(o.cmd.pump_cmd, 0.0);
  EXPECT_EQ(o.cmd.divider_position, 1);
  mc.mode = Mode::Travel;  // travel mode switches it off
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Off);
  EXPECT_FALSE(o.cmd.clutch_valve);
}

TEST(EcuLogic, NeutralParkBrakeEngineStop) {
  const EcuParams& p = defaultParams();
  struct Case {
    const char* what;
    void (*apply)(Machine&);
    std::uint32_t reason;
  } cases[] = {
      {"neutral", [](Machine& m) { m.selected_gear = m.current_gear = 0; }, kReasonNeutral},
      {"park", [](Machine& m) { m.park = true; }, kReasonPark},
      {"brake", [](Machine& m) { m.brake = true; }, kReasonBrake},
      {"engine stopped", [](Machine& m) { m.engine_rpm = 0; }, kReasonEngineStopped},
  };
  for (const Case& c : cases) {
    EcuState s{};
    Machine mc;
    EXPECT_EQ(run(p, s, mc, 0.5).state, AwdState::Active) << c.what;
    c.apply(mc);
    const EcuOutput o = run(p, s, mc, kDt);
    EXPECT_EQ(o.state, AwdState::Standby) << c.what;
    EXPECT_TRUE(o.reasons & c.reason) << c.what;
    EXPECT_EQ(o.cmd.pump_cmd, 0.0) << c.what;
    EXPECT_FALSE(o.cmd.clutch_valve) << c.what;
    EXPECT_FALSE(o.cmd.active) << c.what;
    EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0) << c.what;
  }
}

TEST(EcuLogic, MissingEngineFrameIsAFault) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  run(p, s, mc, 0.1);
  mc.eec1_present = false;
  EcuOutput o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Fault);
  EXPECT_TRUE(o.reasons & kReasonSignalFault);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  mc.eec1_present = true;
  mc.p_high_bar = NAN;  // a pressure sensor gone bad
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Fault);
  EXPECT_TRUE(std::isfinite(o.cmd.pump_cmd));
  mc.p_high_bar = 0;
  EXPECT_EQ(run(p, s, mc, kDt).state, AwdState::Active);
}

TEST(EcuLogic, MotorTableAndActivationRamp) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;  // F3: table entry 0.35
  mc.awd_button = false;
  EXPECT_EQ(run(p, s, mc, 1.0).cmd.motor_cmd_left, 0.0);  // at rest: minimum displacement
  mc.awd_button = true;
  // Ramp 1 /s: after 0.2 s of activation the command is 0.2, then it holds the table's 0.35.
  EcuOutput o = run(p, s, mc, 0.2);
  EXPECT_NEAR(o.cmd.motor_cmd_left, 0.2, 1e-9);
  EXPECT_EQ(o.cmd.motor_cmd_right, o.cmd.motor_cmd_left);
  o = run(p, s, mc, 0.5);
  EXPECT_NEAR(o.cmd.motor_cmd_left, p.motor_cmd_forward[2], 1e-12);
  // Down to F2 (0.70): ramps up at the same rate.
  mc.selected_gear = mc.current_gear = 2;
  o = run(p, s, mc, 0.1);
  EXPECT_NEAR(o.cmd.motor_cmd_left, p.motor_cmd_forward[2] + 0.1, 1e-9);
  o = run(p, s, mc, 1.0);
  EXPECT_NEAR(o.cmd.motor_cmd_left, p.motor_cmd_forward[1], 1e-12);
}

// Feedforward (eq. 4.18, 4.26): with the error gain at zero and the rear speed equal to the
// engine speed through the gear (eq. 4.14), u = K (1 + lead) / eta_p: a constant per gear,
// independent of the engine speed.
TEST(EcuLogic, FeedforwardIsTheKinematicRatioOfEq418) {
  EcuParams p = defaultParams();
  p.torque_error_gain_per_s = 0;
  for (int g : {1, 2, 3, 4, -1, -2}) {
    for (double rpm : {1000.0, 1600.0, 2200.0}) {
      EcuState s{};
      Machine mc;
      mc.selected_gear = mc.current_gear = g;
      mc.lever = g > 0 ? 1 : -1;
      mc.engine_rpm = rpm;
      const double ratio = g > 0 ? p.rear_ratio_forward[g - 1] : p.rear_ratio_reverse[-g - 1];
      mc.speed_kmh = rpm * 2 * kPi / 60 * p.wheel_radius_m / ratio * 3.6;
      const EcuOutput o = run(p, s, mc, 2.0);  // ramp done
      ASSERT_EQ(o.state, AwdState::Active);
      const double table = g > 0 ? p.motor_cmd_forward[g - 1] : p.motor_cmd_reverse[-g - 1];
      const double VM_cc = 2 * (p.motor_min_displacement_cc +
                                table * (p.motor_max_displacement_cc - p.motor_min_displacement_cc));
      const double K = VM_cc * p.hub_ratio / (p.motor_volumetric_efficiency * ratio);  // eq. 4.18, cc
      const double expected = (1 + p.front_lead) * K / p.pump_volumetric_efficiency /
                              p.pump_max_displacement_cc * (g > 0 ? 1 : -1);
      // Tolerance: the CCVS1 speed is rounded to half a count (1/512 km/h) of mc.speed_kmh.
      const double rel = speedRel(mc.speed_kmh);
      EXPECT_NEAR(o.cmd.pump_cmd, std::fmin(std::fabs(expected), 1.0) * (g > 0 ? 1 : -1),
                  std::fabs(expected) * rel)
          << "gear " << g << " rpm " << rpm;
      EXPECT_EQ(o.cmd.fr_valve, g > 0 ? 1 : -1);
    }
  }
}

// Desired torque: share x engine torque x rear ratio x eta (thesis 4.1.1), capped by the maximum
// pressure (T = N_F eta_f V_M dp / (20 pi) in Nm, cc, bar) and by the maximum hydraulic power
// P = dp Q / 600 (kW, bar, L/min) with Q the motors' flow at the reference speed.
TEST(EcuLogic, DesiredTorqueAndItsCaps) {
  const EcuParams& p = defaultParams();
  const double table = p.motor_cmd_forward[2];
  const double VM_cc =
      2 * (p.motor_min_displacement_cc + table * (p.motor_max_displacement_cc - p.motor_min_displacement_cc));
  const double c = p.hub_ratio * p.front_torque_efficiency;
  for (double pct : {10.0, 30.0, 60.0, 100.0}) {
    for (double kmh : {2.0, 5.0, 11.0}) {
      EcuState s{};
      Machine mc;
      mc.torque_pct = pct;
      mc.speed_kmh = kmh;
      const EcuOutput o = run(p, s, mc, 2.0);
      const double T_raw = p.front_torque_share * pct / 100 * p.engine_reference_torque_Nm * 47.6 *
                           p.driveline_efficiency;
      const double T_p = c * VM_cc * p.max_pressure_bar / (20 * kPi);
      const double n_M = (1 + p.front_lead) * kmh / 3.6 / p.wheel_radius_m * p.hub_ratio * 60 / (2 * kPi);
      const double Q_lpm = VM_cc * n_M / 1000 / p.motor_volumetric_efficiency;
      const double dp_P = 600 * p.max_hydraulic_power_kW / Q_lpm;
      const double T_P = c * VM_cc * dp_P / (20 * kPi);
      const double expected = std::fmin(T_raw, std::fmin(T_p, T_P));
      EXPECT_NEAR(o.cmd.front_torque_desired_Nm, expected, expected * speedRel(kmh))
          << pct << " % " << kmh << " km/h";
      // The hydraulic power at the desired torque never exceeds the cap.
      const double dp_des = o.cmd.front_torque_desired_Nm * 20 * kPi / (c * VM_cc);
      EXPECT_LE(dp_des * Q_lpm / 600, p.max_hydraulic_power_kW * (1 + speedRel(kmh)));
      EXPECT_LE(dp_des, p.max_pressure_bar * (1 + kRoundRel));
    }
  }
}

TEST(EcuLogic, NegativeEngineTorqueAsksNoFrontTorque) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.torque_pct = -10;  // overrun at constant speed (no deceleration)
  const EcuOutput o = run(p, s, mc, 1.0);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0);
}

TEST(EcuLogic, DirectionChangeStrokesThePumpToZeroFirst) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  EcuOutput o = run(p, s, mc, 1.0);
  ASSERT_EQ(o.cmd.fr_valve, 1);
  mc.swash = o.cmd.pump_cmd;  // the swashplate is still stroked forward
  // Shuttle to R1: the transmission opens (current 0), selected -1.
  mc.selected_gear = -1;
  mc.current_gear = 0;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_TRUE(o.reasons & kReasonDirectionChange);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  EXPECT_EQ(o.cmd.fr_valve, 0);
  EXPECT_EQ(o.direction, 1);
  // The dwell passes but the swashplate has not come back: keep waiting.
  o = run(p, s, mc, p.direction_change_time_s + 0.1);
  EXPECT_TRUE(o.reasons & kReasonDirectionChange);
  // Swashplate at zero, but the machine still rolls at 5 km/h (CCVS1 has no sign): wait.
  mc.swash = 0;
  o = run(p, s, mc, kDt);
  EXPECT_TRUE(o.reasons & kReasonDirectionChange);
  EXPECT_EQ(o.direction, 1);
  // Stopped: the new direction is latched, the held torque of the old one is dropped.
  mc.speed_kmh = 0.5 * p.reversal_speed_kmh;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.direction, -1);
  EXPECT_FALSE(o.reasons & kReasonDirectionChange);
  EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0);  // gear still open: nothing to hold
  mc.current_gear = -1;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_EQ(o.cmd.fr_valve, -1);
  EXPECT_LT(o.cmd.pump_cmd, 0.0);
}

TEST(EcuLogic, ShiftHoldsTheTorqueThenTimesOut) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  const EcuOutput before = run(p, s, mc, 2.0);
  // Upshift F3 -> F4: the gear is open (current 0) and the engine torque falls.
  mc.selected_gear = 4;
  mc.current_gear = 0;
  mc.torque_pct = 5;
  EcuOutput o = run(p, s, mc, 0.4);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_NEAR(o.cmd.front_torque_desired_Nm, before.cmd.front_torque_desired_Nm, 1e-9);
  EXPECT_EQ(o.gear, 4);  // motor table already follows the selected gear
  EXPECT_LT(o.cmd.motor_cmd_left, before.cmd.motor_cmd_left);
  // Still open after the timeout: neutral.
  o = run(p, s, mc, p.shift_timeout_s);
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_TRUE(o.reasons & kReasonNeutral);
}

// Thesis simulation 3: while the machine slows down (downshift at constant throttle, engine in
// overrun) the pump gives no displacement; when it accelerates again the AWD resumes.
TEST(EcuLogic, DecelerationSetsThePumpToZero) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.speed_kmh = 10;
  run(p, s, mc, 1.0);
  // Slow at 1 m/s^2 in overrun (engine torque 5 %): after the filter's rise the state is standby.
  mc.torque_pct = 5;
  EcuOutput o;
  double t_standby = -1;
  for (int i = 0; i < 500; ++i) {  // 1 s
    mc.speed_kmh -= 1.0 * kDt * 3.6;
    o = run(p, s, mc, kDt);
    if (t_standby < 0 && o.state == AwdState::Standby) t_standby = (i + 1) * kDt;
  }
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_TRUE(o.reasons & kReasonDecel);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  EXPECT_NEAR(o.accel_mps2, -1.0, 0.05);  // the filter's estimate of the ramp (quantisation)
  // First-order filter: the estimate reaches 0.3 of the 1 m/s^2 ramp after -tau ln(0.7) = 71 ms.
  EXPECT_NEAR(t_standby, -p.decel_filter_time_s * std::log(1 - p.decel_on_mps2), 0.01);
  // Constant speed again: the estimate decays below 0.1 m/s^2 (tau ln 10 = 0.46 s) and it resumes.
  o = run(p, s, mc, 0.6);
  EXPECT_EQ(o.state, AwdState::Active);

  // The same deceleration under a high engine torque (a load slowing the machine): stays driven.
  mc.torque_pct = 80;
  for (int i = 0; i < 500; ++i) {
    mc.speed_kmh -= 1.0 * kDt * 3.6;
    o = run(p, s, mc, kDt);
    ASSERT_EQ(o.state, AwdState::Active) << i;
  }
}

TEST(EcuLogic, OverspeedCutOutWithHysteresis) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.selected_gear = mc.current_gear = 5;
  mc.engine_rpm = 2200;
  mc.speed_kmh = p.max_speed_kmh - 0.5;
  EXPECT_EQ(run(p, s, mc, 0.5).state, AwdState::Active);
  mc.speed_kmh = p.max_speed_kmh + 0.1;
  EcuOutput o = run(p, s, mc, 0.5);  // slow rise: no deceleration involved
  EXPECT_TRUE(o.reasons & kReasonOverspeed);
  mc.speed_kmh = p.max_speed_kmh - 0.5;  // inside the hysteresis band: still off
  EXPECT_TRUE(run(p, s, mc, 2.0).reasons & kReasonOverspeed);
  mc.speed_kmh = p.max_speed_kmh - p.speed_hysteresis_kmh - 0.1;
  EXPECT_EQ(run(p, s, mc, 2.0).state, AwdState::Active);
}

TEST(EcuLogic, SkidLocksTheDividerWithHysteresis) {
  const EcuParams& p = defaultParams();
  EcuState s{};
  Machine mc;
  mc.nL_rpm = mc.nR_rpm = 1000;
  EXPECT_EQ(run(p, s, mc, 0.5).cmd.divider_position, 1);
  mc.nR_rpm = 1200;  // |dn| / mean = 200 / 1100 = 0.18 > 0.15
  EcuOutput o = run(p, s, mc, kDt);
  EXPECT_TRUE(o.skid);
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
  // A short dip below off resets the timer.
  mc.nR_rpm = 1300;
  run(p, s, mc, kDt);
  mc.nR_rpm = 1030;
  run(p, s, mc, 0.6);
  mc.nR_rpm = 1100;
  run(p, s, mc, kDt);
  mc.nR_rpm = 1030;
  EXPECT_EQ(run(p, s, mc, 0.6).cmd.divider_position, 2);
  // Near standstill the floor keeps sensor noise from counting: 10 rpm apart at 0..10 rpm.
  EcuState s2{};
  mc.nL_rpm = 0;
  mc.nR_rpm = 10;
  EXPECT_EQ(run(p, s2, mc, 0.5).cmd.divider_position, 1);
  // Leaving the active state opens the lock.
  mc.nR_rpm = 1300;
  mc.nL_rpm = 1000;
  EXPECT_EQ(run(p, s2, mc, kDt).cmd.divider_position, 2);
  mc.brake = true;
  EXPECT_EQ(run(p, s2, mc, kDt).cmd.divider_position, 1);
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
    // Motors at the creep reference speed (independent: pedal x max creep speed at the wheel).
    const double n_M = pedal / 100 * p.creep_max_speed_kmh / 3.6 / p.wheel_radius_m * p.hub_ratio *
                       60 / (2 * kPi);
    mc.nL_rpm = mc.nR_rpm = n_M;
    const EcuOutput o = run(p, s, mc, 2.0);  // motors ramped to creep_motor_cmd
    ASSERT_EQ(o.state, AwdState::Creep);
    EXPECT_TRUE(o.cmd.active);
    EXPECT_TRUE(o.cmd.clutch_valve);
    EXPECT_EQ(o.cmd.fr_valve, -1);
    EXPECT_NEAR(o.cmd.motor_cmd_left, p.creep_motor_cmd, 1e-12);
    EXPECT_EQ(o.cmd.front_torque_desired_Nm, 0.0);  // speed control: no torque target
    // Pump flow = motor flow: x Vp n_e eta_p = V_M n_M / eta_M (cc, rpm).
    const double x = VM_cc * n_M / (p.motor_volumetric_efficiency * p.pump_volumetric_efficiency *
                                    p.pump_max_displacement_cc * 1500);
    EXPECT_NEAR(o.cmd.pump_cmd, -x, x * kRoundRel);
    cmd_at[k++] = o.cmd.pump_cmd;
  }
  EXPECT_NEAR(cmd_at[1] / cmd_at[0], 2.0, 1e-9);

  // A slow front (motors at half the reference) gets more stroke; the pressure cut-off takes
  // half of it away 10 bar above the maximum and all of it 20 bar above.
  EcuState s{};
  Machine mc;
  mc.mode = Mode::Creep;
  mc.selected_gear = mc.current_gear = 0;
  mc.pedal_pct = 40;
  mc.engine_rpm = 1500;
  EcuOutput o = run(p, s, mc, 2.0);
  const double stall = o.cmd.pump_cmd;
  EXPECT_NEAR(stall, std::fmin(1.0, o.pump_ff + p.creep_speed_gain * 0.4), 1e-9);
  mc.p_high_bar = p.max_pressure_bar + 0.5 * p.pressure_cutoff_band_bar;
  EXPECT_NEAR(run(p, s, mc, kDt).cmd.pump_cmd, 0.5 * stall, 1e-9);
  mc.p_high_bar = p.max_pressure_bar + p.pressure_cutoff_band_bar;
  EXPECT_EQ(run(p, s, mc, kDt).cmd.pump_cmd, 0.0);

  // No pedal, no drive.
  mc.p_high_bar = 0;
  mc.pedal_pct = 0;
  mc.nL_rpm = mc.nR_rpm = 0;
  EXPECT_EQ(run(p, s, mc, kDt).cmd.pump_cmd, 0.0);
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
  EXPECT_EQ(run(p, s, mc, 0.1).state, AwdState::Creep);
  mc.brake = true;
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Standby);
  EXPECT_TRUE(o.reasons & kReasonBrake);
  EXPECT_EQ(o.cmd.pump_cmd, 0.0);
  mc.brake = false;
  EXPECT_EQ(run(p, s, mc, kDt).state, AwdState::Creep);
  mc.mode = Mode::WorkTravel;  // back to work & travel in neutral: standby (neutral)
  o = run(p, s, mc, kDt);
  EXPECT_EQ(o.state, AwdState::Standby);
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
  const EcuOutput o = run(p, s, mc, 0.1);
  EXPECT_EQ(o.state, AwdState::Active);
  EXPECT_NEAR(o.vehicle_speed_kmh, 2000 * 2 * kPi / 60 * p.wheel_radius_m / 47.6 * 3.6, 1e-9);
}

}  // namespace
}  // namespace gs::ecu
