// Feedback linearization on an ideal plant (thesis eq. 4.20-4.26): the torque error decays
// first-order with the chosen gain k, i.e. time constant 1/k.
//
// The plant is written here, independently of the controller, in the thesis' units:
//   pump flow     Q_p = x V_p n_e / 1000 - k_p dp               [L/min, cc, rpm, bar] (eq. 2.11)
//   motor flow    Q_M = 2 V_m n_M / 1000 + 2 k_m dp                                   (eq. 2.11, 4.9)
//   pressure      d(dp)/dt = B/V (Q_p - Q_M)                    [Pa/s, SI]            (eq. 3.20, 4.11)
//   wheel torque  T = N_F eta_f 2 V_m dp / (20 pi) - T_friction [Nm, cc, bar]         (eq. 2.27, 4.3)
// i.e. the same linear leakage law (k_p per pump, k_m per motor, L/min per bar) the ECU's
// calibration describes, with the motors turning at a given speed (the machine's speed is held)
// and an ideal swashplate and motor actuator (displacements follow the commands at once; the
// swash sensor reads the stroke the plant has). The controller sees the plant only through its
// inputs (pressures, speeds, swash position, J1939 frames). The pressure is integrated with an
// explicit step, the flows evaluated at the pressure the sensors read at the step's start (dt =
// 1 ms against the leakage's own time constant V / (B k) = 0.25 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ecu_test_util.h"

namespace gs::ecu {
namespace {

using test::kPi;
using test::Machine;

struct Plant {
  double pump_leak_lpm_per_bar = 0, motor_leak_lpm_per_bar = 0;
  double friction_Nm = 0;  // both motors' no-load friction at the wheels
  double swash_tau_s = 0;  // the swashplate's first-order lag (0 = ideal)
};

// The plant as the ECU's calibration describes it.
Plant calibratedPlant(const EcuParams& p) {
  return Plant{p.pump_leakage_lpm_per_bar, p.motor_leakage_lpm_per_bar, p.front_friction_torque_Nm};
}

// The ideal plant has the pump feeding the motors directly (no divider valve, so the ECU's copy
// of the valve loss, eq. 4.12, is zero) and an ideal swashplate (no lag, so the ECU's lead for
// one, pump_time_constant_s, is zero).
EcuParams plantParams() {
  EcuParams p = test::defaultParams();
  p.divider_loss_a_bar = p.divider_loss_b_bar_per_lpm = p.divider_loss_c_bar_per_lpm2 = 0;
  p.pump_time_constant_s = 0;
  // The pure eq. 4.24 law: no feedforward of the target's rate, the frames' counts taken as exact
  // (the torque averaging within them would move T* after a step). Each has its own test below.
  p.torque_rate_filter_time_s = 0;
  p.eec1_torque_resolution_pct = 0;
  return p;
}

// The inner loop alone: the torque target T* held fixed through the transient. T* depends on the
// plant's state through two couplings of the allocation, both cut here:
//  - the pump's load on the engine, solved with the allocation as one fixed point (README
//    "Allocation"): T* = k G (T_e - T_f - T_0) / (1 + k G a), a = |x| V_p / (eta_hm c V_M), with x
//    the measured stroke, which the feedback moves through the transient (k G a = 0.28 in F3 at
//    1800 rpm and 40 %, an outer loop). eta_hm = 1e12 makes a < 1e-13, drag 0 (T_0 = 0, no divider
//    valve); the swash sensor still reads the plant's stroke.
//  - the draft estimate (the wheels' traction includes T): draft_height_m = 0.
// The motors' friction is zero in both the plant and the ECU (front_friction_torque_Nm = 0).
EcuParams innerLoopParams() {
  EcuParams p = plantParams();
  p.pump_hydromechanical_efficiency = 1e12;
  p.pump_drag_torque_Nm = 0;
  p.draft_height_m = 0;
  p.front_friction_torque_Nm = 0;
  return p;
}

struct Trace {
  std::vector<double> t, T, T_des;  // plant torque at each step's start, the ECU's target
  std::vector<AwdState> state;
  double err0() const { return T_des[0] - T[0]; }
};

// Runs the closed loop at 5 km/h (a whole number of CCVS1 counts, 1280) in F3 at 1800 rpm,
// stepping the engine torque from pct0 to pct1 at t = 0 after `settle` seconds at pct0 (from
// power-on: the engagement included); records from t = 0.
// With ramp_s > 0 the torque goes from pct0 to pct1 linearly over ramp_s (whole counts, as the
// frame carries them) instead of stepping.
Trace closedLoop(const EcuParams& p, const Plant& pl, double dt, double pct0, double pct1, double settle,
                 double seconds, double ramp_s = 0) {
  EcuState s{};
  Machine mc;
  mc.engine_rpm = 1800;
  mc.speed_kmh = 5;
  mc.torque_pct = pct0;
  // The motors turn at the speed Sync aims at (sync_lead above the wheels rolling with the rear),
  // so the engagement completes with Sync's speed trim at 0 (a trim left from a motor speed off
  // the aim would carry into the torque law's integral, an offset the P-only runs never remove).
  const double n_M = test::aimRpm(p, mc.speed_kmh);
  mc.nL_rpm = mc.nR_rpm = n_M;
  double dp_Pa = 0, x = 0;
  Trace tr;
  const int n_settle = static_cast<int>(settle / dt + 0.5), n = static_cast<int>(seconds / dt + 0.5);
  for (int i = -n_settle; i <= n; ++i) {
    if (i == 0) mc.torque_pct = pct1;
    if (ramp_s > 0 && i >= 0) mc.torque_pct = std::round(pct0 + (pct1 - pct0) * std::fmin(1.0, i * dt / ramp_s));
    mc.p_high_bar = dp_Pa / 1e5;
    mc.swash = x;  // the stroke the plant has had over the last step
    const EcuOutput o = ecuStep(p, s, test::inputs(mc), dt);
    x = pl.swash_tau_s > 0 ? x + (1 - std::exp(-dt / pl.swash_tau_s)) * (o.cmd.pump_cmd - x) : o.cmd.pump_cmd;
    const double Vm_cc = p.motor_min_displacement_cc +
                         o.cmd.motor_cmd_left * (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
    const double dp_bar = dp_Pa / 1e5;
    const double T = p.hub_ratio * p.front_torque_efficiency * 2 * Vm_cc * dp_bar / (20 * kPi) - pl.friction_Nm;
    if (i >= 0) {
      tr.t.push_back(i * dt);
      tr.T.push_back(T);
      tr.T_des.push_back(o.cmd.front_torque_desired_Nm);
      tr.state.push_back(o.state);
    }
    const double Qp_lpm = std::fabs(x) * p.pump_max_displacement_cc * mc.engine_rpm / 1000 - pl.pump_leak_lpm_per_bar * dp_bar;
    const double QM_lpm = 2 * Vm_cc * n_M / 1000 + 2 * pl.motor_leak_lpm_per_bar * dp_bar;
    dp_Pa += dt * p.bulk_modulus_Pa / p.line_volume_m3 * (Qp_lpm - QM_lpm) / 60000;
  }
  return tr;
}

// Time at which |err| first falls to e0 / e.
double timeConstant(const Trace& tr) {
  const double target = std::fabs(tr.err0()) / std::exp(1.0);
  for (std::size_t i = 1; i < tr.t.size(); ++i) {
    const double b = std::fabs(tr.T_des[i] - tr.T[i]);
    if (b <= target) {
      // linear interpolation between the samples around the crossing
      const double a = std::fabs(tr.T_des[i - 1] - tr.T[i - 1]);
      return tr.t[i - 1] + (tr.t[i] - tr.t[i - 1]) * (a - target) / (a - b);
    }
  }
  return -1;
}

TEST(EcuPlant, TorqueErrorDecaysFirstOrderWithTheGain) {
  for (double k : {2.0, 5.0, 20.0}) {
    for (bool ideal : {true, false}) {
      EcuParams p = innerLoopParams();
      p.torque_error_gain_per_s = k;
      p.torque_integral_gain_per_s = 0;  // the pure eq. 4.26 law (the integral: its own test)
      if (ideal) {  // no leakage and no torque loss anywhere
        p.pump_leakage_lpm_per_bar = p.motor_leakage_lpm_per_bar = 0;
        p.front_torque_efficiency = 1;
      }
      const double dt = 0.001;
      // 2 s at 40 % (engaged, motor ramp done, torque settled), then a step to 60 %.
      const Trace tr = closedLoop(p, calibratedPlant(p), dt, 40, 60, 2.0, 8.0 / k);
      ASSERT_EQ(tr.state.front(), AwdState::Active);
      ASSERT_GT(std::fabs(tr.err0()), 500.0) << "the step must be a real one";
      // The isolation holds: the target does not move during the transient (1e-6 of the step).
      for (double T_des : tr.T_des) ASSERT_NEAR(T_des, tr.T_des[0], 1e-6 * std::fabs(tr.err0()));
      const double tau = timeConstant(tr);
      std::printf("k = %4.1f /s %-14s: tau = %.5f s (1/k = %.5f s, %+.2f %%), step %.0f Nm\n", k,
                  ideal ? "ideal" : "with leakage", tau, 1 / k, (tau * k - 1) * 100, tr.err0());
      // Requirement: within 10 % of 1/k. The sampled loop is e_{n+1} = (1 - k dt) e_n (exact
      // cancellation, explicit step), so tau = -dt / ln(1 - k dt) = 1/k - dt/2 - ...: -1 % at
      // k = 20 /s, dt = 1 ms; the second check pins that discrete value to 0.1 %.
      EXPECT_NEAR(tau, 1 / k, 0.10 / k) << "k " << k << (ideal ? " ideal" : " with leakage");
      EXPECT_NEAR(tau, -dt / std::log(1 - k * dt), 1e-3 / k) << "k " << k;
      // The whole curve is the exponential, not just its 1/e point (2 % of the step).
      for (std::size_t i = 0; i < tr.t.size(); ++i)
        ASSERT_NEAR((tr.T_des[i] - tr.T[i]) / tr.err0(), std::pow(1 - k * dt, static_cast<double>(i)), 0.02) << i;
      // After 8 time constants the error is e^-8 = 3e-4 of the step.
      EXPECT_LT(std::fabs(tr.T_des.back() - tr.T.back()), 1e-3 * std::fabs(tr.err0()));
    }
  }
}

// With the allocation's couplings in (pump load on the engine through the stroke, draft estimate,
// the motors' friction in plant and ECU alike) the target moves through the transient, but the
// linearized loop is still dT/dt = k (T* - T) step by step: T_{n+1} - T_n = k dt (T*_n - T_n),
// where T*_n is the target of step n. Tolerance 1e-6 of the torque change per step plus round-off.
TEST(EcuPlant, ExactLinearizationWithTheAllocationCoupled) {
  EcuParams p = plantParams();
  p.torque_integral_gain_per_s = 0;
  const double dt = 0.001, k = p.torque_error_gain_per_s;
  const Trace tr = closedLoop(p, calibratedPlant(p), dt, 40, 70, 2.0, 1.0);
  ASSERT_EQ(tr.state.front(), AwdState::Active);
  double moved = 0;
  for (std::size_t i = 0; i + 1 < tr.t.size(); ++i) {
    const double step = k * dt * (tr.T_des[i] - tr.T[i]);
    ASSERT_NEAR(tr.T[i + 1] - tr.T[i], step, 1e-6 * std::fabs(step) + 1e-9) << i;
    moved = std::fmax(moved, std::fabs(tr.T_des[i] - tr.T_des[0]));
  }
  EXPECT_GT(moved, 100.0) << "the coupling must be a real one (T* moves with the pump load, the draft)";
}

TEST(EcuPlant, SettlesOnTheDesiredTorqueFromRest) {
  // From zero pressure through the engagement (motors ramping from minimum), with the integral
  // and every coupling in: the loop ends on the desired torque, below the pressure cap throughout.
  const EcuParams p = plantParams();
  const Trace tr = closedLoop(p, calibratedPlant(p), 0.002, 50, 50, 0, 3.0);
  EXPECT_EQ(tr.state.back(), AwdState::Active);
  EXPECT_GT(tr.T_des.back(), 0);
  EXPECT_NEAR(tr.T.back(), tr.T_des.back(), 1e-3 * tr.T_des.back());
  const double T_max = p.hub_ratio * p.front_torque_efficiency * 2 * p.motor_max_displacement_cc *
                       p.max_pressure_bar / (20 * kPi);
  for (double T : tr.T) ASSERT_LT(T, T_max);
}

// A leakage the ECU does not know (the plant's 50 % above its calibration): the proportional law
// leaves the steady error where the feedback's flow, (V/B) k e / (c V_M), equals the unknown
// leakage dk dp; with T = c V_M dp (no friction) that is e = a T, a = dk B / (V k), i.e.
// e = a / (1 + a) T*. The integral removes it.
TEST(EcuPlant, IntegralRemovesTheErrorOfAnUnknownLeakage) {
  EcuParams p = innerLoopParams();
  Plant pl = calibratedPlant(p);
  pl.pump_leak_lpm_per_bar *= 1.5;
  pl.motor_leak_lpm_per_bar *= 1.5;
  const double dk_SI = 0.5 * (p.pump_leakage_lpm_per_bar + 2 * p.motor_leakage_lpm_per_bar) / 60000 / 1e5;
  const double a = dk_SI * p.bulk_modulus_Pa / (p.line_volume_m3 * p.torque_error_gain_per_s);
  ASSERT_GT(a, 0.05) << "the error must be a measurable one";

  p.torque_integral_gain_per_s = 0;
  Trace tr = closedLoop(p, pl, 0.001, 50, 50, 0, 4.0);  // 4 s: 60 time constants of the P loop
  const double Ts = tr.T_des.back();
  // Tolerance 0.5 % of the error: the exact fixed point (explicit step and all) is this one.
  EXPECT_NEAR(tr.T_des.back() - tr.T.back(), a / (1 + a) * Ts, 5e-3 * a / (1 + a) * Ts);

  p.torque_integral_gain_per_s = test::defaultParams().torque_integral_gain_per_s;
  tr = closedLoop(p, pl, 0.001, 50, 50, 0, 10.0);  // the integral's zero at 2 /s: 20 of its time constants
  EXPECT_LT(std::fabs(tr.T_des.back() - tr.T.back()), 1e-3 * tr.T_des.back());
}

// A target that moves (eq. 4.24 as a tracking law, v = dT*/dt + k e): the P-only law lags a ramp
// by its rate / k (mean of dT/dt = k mean(e)); fed the target's rate it does not. The engine
// torque ramps 40 -> 70 % over 1 s, so T* is a staircase of 1 % counts with a mean slope r; the
// window [0.3, 1] s is past the start's transient. Tolerance 5 % of r / k: the window's edges
// cut the staircase's periods (1/30 s) at arbitrary phases.
TEST(EcuPlant, RateFeedforwardTracksARampWithoutLag) {
  for (bool ff : {false, true}) {
    EcuParams p = innerLoopParams();
    p.torque_integral_gain_per_s = 0;
    p.torque_rate_filter_time_s = ff ? test::defaultParams().torque_rate_filter_time_s : 0;
    const double dt = 0.001, k = p.torque_error_gain_per_s;
    const Trace tr = closedLoop(p, calibratedPlant(p), dt, 40, 70, 2.0, 1.0, 1.0);
    ASSERT_EQ(tr.state.front(), AwdState::Active);
    const std::size_t a = 300, b = tr.t.size() - 1;
    const double r = (tr.T_des[b] - tr.T_des[a]) / (tr.t[b] - tr.t[a]);
    double e = 0;
    for (std::size_t i = a; i <= b; ++i) e += (tr.T_des[i] - tr.T[i]) / (b - a + 1);
    std::printf("%s: target slope %.0f Nm/s, mean error %.1f Nm (r / k = %.1f Nm)\n", ff ? "rate fed forward" : "P only",
                r, e, r / k);
    ASSERT_GT(r, 1000.0) << "the ramp must be a real one";
    EXPECT_NEAR(e, ff ? 0.0 : r / k, 0.05 * r / k) << (ff ? "feedforward" : "P only");
  }
}

// The swashplate's lag tau makes the loop second order, tau s^2 + (1 + tau k h) s + k, and the
// stroke feedback's gain h is chosen for the damping ratio asked for: a step overshoots by
// exp(-pi zeta / sqrt(1 - zeta^2)). Damping 0 turns the feedback off (h = 0): the plain loop's
// zeta = 1 / (2 sqrt(tau k)) = 0.46 (20 %); the default 0.7 gives 4.6 %. Step 40 -> 60 %, P only,
// no rate feedforward. Tolerance 1.5 points of overshoot: the sampled loop (1 ms, the sensor a
// step behind the plant) against the continuous formula.
TEST(EcuPlant, StrokeFeedbackDampsTheSwashplateLag) {
  for (double zeta_asked : {0.0, 0.7}) {
    EcuParams p = innerLoopParams();
    p.torque_integral_gain_per_s = 0;
    p.pump_time_constant_s = test::defaultParams().pump_time_constant_s;
    p.torque_loop_damping = zeta_asked;
    // No leakage (plant and ECU alike): its cancellation through the lagging stroke damps too.
    p.pump_leakage_lpm_per_bar = p.motor_leakage_lpm_per_bar = 0;
    Plant pl = calibratedPlant(p);
    pl.swash_tau_s = p.pump_time_constant_s;
    const double tk = p.pump_time_constant_s * p.torque_error_gain_per_s;
    const double zeta = std::fmax(zeta_asked, 1 / (2 * std::sqrt(tk)));
    const Trace tr = closedLoop(p, pl, 0.001, 40, 60, 2.0, 1.5);
    ASSERT_EQ(tr.state.front(), AwdState::Active);
    const double T0 = tr.T.front(), T1 = tr.T_des.back();
    ASSERT_GT(T1 - T0, 500.0) << "the step must be a real one";
    double peak = T0;
    for (double T : tr.T) peak = std::fmax(peak, T);
    const double overshoot = (peak - T1) / (T1 - T0), expected = std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));
    std::printf("damping %.2f (zeta %.3f): overshoot %.2f %% (second order: %.2f %%)\n", zeta_asked, zeta, 100 * overshoot,
                100 * expected);
    EXPECT_NEAR(overshoot, expected, 0.015) << "damping " << zeta_asked;
    EXPECT_NEAR(tr.T.back(), T1, 1e-3 * T1);
  }
}

// The landing (issue 25, defect 6; README "Inner torque loop"): with no hydrostatic braking asked
// for, a target that drops to zero is met without swinging through it. The engine torque steps
// from 40 % to 0 (T* -> 0 at once) on the plant with the swashplate's lag and the stroke feedback
// at the default damping. Without the landing (its time 0.001 s: the floor -T/0.001 never binds)
// the stroke clamped at zero lands the torque on zero by itself on this plant (on the machine,
// with the motors' speeds moving, it swung 15 kNm -> -5 kNm: docs/envelope.md); the landing must
// not make it worse. Taken on the present torque it would: the floor holds the command up while
// the lagging stroke is still coming back, and the torque crosses zero by 7.6 % of the drop (2.5 %
// at a lead of 0.02 s). At the default lead (0.04 s, half the swashplate's lag) it stays above -0.5 %.
TEST(EcuPlant, LandingSettlesOnZeroInsteadOfSwingingThrough) {
  double undershoot[2] = {0, 0};
  for (int landing = 0; landing < 2; ++landing) {
    EcuParams p = innerLoopParams();
    const EcuParams d = test::defaultParams();
    p.torque_integral_gain_per_s = 0;
    p.pump_time_constant_s = d.pump_time_constant_s;
    p.torque_loop_damping = d.torque_loop_damping;
    p.torque_rate_filter_time_s = d.torque_rate_filter_time_s;
    p.torque_landing_time_s = landing ? d.torque_landing_time_s : 0.001;
    p.pump_leakage_lpm_per_bar = p.motor_leakage_lpm_per_bar = 0;
    Plant pl = calibratedPlant(p);
    pl.swash_tau_s = p.pump_time_constant_s;
    const Trace tr = closedLoop(p, pl, 0.001, 40, 0, 2.0, 1.0);
    ASSERT_EQ(tr.state.front(), AwdState::Active);
    const double T0 = tr.T.front();
    ASSERT_GT(T0, 5000.0) << "the drop must be a real one";
    EXPECT_EQ(tr.T_des.back(), 0.0);
    double low = 0;
    for (double T : tr.T) low = std::fmin(low, T);
    undershoot[landing] = -low / T0;
    std::printf("landing %s: from %.0f Nm the torque reaches %.0f Nm (%.2f %% of the drop), %.0f Nm at 1 s\n",
                landing ? "on" : "off", T0, low, 100 * undershoot[landing], tr.T.back());
    EXPECT_NEAR(tr.T.back(), 0.0, 0.01 * T0);
  }
  EXPECT_LT(undershoot[0], 0.005);
  EXPECT_LT(undershoot[1], 0.005);
}

}  // namespace
}  // namespace gs::ecu
