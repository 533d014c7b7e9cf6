// Hydrostatic front drive on the platform rig (thesis 2.6): the frame welded to the world, the
// wheels hanging free, the front wheels loaded by the rig dynamometer (front_load_Nm). Each test
// compares the whole machine (MuJoCo wheels + powertrain + circuit) with an independent closed-
// form reference built from the parameters, not with a stored run.
#include <cmath>
#include <cstring>
#include <string>

#include "../common/harness.h"
#include "hydrostatic/binding/ecu_link.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/circuit.h"
#include "hydrostatic/hydro_units.h"

using namespace gs;
using namespace gs::test;
using namespace gs::hyd;

namespace {

std::string rig(const std::string& config, const std::string& extra, double dt = 0.002) {
  return "<scenario name=\"rig\" duration=\"1000\" timestep=\"" + std::to_string(dt) +
         "\"><terrain type=\"platform\"/><hydraulics config=\"" + config +
         "\" control=\"manual\"/>" + extra + "</scenario>";
}

struct Rig {
  Simulation sim;
  OperatorInputs in;
  explicit Rig(const std::string& xml) : sim(scenario("rig", xml), GRADER_SIM_MODELS_DIR) {
    sim.settle();
    in.throttle_pct = 100;  // 2200 rpm, eq. 3.1
    in.gear = 0;
    in.awd = true;
    in.motor_cmd_pct = 100;
  }
  // Extra torque on a front wheel about its axle, as a fraction of the dynamometer torque and with
  // its smoothing, helping the spin: relief[w] = 0.8 leaves that wheel 20 % of the load. Applied
  // through xfrc_applied (the vehicle binding leaves it alone).
  double relief[2] = {0, 0};
  void run(double seconds) {
    const long n = std::lround(seconds / sim.model()->opt.timestep);
    const double smooth = p().get("rig.front_load_smoothing_radps");
    for (long k = 0; k < n; ++k) {
      for (int w : {FL, FR}) {
        const int b = sim.vehicle().ids().wheel_body[w], j = sim.model()->body_jntadr[b];
        const mjtNum* ax = sim.data()->xaxis + 3 * j;
        const double t = relief[w] * in.front_load_Nm * std::tanh(wheelSpeed(w) / smooth);
        for (int c = 0; c < 3; ++c) sim.data()->xfrc_applied[6 * b + 3 + c] = t * ax[c];
      }
      sim.step(in);
    }
  }
  HydraulicSignals h() const { return hydraulicSignals(sim.signals()); }
  CircuitState state() {
    CircuitState s;
    readCircuitState(sim.model(), sim.data(), &s);
    return s;
  }
  const ParamSet& p() const { return sim.scenario().params; }
  double wheelSpeed(int w) const { return sim.signals().wheel_speed_rpm[w] * kRadpsPerRpm; }
  double wheelInertia(int w) {
    const mjtNum* I = sim.model()->body_inertia + 3 * sim.vehicle().ids().wheel_body[w];
    return I[1];  // about the axle (y)
  }
};

double D(double cc) { return ccToM3PerRad(cc); }

}  // namespace

// Thesis 2.6.3: motors at 75 cc, 150 Nm total on the motor shafts. Eq. 2.27 gives 62.83 bar ideal;
// the motor needs D dp = T_load + T_fric(dp), T_fric = T0 + K_TM dp (eq. 2.15 form, K_TM from
// eta_hm at the nominal point), so dp = (T_load + T0) / (D - K_TM).
// 2 %: the bound; the residue is the divider/line losses between pump and motor (none on
// the motor ports, where dp is measured) and the dynamometer's tanh smoothing (measured below).
TEST(HydroRig, PressureTorqueMatchesEq227WithFriction) {
  Rig r(rig("single_pump_divider", ""));
  const double i = r.p().get("hub.ratio"), eta = r.p().get("hub.efficiency");
  const double motorLoad = 75.0;                    // Nm per motor, 150 Nm total
  r.in.pump_cmd_pct = 50;
  r.run(4);
  r.in.front_load_Nm = motorLoad * i * eta;        // on the wheel: through the hub gear
  r.run(6);
  const double dpIdeal = 150.0 * 20 * kPi / (2 * 75.0);  // eq. 2.27, two motors, bar
  EXPECT_NEAR(dpIdeal, 62.83, 0.01);
  const double dp = 0.5 * (r.h().pressure_motor_left_bar + r.h().pressure_motor_right_bar) - r.h().pressure_b_bar;
  // The dynamometer slips at its capacity while the wheel turns: the motors carry all of it.
  ASSERT_GT(std::fabs(r.wheelSpeed(FL)), 1.0) << "the wheel must turn";
  const double tl = motorLoad;
  const double Dm = D(75), eta_hm = r.p().get("motor.hydromechanical_efficiency");
  const double pn = r.p().get("motor.nominal_pressure_bar") * 1e5, T0 = r.p().get("motor.friction_noload_Nm");
  const double Ktm = ((1 - eta_hm) * Dm * pn - T0) / pn;
  const double want = (tl + T0) / (Dm - Ktm) / 1e5;
  EXPECT_NEAR(dp / want, 1.0, 0.02) << "dp " << dp << " want " << want << " ideal " << dpIdeal;
  std::printf("[pressure-torque] ideal %.2f bar, friction-corrected %.2f bar, simulated %.2f bar (thesis Simscape 66.28)\n",
              dpIdeal, want, dp);
}

// Thesis 2.6.1: full stroke, 2200 rpm, minimum motor displacement, no load. Eq. 2.8 with the
// volumetric efficiencies at this operating point (leakage K dp from eq. 2.11 calibration):
// wheel speed = n_p V_p eta_vp eta_vm / (2 V_min) / i. 2 %: the bound.
TEST(HydroRig, MaximumSpeedIsPumpFlowOverMinimumDisplacement) {
  Rig r(rig("single_pump_divider", ""));
  r.in.pump_cmd_pct = 100;
  r.in.motor_cmd_pct = 0;
  r.run(8);
  const ParamSet& p = r.p();
  const double wp = r.sim.signals().engine_speed_rpm * kRadpsPerRpm * p.get("pump.pto_ratio");
  const double Dp = D(p.get("pump.max_displacement_cc")), Dmin = D(p.get("motor.min_displacement_cc"));
  const double dpP = (r.h().pressure_a_bar - r.h().pressure_b_bar) * 1e5;
  const double dpM = (r.h().pressure_motor_left_bar - r.h().pressure_b_bar) * 1e5;
  const double kp = (1 - p.get("pump.volumetric_efficiency")) * Dp * p.get("pump.nominal_speed_rpm") * kRadpsPerRpm /
                    (p.get("pump.nominal_pressure_bar") * 1e5);  // eq. 2.11
  const double etaVp = 1 - kp * dpP / (Dp * wp);
  const double Dmax = D(p.get("motor.max_displacement_cc"));
  const double km = (1 / p.get("motor.volumetric_efficiency") - 1) * Dmax * p.get("motor.nominal_speed_rpm") * kRadpsPerRpm /
                    (p.get("motor.nominal_pressure_bar") * 1e5);
  const double qm = Dp * wp * etaVp / 2;  // per motor
  const double etaVm = 1 - km * dpM / qm;
  const double want = Dp * wp * etaVp * etaVm / (2 * Dmin) / p.get("hub.ratio");
  for (int w : {FL, FR}) EXPECT_NEAR(r.wheelSpeed(w) / want, 1.0, 0.02) << w;
  std::printf("[max speed] wheel %.2f rpm, eq. 2.8 reference %.2f rpm (eta_vp %.4f, eta_vm %.4f), %.1f km/h at R=0.66 m\n",
              r.wheelSpeed(FL) * kRpmPerRadps, want * kRpmPerRadps, etaVp, etaVm, want * 0.66 * 3.6);
}

// Thesis 2.6.1: differential-lock valve. Equal loads: equal speeds (1 %, the bound; the
// circuit is symmetric, so any gap is numerical). One wheel at 20 % of the other's load:
// position 1 is a differential (the light wheel takes the flow, the loaded one stalls); position
// 2 keeps the speeds within the division error (3 %, docs/design.md 6) plus the leakage difference.
TEST(HydroRig, DifferentialLockPositions) {
  const double heavy = 75.0 * 30 * 0.96;
  {
    Rig r(rig("single_pump_divider", ""));
    r.in.pump_cmd_pct = 50;
    r.in.front_load_Nm = heavy;
    r.run(8);
    EXPECT_NEAR(r.wheelSpeed(FL) / r.wheelSpeed(FR), 1.0, 0.01);
  }
  double ratio[3], leakGap = 0;
  for (int pos : {1, 2}) {
    Rig r(rig("single_pump_divider", "<param name=\"divider.position_manual\" value=\"" + std::to_string(pos) + "\"/>"));
    r.in.pump_cmd_pct = 50;
    r.in.front_load_Nm = heavy;
    r.relief[FR] = 0.8;  // right wheel at 20 % of the left's load
    r.run(8);
    ratio[pos] = r.wheelSpeed(FR) / r.wheelSpeed(FL);
    if (pos == 2) {
      const double qr = r.h().divider_flow_right_lpm / r.h().divider_flow_left_lpm;
      EXPECT_NEAR(qr, 1.0, 0.03) << "divider flows";
      // The speeds differ further by the motors' leakage at their different pressures (K dp).
      const ParamSet& q = r.p();
      const double k = (1 / q.get("motor.volumetric_efficiency") - 1) * D(75) * q.get("motor.nominal_speed_rpm") *
                       kRadpsPerRpm / (q.get("motor.nominal_pressure_bar") * 1e5);
      leakGap = k * (r.h().pressure_motor_left_bar - r.h().pressure_motor_right_bar) * 1e5 /
                (r.h().divider_flow_left_lpm / 60000);
      std::printf("[diff lock] position 2: flow ratio %.4f, leakage gap %.4f\n", qr, leakGap);
    }
    std::printf("[diff lock] position %d: left %.2f rpm, right %.2f rpm\n", pos, r.wheelSpeed(FL) * kRpmPerRadps,
                r.wheelSpeed(FR) * kRpmPerRadps);
  }
  EXPECT_GT(std::fabs(ratio[1] - 1.0), 0.2) << "position 1 should let the wheels differ";
  EXPECT_NEAR(ratio[2], 1.0, 0.03 + std::fabs(leakGap)) << "position 2 should split the flow equally";
}

// Thesis 2.6.2: flushing. The shuttle stays centred while dp is under its shift pressure (no
// load) and opens under load, so the flushing flow rises with load to the orifice's ~6 L/min.
// Without the orifice the drain exceeds the charge pump, the low side collapses, the pump starves
// and the wheel speed drops. With it, the charge pump holds the low side >= 90 % of charge
// pressure (the bound).
TEST(HydroRig, FlushingFlowRisesWithLoadAndNeedsItsOrifice) {
  const double load = 75.0 * 30 * 0.96;
  double q[2], speed[2];
  for (int orifice : {1, 0}) {
    Rig r(rig("single_pump_divider", "<param name=\"flushing.orifice_enabled\" value=\"" + std::to_string(orifice) + "\"/>"));
    r.in.pump_cmd_pct = 50;
    r.run(5);
    const double qNoLoad = r.h().flushing_flow_lpm;
    r.in.front_load_Nm = load;
    r.run(5);
    q[orifice] = r.h().flushing_flow_lpm;
    speed[orifice] = r.wheelSpeed(FL);
    if (orifice) {
      EXPECT_LT(qNoLoad, 0.5) << "valve should stay centred without load";
      EXPECT_GT(q[1], qNoLoad + 3.0);
      EXPECT_NEAR(q[1], 6.0, 1.5) << "docs/design.md 6: ~6 L/min";
      EXPECT_GE(r.h().pressure_b_bar, 0.9 * r.p().get("charge.pressure_bar"));
    }
    std::printf("[flushing] orifice %d: no load %.2f L/min, loaded %.2f L/min, low side %.2f bar, wheel %.2f rpm\n",
                orifice, qNoLoad, q[orifice], r.h().pressure_b_bar, speed[orifice] * kRpmPerRadps);
  }
  EXPECT_GT(q[0], 3 * q[1]);
  EXPECT_LT(speed[0], 0.9 * speed[1]);
}

// Relief: motors held still (dynamometer at its limit), full stroke. The cross-port relief holds
// dp at its setting plus the override Q / k_v (eq. 3.22): within 2 % (the bound; the
// override is ~1 %). Its flow equals the pump's delivered flow minus what still goes to the
// motors (creep + leakage): 2 %.
TEST(HydroRig, ReliefHoldsSettingAndTakesPumpFlow) {
  Rig r(rig("single_pump_divider", ""));
  r.in.front_load_Nm = 1e5;
  r.in.pump_cmd_pct = 100;
  r.run(5);
  // Means over the last second: the 100 kNm dynamometer, applied on the last step's wheel speed
  // with its tanh smoothing, is stiffer than an explicit step can hold still, so the "held" wheels
  // chatter at a few rpm and the motors' flow swings +-20 L/min about zero (the instant sampled
  // depended on round-off). The relief and pump flows balance at every step; on the mean, the
  // motors take only their leakage.
  double dp = 0, relief = 0, pump = 0, toMotors = 0;
  const double dt = r.sim.model()->opt.timestep;
  const int n = static_cast<int>(std::lround(1.0 / dt));
  for (int i = 0; i < n; ++i) {
    r.run(dt);
    dp += (r.h().pressure_a_bar - r.h().pressure_b_bar) / n;
    relief += r.h().relief_flow_lpm / n;
    pump += r.h().pump_flow_lpm / n;
    toMotors += (r.h().divider_flow_left_lpm + r.h().divider_flow_right_lpm) / n;
  }
  EXPECT_NEAR(dp / r.p().get("relief.pressure_bar"), 1.0, 0.02) << dp;
  EXPECT_NEAR(relief / (pump - toMotors), 1.0, 0.02);
  EXPECT_GT(relief, 0.9 * pump);
  std::printf("[relief] mean over 1 s: dp %.1f bar (setting %.0f), relief %.2f L/min, pump delivered %.2f, to motors %.2f\n", dp,
              r.p().get("relief.pressure_bar"), relief, pump, toMotors);
}

// Dynamics: a small pump-displacement step rings at the hydraulic-inertia mode
//   w = sqrt(B Dm^2 / (V J)),  Dm = both motors [m^3/rad], J = both wheels reflected (J_w / i^2),
// V the high side. The torque path through friction (K_TM dp) and the hub (eta) scales one Dm:
// w^2 = B Dm (Dm - 2 K_TM) eta / (V J) (both corrections are in the model by design). 5 %: the
// issue's bound; the damping (leakage, divider) shifts the frequency by < 0.1 %.
TEST(HydroRig, PumpStepRingsAtHydraulicMode) {
  Rig r(rig("single_pump_divider",
            "<param name=\"pump.displacement_time_constant_s\" value=\"0.001\"/>"
            "<param name=\"pump.displacement_rate_per_s\" value=\"100\"/>"));
  r.in.pump_cmd_pct = 40;
  r.in.front_load_Nm = 1500;
  r.run(5);
  r.in.pump_cmd_pct = 44;
  const double dt = r.sim.model()->opt.timestep;
  std::vector<double> p;
  for (int k = 0; k < std::lround(1.0 / dt); ++k) {
    r.run(dt);
    p.push_back(r.h().pressure_motor_left_bar - r.h().pressure_b_bar);
  }
  const double mean = p.back();
  std::vector<double> up;  // upward zero crossings of p - final value
  for (size_t k = 1; k < p.size(); ++k)
    if (p[k - 1] < mean && p[k] >= mean) up.push_back((k - 1 + (mean - p[k - 1]) / (p[k] - p[k - 1])) * dt);
  ASSERT_GE(up.size(), 3u);
  const double period = (up[2] - up[0]) / 2;
  const ParamSet& q = r.p();
  const double Dm = 2 * D(75), i = q.get("hub.ratio"), eta = q.get("hub.efficiency");
  const double J = (r.wheelInertia(FL) + r.wheelInertia(FR)) / (i * i);
  const double pn = q.get("motor.nominal_pressure_bar") * 1e5;
  const double Ktm = ((1 - q.get("motor.hydromechanical_efficiency")) * D(75) * pn - q.get("motor.friction_noload_Nm")) / pn;
  const double B = q.get("fluid.bulk_modulus_Pa"), V = q.get("line.volume_m3");
  const double wIdeal = std::sqrt(B * Dm * Dm / (V * J));
  const double want = std::sqrt(B * Dm * (Dm - 2 * Ktm) * eta / (V * J));
  const double got = 2 * kPi / period;
  EXPECT_NEAR(got / want, 1.0, 0.05);
  std::printf("[dynamics] ringing %.2f rad/s, reference %.2f rad/s (ideal sqrt(B Dm^2/(V J)) = %.2f)\n", got, want, wIdeal);
}

// Power: over a run with load and speed changes, the pump shaft energy equals the motor shaft
// energy plus every loss (leakage, reliefs, charge relief, make-up, flushing, divider, friction)
// plus the energy stored in the compressed oil: 1 % (the bound; the ledger is exact to the
// Newton tolerance). Volume: per node, the integral of net inflow equals (V/B) dp: 1e-6 relative.
TEST(HydroRig, PowerAndVolumeBalanceOverARun) {
  Rig r(rig("single_pump_divider", ""));
  r.in.pump_cmd_pct = 60;
  r.run(3);
  r.in.front_load_Nm = 2000;
  r.run(3);
  r.in.pump_cmd_pct = 90;
  r.in.motor_cmd_pct = 40;
  r.run(3);
  const CircuitState s = r.state();
  const double* e = s.energy_J;
  const double losses = e[E_LEAKAGE] + e[E_RELIEF] + e[E_CHARGE_RELIEF] + e[E_MAKEUP] + e[E_FLUSHING] +
                        e[E_DIVIDER] + e[E_FRICTION];
  EXPECT_GT(e[E_MOTOR_SHAFT], 0.3 * e[E_PUMP_SHAFT]);
  EXPECT_NEAR((e[E_MOTOR_SHAFT] + losses + e[E_STORED] - e[E_CAVITATION]) / e[E_PUMP_SHAFT], 1.0, 0.01);
  std::printf("[power] pump %.1f kJ = motor %.1f + losses %.1f (leak %.1f relief %.2f charge relief %.1f makeup %.2f "
              "flushing %.2f divider %.1f friction %.1f) + stored %.3f kJ; hub %.1f kJ\n",
              e[E_PUMP_SHAFT] / 1e3, e[E_MOTOR_SHAFT] / 1e3, losses / 1e3, e[E_LEAKAGE] / 1e3, e[E_RELIEF] / 1e3,
              e[E_CHARGE_RELIEF] / 1e3, e[E_MAKEUP] / 1e3, e[E_FLUSHING] / 1e3, e[E_DIVIDER] / 1e3,
              e[E_FRICTION] / 1e3, e[E_STORED] / 1e3, e[E_HUB] / 1e3);
  double C[kMaxNodes];
  {
    Circuit c(Layout::SinglePumpDivider, CircuitParams::from(r.p()));
    for (int k = 0; k < kMaxNodes; ++k) C[k] = c.capacitance(k);
  }
  for (int k = 0; k < kMaxNodes; ++k) {
    const double stored = C[k] * (s.p[k] - s.p_start[k]);
    const double scale = std::max(std::fabs(stored), C[k] * 1e5);
    EXPECT_NEAR(s.net_inflow_m3[k], stored, 1e-6 * scale) << "node " << k;
  }
}
