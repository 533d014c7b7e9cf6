// Hydrostatic circuit components alone (no MuJoCo): each against a closed form or the thesis
// equation it implements.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "core/params.h"
#include "hydrostatic/circuit.h"
#include "hydrostatic/hydro_units.h"

namespace gs::hyd {
namespace {

const ParamSet& defaults() {
  static const ParamSet ps = [] {
    ParamSet p;
    p.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/hydraulics.xml");
    return p;
  }();
  return ps;
}

TEST(HydroOrifice, TurbulentAndLaminarLimits) {
  const FluidParams f = FluidParams::from(defaults());
  const Orifice o(f, Orifice::areaFromDiameter(1.6e-3));
  // Far above p_crit: q = Cd S sqrt(2 dp / rho) (eq. 2.20 turbulent limit); 1e-3: (pc/dp)^2 terms.
  const double dp = 20e5;
  const double turb = f.discharge_coefficient * o.area() * std::sqrt(2 * dp / f.density_kgm3);
  EXPECT_NEAR(o.flow(dp).v / turb, 1.0, 1e-3);
  // ~6 L/min at charge pressure (docs/design.md 6 sizing of the flushing orifice): 10 %.
  EXPECT_NEAR(o.flow(22e5).v * kLpmPerM3ps, 6.0, 0.6);
  // Far below p_crit: linear in dp, odd.
  const double tiny = 1e-3 * o.criticalPressurePa();
  EXPECT_NEAR(o.flow(2 * tiny).v / o.flow(tiny).v, 2.0, 1e-5);  // (dp/pc)^2 / 4 terms
  EXPECT_DOUBLE_EQ(o.flow(-dp).v, -o.flow(dp).v);
  // Slope against a central difference: 1e-6.
  const double h = 1.0;
  EXPECT_NEAR(o.flow(dp).dv, (o.flow(dp + h).v - o.flow(dp - h).v) / (2 * h), 1e-6 * o.flow(dp).dv);
}

TEST(HydroValves, ReliefIsEq322AboveSetting) {
  const ReliefValve r(420e5, lpmPerBarToSI(30), 0.2e5);
  // 10 bar above the setting: k (p - p_set), 1e-6 (softplus tail e^-50).
  EXPECT_NEAR(r.flow(430e5).v, lpmPerBarToSI(30) * 10e5, 1e-6 * lpmPerBarToSI(30) * 10e5);
  EXPECT_LT(r.flow(410e5).v, 1e-20);
}

TEST(HydroPump, CalibrationReproducesStatedEfficiencies) {
  const VariablePump pump(VariablePumpParams::from(defaults()));
  const auto& p = pump.params();
  const double D = p.max_displacement_m3_per_rad, w = p.nominal_speed_radps, dp = p.nominal_pressure_Pa;
  // Nominal point, low side at 0: leakage K_int dp + K_ext dp = (1 - eta_v) D w (eq. 2.11); 1e-12.
  const double leak = (pump.internalLeakCoeff() + pump.externalLeakCoeff()) * dp;
  EXPECT_NEAR(1 - leak / (D * w), p.volumetric_efficiency, 1e-12);
  // eta_hm = T_ideal / (T_ideal + T_fric) at full stroke (eq. 2.13, 2.15); tanh(4 w/w_th) = 1.
  const double ti = D * dp, tf = pump.frictionTorque(1.0, dp, w);
  EXPECT_NEAR(ti / (ti + tf), p.hydromechanical_efficiency, 1e-9);
}

// pump.fill_zero_bar at its declared maximum (50) with the default fill_full_bar (3) reversed the
// filling curve: a pump that never fills. Refused, at the user's line (issue 26).
TEST(HydroPump, ReversedFillingEdgesAreRefusedAtTheUsersLine) {
  ParamSet ps = defaults();
  ps.set("pump.fill_zero_bar", "50", "user.xml", 3);
  try {
    VariablePumpParams::from(ps);
    ADD_FAILURE() << "fill_zero above fill_full accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("user.xml:3: parameter pump.fill_zero_bar must be below pump.fill_full_bar", 0), 0u)
        << e.what();
  }
  ps = defaults();
  ps.set("pump.fill_full_bar", "-1", "user.xml", 4);
  EXPECT_THROW(VariablePumpParams::from(ps), InputError);
}

TEST(HydroPump, SolenoidDeadBandAndLag) {
  const VariablePump pump(VariablePumpParams::from(defaults()));
  const auto& p = pump.params();
  EXPECT_EQ(pump.strokeForCurrent(0.9 * p.solenoid_start_mA), 0.0);  // Fig 2.7 dead band
  EXPECT_DOUBLE_EQ(pump.strokeForCurrent(-p.solenoid_end_mA), -1.0);
  EXPECT_NEAR(pump.strokeForCurrent(pump.currentForStroke(0.37)), 0.37, 1e-12);
  // First-order lag: after one time constant (rate limit not binding for a small step) 1 - 1/e.
  double x = 0;
  const double dt = 1e-4, target = 0.05;
  for (double t = 0; t < p.time_constant_s - 1e-12; t += dt) x = pump.advanceStroke(x, target, dt);
  EXPECT_NEAR(x / target, 1 - std::exp(-1.0), 1e-3);
  // Rate limit: a full step takes 1 / rate seconds at least.
  x = 0;
  for (int k = 0; k < 10; ++k) x = pump.advanceStroke(x, 1.0, 0.01);
  EXPECT_NEAR(x, 10 * 0.01 * p.rate_per_s, 1e-12);
}

TEST(HydroMotor, Eq227AndCalibration) {
  const WheelMotor m(WheelMotorParams::from(defaults()));
  const auto& p = m.params();
  // eq. 2.27: T = V dp / (20 pi) [Nm, cc, bar]: 75 cc at 20 pi bar (62.83) -> 75 Nm; round-off.
  EXPECT_NEAR(ccToM3PerRad(75) * 20 * kPi * 1e5, 75.0, 1e-9);
  const double D = p.max_displacement_m3_per_rad, dp = p.nominal_pressure_Pa, w = p.nominal_speed_radps;
  const double tf = m.friction(D, dp, w).t;
  EXPECT_NEAR((D * dp - tf) / (D * dp), p.hydromechanical_efficiency, 1e-9);
  const double leak = (m.internalLeakCoeff() + m.externalLeakCoeff()) * dp;
  EXPECT_NEAR(D * w / (D * w + leak), p.volumetric_efficiency, 1e-12);
}

TEST(HydroDivider, CurveInverseAndDivisionError) {
  const DividerValve v(DividerValveParams::from(defaults()), FluidParams::from(defaults()));
  const double q = 120 * kM3psPerLpm;
  EXPECT_NEAR(v.curveFlow(v.curveLoss(q)).v / q, 1.0, 1e-12);  // eq. 4.12 inverted exactly
  // Position 2 with any branch pressure difference: split error <= division_error (<= 3 %).
  for (double dpb : {0.0, 50e5, 300e5, -300e5}) {
    const double pl = 100e5 + dpb / 2, pr = 100e5 - dpb / 2;
    const DividerFlows f = v.flows(2, std::max(pl, pr) + 10e5, pl, pr);
    EXPECT_NEAR(f.q[0] + f.q[1] + f.q[2], 0.0, 1e-15);  // conserves volume
    EXPECT_LE(std::fabs(f.q[1] / f.q[2] - 1), 2 * v.params().division_error / (1 - v.params().division_error) + 1e-12);
    EXPECT_GT(f.q[1], 0);
  }
  // Jacobian against central differences (position 2 and 1): 1e-5 relative.
  for (int pos : {1, 2}) {
    const double x[3] = {130e5, 100e5, 60e5};
    const DividerFlows f = v.flows(pos, x[0], x[1], x[2]);
    for (int j = 0; j < 3; ++j) {
      double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
      xp[j] += 10;
      xm[j] -= 10;
      const DividerFlows a = v.flows(pos, xp[0], xp[1], xp[2]), b = v.flows(pos, xm[0], xm[1], xm[2]);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(f.dq[i][j], (a.q[i] - b.q[i]) / 20, 1e-5 * std::fabs(f.dq[i][i]) + 1e-18) << pos << i << j;
    }
  }
}

TEST(HydroFlushing, ShuttleFollowsEq223) {
  const FlushingValve v(FlushingValveParams::from(defaults()), FluidParams::from(defaults()));
  EXPECT_EQ(v.target(5e5), 0.0);
  EXPECT_EQ(v.target(50e5), 1.0);
  EXPECT_EQ(v.target(-50e5), -1.0);
  const double tau = defaults().get("flushing.time_constant_s");
  EXPECT_NEAR(v.advance(0, 50e5, tau), 1 - std::exp(-1.0), 1e-12);
  EXPECT_EQ(v.drainA(1.0, 22e5).v, 0.0);  // s > 0 drains B only
  EXPECT_GT(v.drainB(1.0, 22e5).v, 0.0);
}

// The circuit alone with the motors locked to a fixed wheel speed: the implicit solve settles at
// the flow balance. Pump delivered flow = motor flow + motor leakage (A side; the flushing and
// make-up act on the B side); 1e-6 at steady state. Also stable at dt = 10 ms (implicit).
TEST(HydroCircuit, StandAloneSteadyFlowBalance) {
  const Circuit c(Layout::SinglePumpDivider, CircuitParams::from(defaults()));
  for (double dt : {0.002, 0.01}) {
    CircuitState s{};
    DriveCommand cmd;
    cmd.pump_current_mA[0] = c.pump().currentForStroke(0.5);
    cmd.direction = 1;
    cmd.clutch_valve = true;
    CircuitInput in;
    in.dt_s = dt;
    in.pump_speed_radps = 2200 * kRadpsPerRpm;
    // wheel speed slightly below the kinematic one, so the pump pressurises the A side
    const double D = c.pump().displacement(0.5), Dm = c.motor().params().max_displacement_m3_per_rad;
    in.wheel_speed_radps[0] = in.wheel_speed_radps[1] = 0.97 * D * in.pump_speed_radps / (2 * Dm) / c.hub().ratio();
    CircuitReport r;
    for (int k = 0; k < std::lround(5.0 / dt); ++k) r = c.step(s, cmd, in);
    ASSERT_TRUE(r.locked[0] && r.locked[1]);
    const double toMotors = r.divider_flow[0] + r.divider_flow[1];
    EXPECT_NEAR(r.pump_flow_m3ps / (toMotors + r.relief_flow), 1.0, 1e-6) << dt;
    EXPECT_GT(r.p_high_Pa, 40e5);  // the 3 % flow surplus is taken up by leakage
    EXPECT_LE(r.newton_iterations, 4);
  }
}


// Hub clutch (sec. 2.3.3): capacity 0 up to the release pressure, linear to full at the engage
// pressure (hub.* in hydraulics.xml); engaged on motors turning slower than the wheels, it slips
// at its capacity, pulls the rotor up, and sticks at synchronism without driving the rotor past
// the wheel's speed (no overshoot, so the wheel never gets the rotor's momentum back as a jolt).
TEST(HydroHubClutch, CapacityFromPressureSlipAndStickAtSynchronism) {
  const ParamSet ps = defaults();
  const Circuit c(Layout::SinglePumpDivider, CircuitParams::from(ps));
  const double cap = ps.get("hub.clutch_capacity_Nm"), pe = ps.get("hub.clutch_engage_pressure_bar") * 1e5,
               pr = ps.get("hub.clutch_release_pressure_bar") * 1e5;
  EXPECT_EQ(c.hub().clutchCapacityNm(pr), 0.0);
  EXPECT_NEAR(c.hub().clutchCapacityNm(0.5 * (pr + pe)), 0.5 * cap, 1e-9 * cap);
  EXPECT_EQ(c.hub().clutchCapacityNm(pe), cap);
  EXPECT_EQ(c.hub().clutchCapacityNm(2 * pe), cap);

  // Pump at zero, wheels turning, the clutch valve opened onto motors at rest.
  CircuitState s{};
  DriveCommand cmd;
  cmd.direction = 1;
  cmd.clutch_valve = true;
  CircuitInput in;
  in.dt_s = 0.002;
  in.pump_speed_radps = 2200 * kRadpsPerRpm;
  in.wheel_speed_radps[0] = in.wheel_speed_radps[1] = 5.0;  // 150 rad/s at the motors
  const double wl = 5.0 * c.hub().ratio();
  bool slipped = false, locked = false;
  for (int k = 0; k < 1000 && !locked; ++k) {
    const CircuitReport r = c.step(s, cmd, in);
    ASSERT_LE(s.motor_speed[0], wl + 1e-9) << k;  // never past synchronism
    if (!r.locked[0] && r.clutch_Pa > pr) {
      slipped = true;
      // slipping: the wheel carries the clutch's capacity at this pressure (wheel side), braking
      EXPECT_NEAR(r.wheel_torque_Nm[0], -c.hub().clutchCapacityNm(r.clutch_Pa), 1e-6 * cap) << k;
    }
    locked = r.locked[0];
  }
  EXPECT_TRUE(slipped);
  ASSERT_TRUE(locked);
  EXPECT_EQ(s.motor_speed[0], wl);
}

}  // namespace
}  // namespace gs::hyd
