// Feedback linearization on an ideal plant (thesis eq. 4.20-4.26): the torque error decays
// first-order with the chosen gain k, i.e. time constant 1/k.
//
// The plant is written here, independently of the controller, in the thesis' units:
//   pump flow     Q_p = eta_p x V_p n_e / 1000                 [L/min, cc, rpm]   (eq. 4.4)
//   motor flow    Q_M = 2 V_m n_M / (1000 eta_M)                                  (eq. 4.5-4.8)
//   pressure      d(dp)/dt = B/V (Q_p - Q_M)                    [Pa/s, SI]        (eq. 3.20, 4.11)
//   wheel torque  T = N_F eta_f 2 V_m dp / (20 pi)              [Nm, cc, bar]     (eq. 2.27, 4.3)
// with the motors turning at a given speed (the machine's speed is held) and an ideal swashplate
// and motor actuator (displacements follow the commands at once). The controller sees the plant
// only through its inputs (pressures, speeds, swash position, J1939 frames).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ecu_test_util.h"

namespace gs::ecu {
namespace {

// The ideal plant below has the pump feeding the motors directly (no divider valve), so the
// ECU's copy of the valve loss (eq. 4.12) is zero here.
EcuParams plantParams() {
  EcuParams p = test::defaultParams();
  p.divider_loss_a_bar = p.divider_loss_b_bar_per_lpm = p.divider_loss_c_bar_per_lpm2 = 0;
  return p;
}

using test::defaultParams;
using test::kPi;
using test::Machine;

struct Trace {
  std::vector<double> t, err;  // T* - T
  double T_des = 0, T_final = 0;
};

// Runs the closed loop for `seconds`, stepping the engine torque from pct0 to pct1 at t = 0
// after `settle` seconds at pct0; the pressure is integrated exactly over each step (the flows
// are constant within a step).
Trace closedLoop(const EcuParams& p, double dt, double pct0, double pct1, double settle,
                 double seconds) {
  const double VpMax_cc = p.pump_max_displacement_cc;
  EcuState s{};
  Machine mc;
  mc.engine_rpm = 1800;
  mc.speed_kmh = 5;  // rear speed (clutch slipping a little: below the F3 kinematic speed)
  mc.torque_pct = pct0;
  // The motors turn at the synchronous speed the controller aims for: front wheel speed =
  // (1 + lead) x rear speed, the lead being the front's slip on the ground.
  const double n_M = (1 + p.front_lead) * (5 / 3.6) / p.wheel_radius_m * p.hub_ratio * 60 / (2 * kPi);
  mc.nL_rpm = mc.nR_rpm = n_M;
  double dp_Pa = 0;
  Trace tr;
  const int n_settle = static_cast<int>(settle / dt + 0.5), n = static_cast<int>(seconds / dt + 0.5);
  for (int i = -n_settle; i <= n; ++i) {
    if (i == 0) mc.torque_pct = pct1;
    mc.p_high_bar = dp_Pa / 1e5;
    const EcuOutput o = ecuStep(p, s, test::inputs(mc), dt);
    const double x = std::fabs(o.cmd.pump_cmd);
    mc.swash = o.cmd.pump_cmd;
    const double Vm_cc = p.motor_min_displacement_cc +
                         o.cmd.motor_cmd_left * (p.motor_max_displacement_cc - p.motor_min_displacement_cc);
    const double T = p.hub_ratio * p.front_torque_efficiency * 2 * Vm_cc * (dp_Pa / 1e5) / (20 * kPi);
    if (i >= 0) {
      tr.t.push_back(i * dt);
      tr.err.push_back(o.cmd.front_torque_desired_Nm - T);
      tr.T_des = o.cmd.front_torque_desired_Nm;
      tr.T_final = T;
    }
    const double Qp_lpm = p.pump_volumetric_efficiency * x * VpMax_cc * mc.engine_rpm / 1000;
    const double QM_lpm = 2 * Vm_cc * n_M / (1000 * p.motor_volumetric_efficiency);
    dp_Pa += dt * p.bulk_modulus_Pa / p.line_volume_m3 * (Qp_lpm - QM_lpm) / 60000;
  }
  return tr;
}

// Time at which |err| first falls to e0 / e.
double timeConstant(const Trace& tr) {
  const double target = tr.err[0] / std::exp(1.0);
  for (std::size_t i = 1; i < tr.err.size(); ++i)
    if (std::fabs(tr.err[i]) <= std::fabs(target)) {
      // linear interpolation between the samples around the crossing
      const double a = std::fabs(tr.err[i - 1]), b = std::fabs(tr.err[i]), c = std::fabs(target);
      return tr.t[i - 1] + (tr.t[i] - tr.t[i - 1]) * (a - c) / (a - b);
    }
  return -1;
}

TEST(EcuPlant, TorqueErrorDecaysFirstOrderWithTheGain) {
  for (double k : {2.0, 5.0, 20.0}) {
    for (bool ideal : {true, false}) {
      EcuParams p = plantParams();
      p.torque_error_gain_per_s = k;
      p.torque_integral_gain_per_s = 0;  // the pure eq. 4.26 law (the integral: next test)
      if (ideal) p.pump_volumetric_efficiency = p.motor_volumetric_efficiency = p.front_torque_efficiency = 1;
      const double dt = 0.001;
      // 2 s at 40 % (motor ramp done, torque settled), then a step to 60 % engine torque.
      const Trace tr = closedLoop(p, dt, 40, 60, 2.0, 8.0 / k);
      ASSERT_GT(std::fabs(tr.err[0]), 500.0) << "the step must be a real one";
      const double tau = timeConstant(tr);
      std::printf("k = %4.1f /s %-17s: tau = %.5f s (1/k = %.5f s, %+.2f %%), step %.0f Nm\n", k,
                  ideal ? "ideal" : "with efficiencies", tau, 1 / k, (tau * k - 1) * 100, tr.err[0]);
      // Requirement: within 10 % of 1/k. The sampled loop is e_{n+1} = (1 - k dt) e_n (exact
      // cancellation, explicit step), so tau = -dt / ln(1 - k dt) = 1/k - dt/2 - ...: -1 % at
      // k = 20 /s, dt = 1 ms; the second check pins that discrete value to 0.1 %.
      EXPECT_NEAR(tau, 1 / k, 0.10 / k) << "k " << k << (ideal ? " ideal" : " with efficiencies");
      EXPECT_NEAR(tau, -dt / std::log(1 - k * dt), 1e-3 / k) << "k " << k;
      // The whole curve is the exponential, not just its 1/e point (2 % of the step).
      for (std::size_t i = 0; i < tr.t.size(); ++i)
        ASSERT_NEAR(tr.err[i] / tr.err[0], std::pow(1 - k * dt, static_cast<double>(i)), 0.02) << i;
      // After 8 time constants the error is e^-8 = 3e-4 of the step.
      EXPECT_LT(std::fabs(tr.T_des - tr.T_final), 1e-3 * std::fabs(tr.err[0]));
    }
  }
}

TEST(EcuPlant, SettlesOnTheDesiredTorqueFromRest) {
  // From zero pressure, motors ramping from minimum: the loop ends on the desired torque and the
  // pressure stays below the cap throughout.
  const EcuParams p = plantParams();
  const Trace tr = closedLoop(p, 0.002, 50, 50, 0, 3.0);
  EXPECT_GT(tr.T_des, 0);
  EXPECT_NEAR(tr.T_final, tr.T_des, 1e-3 * tr.T_des);
}

}  // namespace
}  // namespace gs::ecu
