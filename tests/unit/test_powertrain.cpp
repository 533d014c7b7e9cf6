// Powertrain unit tests: each checks a component against an independent reference (a thesis
// equation, a closed-form steady state, or a brute-force solution), with the tolerance explained.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <random>
#include <vector>

#include "core/input_error.h"
#include "core/params.h"
#include "powertrain/brake.h"
#include "powertrain/differential.h"
#include "powertrain/engine.h"
#include "powertrain/friction_element.h"
#include "powertrain/governor.h"
#include "powertrain/powertrain.h"
#include "powertrain/throttle.h"
#include "powertrain/transmission.h"
#include "core/units.h"

namespace gs {
namespace {

const ParamSet& defaults() {
  static const ParamSet ps = [] {
    ParamSet p;
    p.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/engine.xml");
    p.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/transmission.xml");
    return p;
  }();
  return ps;
}

constexpr double kDt = 0.002;  // the simulator's step

// Round-off only: exact formulas evaluated two ways agree to a few ulps of values ~1e3.
constexpr double kExactTol = 1e-9;

// ---------------------------------------------------------------- throttle, friction, curve

TEST(EngineThrottle, MatchesEq31) {
  const ThrottleParams p = ThrottleParams::from(defaults());
  for (double t : {0.0, 12.5, 30.0, 60.0, 100.0})
    EXPECT_NEAR(desiredEngineSpeedRpm(p, t), 14.0 * t + 800.0, kExactTol) << t;  // eq. 3.1
  EXPECT_NEAR(desiredEngineSpeedRpm(p, 130.0), 2200.0, kExactTol);  // pedal clamped to 100 %
  EXPECT_NEAR(desiredEngineSpeedRpm(p, -5.0), 800.0, kExactTol);
}

TEST(EngineFriction, MatchesEq33) {
  const Engine e(EngineParams::from(defaults()));
  for (double n : {800.0, 1500.0, 2200.0}) {
    const double eq33 = ((n - 800.0) / 350.0 + 7.0) * 12.0;  // thesis eq. 3.3
    EXPECT_NEAR(e.frictionTorqueNm(n * kRadpsPerRpm), eq33, kExactTol) << n;
  }
  EXPECT_NEAR(e.frictionTorqueNm(800 * kRadpsPerRpm), 84.0, kExactTol);
  EXPECT_NEAR(e.frictionTorqueNm(1500 * kRadpsPerRpm), 108.0, kExactTol);
  EXPECT_NEAR(e.frictionTorqueNm(2200 * kRadpsPerRpm), 132.0, kExactTol);
}

TEST(EngineFriction, FadesToZeroAtStandstillAndOpposesMotion) {
  const Engine e(EngineParams::from(defaults()));
  EXPECT_EQ(e.frictionTorqueNm(0.0), 0.0);
  const double w = 50 * kRadpsPerRpm;
  EXPECT_GT(e.frictionTorqueNm(w), 0.0);
  EXPECT_EQ(e.frictionTorqueNm(-w), -e.frictionTorqueNm(w));
  // Continuous where the fade ends (100 rpm): jump below 1e-6 Nm across +-1e-6 rpm.
  const double a = e.frictionTorqueNm((100 - 1e-6) * kRadpsPerRpm);
  const double b = e.frictionTorqueNm((100 + 1e-6) * kRadpsPerRpm);
  EXPECT_NEAR(a, b, 1e-6);
  // Monotone rise through the fade.
  double prev = 0;
  for (double n = 1; n <= 200; n += 1) {
    const double t = e.frictionTorqueNm(n * kRadpsPerRpm);
    EXPECT_GT(t, prev) << n;
    prev = t;
  }
}

TEST(EngineCurve, RatedPowerPeakTorqueAndDroop) {
  const ParamSet& ps = defaults();
  const Engine e(EngineParams::from(ps));
  auto net = [&](double rpm) {
    const double w = rpm * kRadpsPerRpm;
    return e.maxTorqueNm(w) - e.frictionTorqueNm(w);
  };
  // Net (brake) power at rated speed = engine.rated_power_W; 0.2 % covers the 1 Nm rounding of
  // the indicated-torque table.
  const double p_rated = ps.get("engine.rated_power_W");
  EXPECT_NEAR(net(2200) * 2200 * kRadpsPerRpm, p_rated, 2e-3 * p_rated);
  // Peak net torque 1.3 x rated torque at 1400 rpm (docs/design.md 6), 0.5 % for table rounding.
  const double t_rated = p_rated / (2200 * kRadpsPerRpm);
  EXPECT_NEAR(net(1400), 1.3 * t_rated, 5e-3 * 1.3 * t_rated);
  for (double n = 800; n <= 2200; n += 10) EXPECT_LE(net(n), net(1400) + 1e-9) << n;
  EXPECT_EQ(e.maxTorqueNm(2350 * kRadpsPerRpm), 0.0);
  EXPECT_EQ(e.maxTorqueNm(3000 * kRadpsPerRpm), 0.0);
}

// ---------------------------------------------------------------- implicit engine solve

TEST(EngineImplicit, SolverMatchesBisection) {
  // Reference: bisection of the same monotone residual to 1e-13 relative width.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 2000; ++k) {
    const double J = 1.2, dt = 0.002, w0 = 100 + 100 * u(rng), tc = 100 * u(rng);
    const double kp = 150 * (1 + u(rng)), kc = 300 * (1 + u(rng));
    const double tmax = 400 * (1.5 + u(rng)), cap = 2000 * (1 + u(rng));
    const ClampedAffine drive{kp * (w0 + 30 * u(rng)) + 400 * u(rng), -kp, 0, tmax};
    const ClampedAffine load{kc * (-w0 + 5 * u(rng)) + 1000 * u(rng), kc, -cap, cap};
    auto R = [&](double w) { return J * (w - w0) / dt - drive.at(w) + tc + load.at(w); };
    double lo = -1e4, hi = 1e4;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (lo + hi);
      (R(m) < 0 ? lo : hi) = m;
    }
    const double w = Engine::solveImplicit(J, w0, dt, tc, drive, load);
    EXPECT_NEAR(w, 0.5 * (lo + hi), 1e-9 * std::max(1.0, std::abs(w))) << k;
    // Its residual (slope >= J/dt = 600) vanishes to round-off of torques ~1e4 Nm.
    EXPECT_NEAR(R(w), 0.0, 1e-7) << k;
  }
}

// ---------------------------------------------------------------- governor

struct Trace {
  double final_rpm = 0, max_rpm = 0;
  bool torque_within_curve = true;
};

Trace runNeutral(double throttle_pct, double t_end_s, double start_rpm, double pump_Nm = 0) {
  Powertrain pt(PowertrainParams::from(defaults()));
  pt.reset(start_rpm);
  PowertrainInput in;
  in.dt_s = kDt;
  in.throttle_pct = throttle_pct;
  in.pump_load_torque_Nm = pump_Nm;
  Trace tr;
  tr.max_rpm = start_rpm;
  const int n = static_cast<int>(std::lround(t_end_s / kDt));
  for (int k = 0; k < n; ++k) {
    const double w_start = pt.engine().speedRadps();
    const PowertrainOutput o = pt.step(in);
    if (o.engine_torque_Nm > pt.engine().maxTorqueNm(w_start) + 1e-9 || o.engine_torque_Nm < 0)
      tr.torque_within_curve = false;
    tr.max_rpm = std::max(tr.max_rpm, o.engine_speed_rpm);
    tr.final_rpm = o.engine_speed_rpm;
  }
  return tr;
}

TEST(Governor, NeutralSteadySpeedIsEq31) {
  // The integral action leaves no steady error, so after 30 s (the slow closed-loop pole is
  // Ki/Kp = 0.53 1/s: e^-16 of the initial error remains) the speed equals eq. 3.1; 1 % as asked,
  // and 0.1 rpm to show it is the integrator and not a proportional droop.
  for (double thr : {30.0, 60.0}) {
    const double target = 800 + 14 * thr;
    const Trace tr = runNeutral(thr, 30.0, 800);
    EXPECT_NEAR(tr.final_rpm, target, 0.01 * target) << thr;
    EXPECT_NEAR(tr.final_rpm, target, 0.1) << thr;
    EXPECT_TRUE(tr.torque_within_curve);
  }
  // Also with a 200 Nm pump load: integral action absorbs it.
  const Trace tr = runNeutral(60, 30.0, 800, 200);
  EXPECT_NEAR(tr.final_rpm, 1640, 0.1);
}

TEST(Governor, AntiWindupBoundsOvershoot) {
  // Full-throttle step from idle: the P term alone asks 15 x 1400 = 21 kNm, so the output sits on
  // the torque curve for ~0.2 s. Without anti-windup the integrator would gather ~8 x 1400 x 0.2
  // / 2 = 1.1 kNm and overshoot (measured: 93 rpm with the anti-windup taken out); with it the
  // overshoot must stay below 0.5 % (11 rpm).
  const Trace tr = runNeutral(100, 10.0, 800);
  EXPECT_TRUE(tr.torque_within_curve);
  EXPECT_LE(tr.max_rpm, 2200 * 1.005);
  EXPECT_NEAR(tr.final_rpm, 2200, 1.0);

  // Same check with a load that holds the engine saturated for seconds: the engine in F3 lugs
  // against a heavy inertia, then the load is released; speed must not overshoot 0.5 %.
  Powertrain pt(PowertrainParams::from(defaults()));
  pt.reset(800, 3);
  const double i = pt.transmission().ratioOf(3);
  const double J_side = 4000;  // ~ half the reflected vehicle inertia on each side
  double wl = 800 * kRadpsPerRpm / i, wr = wl, max_rpm = 0;
  PowertrainInput in;
  in.dt_s = kDt;
  in.gear_cmd = 3;
  in.throttle_pct = 100;
  for (int k = 0; k < 10000; ++k) {
    const double w_start = pt.engine().speedRadps();
    in.sprocket_speed_left_radps = wl;
    in.sprocket_speed_right_radps = wr;
    const PowertrainOutput o = pt.step(in);
    ASSERT_LE(o.engine_torque_Nm, pt.engine().maxTorqueNm(w_start) + 1e-9);
    const double load = k < 2500 ? 12000.0 : 0.0;  // per side, saturates the engine for 5 s
    wl += kDt * (o.sprocket_torque_left_Nm - load) / J_side;
    wr += kDt * (o.sprocket_torque_right_Nm - load) / J_side;
    if (k >= 2500) max_rpm = std::max(max_rpm, o.engine_speed_rpm);
  }
  EXPECT_LE(max_rpm, 2200 * 1.005);
}

// ---------------------------------------------------------------- rigid load through the driveline

struct LoadRun {
  double wheel_speed = 0, out_torque = 0, gov_torque = 0, friction = 0, engine_rpm = 0;
  double torque_ripple = 0;  // peak-to-peak of the output torque over the last second
  bool finite = true;
};

// Engine in `gear` driving two ideal inertias (the sprockets), each J_side dw = T - load, stepped
// as MuJoCo does (explicit torque, semi-implicit Euler).
LoadRun runLoad(int gear, double throttle, double load_per_side, double J_side, double dt,
                double t_end) {
  Powertrain pt(PowertrainParams::from(defaults()));
  pt.reset(800, gear);
  const double i = pt.transmission().ratioOf(gear);
  double wl = 800 * kRadpsPerRpm / i, wr = wl;
  PowertrainInput in;
  in.dt_s = dt;
  in.gear_cmd = gear;
  in.throttle_pct = throttle;
  LoadRun r;
  const int n = static_cast<int>(std::lround(t_end / dt));
  const int n_last = static_cast<int>(std::lround(1.0 / dt));
  double tmin = 1e300, tmax = -1e300;
  for (int k = 0; k < n; ++k) {
    in.sprocket_speed_left_radps = wl;
    in.sprocket_speed_right_radps = wr;
    const PowertrainOutput o = pt.step(in);
    const double load = i > 0 ? load_per_side : -load_per_side;  // > 0 resists the motion
    wl += dt * (o.sprocket_torque_left_Nm - load) / J_side;
    wr += dt * (o.sprocket_torque_right_Nm - load) / J_side;
    if (!std::isfinite(wl) || !std::isfinite(o.engine_speed_rpm)) {
      r.finite = false;
      return r;
    }
    if (k >= n - n_last) {
      tmin = std::min(tmin, o.output_torque_Nm);
      tmax = std::max(tmax, o.output_torque_Nm);
    }
    r.wheel_speed = 0.5 * (wl + wr);
    r.out_torque = o.output_torque_Nm;
    r.gov_torque = o.engine_torque_Nm;
    r.friction = o.friction_torque_Nm;
    r.engine_rpm = o.engine_speed_rpm;
  }
  r.torque_ripple = tmax - tmin;
  return r;
}

TEST(PowertrainRigidLoad, F3SteadySpeedAndTorque) {
  // Throttle 60 % -> 1640 rpm. Load 6000 Nm per sprocket needs T_in = 12000/(47.6 x 0.88) =
  // 286 Nm at the clutch: governor ~399 Nm, inside the curve (830 Nm), so the integrator holds
  // 1640 rpm. Steady state (40 s, slow pole 0.53 1/s): wheel speed = w_e/i, and the output torque
  // equals i eta (T_gov - T_f) exactly; 1 % tolerance as asked (the residual is ~1e-6).
  const double eta = defaults().get("driveline.efficiency");
  const double i = defaults().vec("transmission.ratio_forward")[2];
  const LoadRun r = runLoad(3, 60, 6000, 2500, kDt, 40.0);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.engine_rpm, 1640, 0.01 * 1640);
  EXPECT_NEAR(r.wheel_speed, 1640 * kRadpsPerRpm / i, 0.01 * 1640 * kRadpsPerRpm / i);
  EXPECT_NEAR(r.out_torque, 12000, 0.01 * 12000);
  EXPECT_NEAR(r.out_torque, i * eta * (r.gov_torque - r.friction), 0.01 * r.out_torque);
  EXPECT_LT(r.gov_torque, 830);
}

TEST(PowertrainRigidLoad, StableInEveryGearWithLightWheels) {
  // Lightest sprocket inertia: the two chained tandem wheels, 65 + 75 kg m^2 per side. In every
  // gear and at 1 and 2 ms the coupled engine-driveline must settle: after 20 s (the governor's
  // slow pole, 0.53 1/s, has converged to e^-10) the output torque ripple over the last second is
  // below 0.1 % of the load (no sustained or growing oscillation; an explicit-unstable coupling,
  // e.g. C_out = 5e5 with C dt/J = 3.6, fails this by 1e5 Nm), and the steady torque equals the
  // load (two sprockets x 1500 Nm) within 1 %.
  for (double dt : {0.001, 0.002}) {
    for (int g : {-3, -2, -1, 1, 2, 3, 4, 5, 6}) {
      const LoadRun r = runLoad(g, 50, 1500, 140, dt, 20.0);
      ASSERT_TRUE(r.finite) << g << " " << dt;
      EXPECT_LT(r.torque_ripple, 1e-3 * 3000) << "gear " << g << " dt " << dt;
      EXPECT_NEAR(std::abs(r.out_torque), 3000, 30) << "gear " << g << " dt " << dt;
    }
  }
}

TEST(PowertrainRigidLoad, OverrunEngineBrakingUsesInverseEfficiency) {
  // Downhill: the load pushes the wheels forward with 3000 Nm per sprocket, throttle 0. The engine
  // overspeeds, the governor gives 0, and engine friction brakes: in steady state
  // T_out = i (T_gov - T_f) / eta (power flows from the wheels), which needs T_f = 6000 x 0.88 /
  // 47.6 = 110.9 Nm, i.e. eq. 3.3 at 800 + 350 (110.9/12 - 7) = 1585 rpm. The approach is slow
  // (friction slope 0.33 Nm s/rad x i^2/eta = 840 Nm s/rad against ~7700 kg m^2: tau = 9 s), so
  // run 150 s (e^-16). Tolerances: 1 rpm and 0.1 %.
  const double eta = defaults().get("driveline.efficiency");
  const double i = defaults().vec("transmission.ratio_forward")[2];
  const LoadRun r = runLoad(3, 0, -3000, 2500, kDt, 150.0);
  ASSERT_TRUE(r.finite);
  EXPECT_EQ(r.gov_torque, 0.0);
  EXPECT_NEAR(r.out_torque, -6000, 6);
  EXPECT_NEAR(r.out_torque, i * (r.gov_torque - r.friction) / eta, 1e-3 * 6000);
  const double tf = 6000 * eta / i;
  EXPECT_NEAR(r.engine_rpm, 800 + 350 * (tf / 12 - 7), 1.0);
}

TEST(PowertrainRigidLoad, HeldWheelsSlipTheClutchInsteadOfStalling) {
  // F1 at idle with the sprockets held still: the clutch (1800 Nm) is stronger than the engine
  // (644 Nm at idle), so without protection the engine would be dragged to a stall. The
  // anti-stall modulation lowers the capacity as the engine lugs down, so it settles inside the
  // anti-stall band with the clutch slipping at the torque the engine can give there.
  const ParamSet& ps = defaults();
  Powertrain pt(PowertrainParams::from(ps));
  pt.reset(800, 1);
  PowertrainInput in;
  in.gear_cmd = 1;
  PowertrainOutput o;
  for (int k = 0; k < 5000; ++k) o = pt.step(in);
  EXPECT_FALSE(o.engine_stalled);
  EXPECT_TRUE(o.clutch_slipping);
  EXPECT_GT(o.engine_speed_rpm, ps.get("clutch.antistall_low_rpm"));
  EXPECT_LT(o.engine_speed_rpm, ps.get("clutch.antistall_high_rpm"));
  // Equilibrium of the engine shaft: indicated torque = clutch torque + friction (1 Nm: the
  // governor integrator still creeping).
  EXPECT_NEAR(o.engine_torque_Nm, o.clutch_torque_Nm + o.friction_torque_Nm, 1.0);
}

TEST(PowertrainRigidLoad, EngineStallsAgainstHeldWheelsWithoutAntiStall) {
  // The same with the anti-stall band moved to 0 rpm: the engine is dragged below
  // engine.stall_speed_rpm, latches stalled and delivers no torque; friction holds it at rest.
  PowertrainParams p = PowertrainParams::from(defaults());
  p.clutch.antistall_low_rpm = 0;
  p.clutch.antistall_high_rpm = 1e-3;
  Powertrain pt(p);
  pt.reset(800, 1);
  PowertrainInput in;
  in.gear_cmd = 1;
  PowertrainOutput o;
  for (int k = 0; k < 5000; ++k) o = pt.step(in);
  EXPECT_TRUE(o.engine_stalled);
  EXPECT_EQ(o.engine_torque_Nm, 0.0);
  EXPECT_NEAR(o.engine_speed_rpm, 0.0, 1.0);
}

TEST(PowertrainRigidLoad, ReverseDrivesBackwards) {
  const LoadRun r = runLoad(-2, 40, 3000, 2500, kDt, 30.0);
  const double i = defaults().vec("transmission.ratio_reverse")[1];
  EXPECT_NEAR(r.wheel_speed, -(800 + 14 * 40) * kRadpsPerRpm / i, 1e-3);
  EXPECT_LT(r.out_torque, 0);
}

// ---------------------------------------------------------------- friction element

// A shaft of inertia J with an external torque, held to ground by the element, stepped like
// MuJoCo (semi-implicit Euler). Returns the angle history endpoints.
struct Shaft {
  double J, w = 0, q = 0;
};

TEST(ClutchFrictionElement, HoldsStaticLoadWithZeroDrift) {
  // Brake-sized element, load 7.4 kNm < capacity 15 kNm. After a 10 s settle (slowest decay rate
  // C/2J = 2.7 1/s for the 1882 kg m^2 case, so the 7 mrad transient is below 1e-11 rad), the
  // angle must not move by more than 1e-9 rad in the next 10 s: a spring holds a static load at
  // zero speed exactly. The static deflection L/K = 7.4 mrad is elastic, not creep.
  for (double J : {65.0, 140.0, 1882.0}) {  // wheel, chained pair, pair + vehicle share
    const BrakeParams bp = BrakeParams::from(defaults());
    FrictionElement fe(bp.stiffness_Nm_per_rad, bp.damping_Nms_per_rad);
    Shaft s{J};
    const double load = 7400, cap = 15000;
    double q_settled = 0;
    for (int k = 0; k < 10000; ++k) {
      const double t = -fe.step(s.w, cap, kDt);
      s.w += kDt * (load + t) / s.J;
      s.q += kDt * s.w;
      if (k == 4999) q_settled = s.q;
      ASSERT_FALSE(fe.slipping());
    }
    EXPECT_LT(std::abs(s.q - q_settled), 1e-9) << J;
    EXPECT_NEAR(s.q, load / bp.stiffness_Nm_per_rad, 1e-9) << J;
  }
}

TEST(ClutchFrictionElement, SlipsAtCapacity) {
  // Load 20 kNm > capacity 15 kNm: once the wind-up reaches the capacity (a few steps: the
  // spring-damper torque grows by ~K dt w per step) the element slips with |T| = capacity
  // exactly and stays slipping, and the shaft accelerates at exactly (L - cap)/J.
  FrictionElement fe(1e6, 1e4);
  Shaft s{65};
  const double load = 20000, cap = 15000;
  double w_1s = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = -fe.step(s.w, cap, kDt);
    if (k >= 20) {
      EXPECT_TRUE(fe.slipping()) << k;
      EXPECT_DOUBLE_EQ(t, -cap) << k;
    }
    s.w += kDt * (load + t) / s.J;
    if (k == 499) w_1s = s.w;
  }
  const double expect = (load - cap) / s.J * 4500 * kDt;  // gain over the last 9 s
  EXPECT_NEAR(s.w - w_1s, expect, 1e-9 * expect);
}

TEST(ClutchFrictionElement, StableAtOneAndTwoMilliseconds) {
  // Free oscillation of the lightest brake-wheel pair (65 kg m^2) from 10 rad/s, capacity not
  // binding: the energy 0.5 J w^2 + 0.5 K phi^2 must never grow by more than the one-step
  // discretization bound and must be gone after 1 s (< 1e-12 of the initial).
  const BrakeParams bp = BrakeParams::from(defaults());
  for (double dt : {0.001, 0.002}) {
    FrictionElement fe(bp.stiffness_Nm_per_rad, bp.damping_Nms_per_rad);
    Shaft s{65, 10.0};
    const double e0 = 0.5 * s.J * s.w * s.w;
    double peak_late = 0;
    const int n = static_cast<int>(std::lround(1.0 / dt));
    for (int k = 0; k < n; ++k) {
      const double t = -fe.step(s.w, 1e9, dt);
      s.w += dt * t / s.J;
      const double e = 0.5 * s.J * s.w * s.w +
                       0.5 * bp.stiffness_Nm_per_rad * fe.windupRad() * fe.windupRad();
      ASSERT_LT(e, 1.2 * e0) << dt;
      if (k > n / 2) peak_late = std::max(peak_late, e);
    }
    EXPECT_LT(peak_late, 1e-12 * e0) << dt;
  }
}

TEST(ClutchFrictionElement, ZeroCapacityTransmitsNothingAndReengagesSmoothly) {
  FrictionElement fe(1e6, 1e4);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(fe.step(3.0, 0.0, kDt), 0.0);
  // Re-engaging at the same relative speed starts from the torque continuity point.
  const double t = fe.step(3.0, 1e9, kDt);
  EXPECT_NEAR(t, 1e6 * 3.0 * kDt, 1e-9);  // one step of wind-up, no jump of C * dw
}

TEST(ClutchInching, FullInchingOpensTheDriveline) {
  Powertrain pt(PowertrainParams::from(defaults()));
  pt.reset(1500, 2);
  PowertrainInput in;
  in.gear_cmd = 2;
  in.throttle_pct = 50;
  in.inching_pct = 100;
  in.sprocket_speed_left_radps = in.sprocket_speed_right_radps = 0.0;
  for (int k = 0; k < 100; ++k) {
    const PowertrainOutput o = pt.step(in);
    EXPECT_EQ(o.sprocket_torque_left_Nm, 0.0);
    EXPECT_EQ(o.sprocket_torque_right_Nm, 0.0);
    EXPECT_TRUE(o.clutch_slipping);
  }
  // 75 % inching: once the engagement ramp is through, the clutch slips at a quarter of its
  // capacity on the engine side (wheels held; 450 Nm is within the engine's torque at 1500 rpm,
  // so the engine stays above the anti-stall band).
  in.inching_pct = 75;
  const double cap = 0.25 * defaults().get("clutch.capacity_Nm");
  PowertrainOutput o;
  const int steps = static_cast<int>(1.5 * defaults().get("clutch.engage_time_s") / kDt);
  for (int k = 0; k < steps; ++k) o = pt.step(in);
  EXPECT_TRUE(o.clutch_slipping);
  EXPECT_NEAR(std::abs(o.clutch_torque_Nm), cap, 1e-9);
}

// ---------------------------------------------------------------- transmission

TEST(Transmission, ShiftOpensForShiftTimeThenEngages) {
  const TransmissionParams tp = TransmissionParams::from(defaults());
  Transmission tr(tp);
  tr.reset(3);
  EXPECT_EQ(tr.engagedGear(), 3);
  const int open_steps = static_cast<int>(std::lround(tp.shift_time_s / kDt));  // 200
  int k = 0;
  for (; k < open_steps; ++k) {
    tr.update(4, kDt);
    EXPECT_EQ(tr.engagedGear(), 0) << k;
    EXPECT_TRUE(tr.shifting());
    EXPECT_EQ(tr.ratio(), 0.0);
  }
  tr.update(4, kDt);
  EXPECT_EQ(tr.engagedGear(), 4);
  EXPECT_FALSE(tr.shifting());
  EXPECT_DOUBLE_EQ(tr.ratio(), 31.3);
  // Neutral opens at once.
  tr.update(0, kDt);
  EXPECT_EQ(tr.engagedGear(), 0);
  EXPECT_FALSE(tr.shifting());
}

TEST(Transmission, RatiosAndReverseSign) {
  Transmission tr(TransmissionParams::from(defaults()));
  const double fwd[] = {121.6, 73.0, 47.6, 31.3, 21.1, 13.7};  // docs/design.md 6
  for (int g = 1; g <= 6; ++g) EXPECT_DOUBLE_EQ(tr.ratioOf(g), fwd[g - 1]);
  EXPECT_DOUBLE_EQ(tr.ratioOf(-1), -121.6);  // R1 = F1
  EXPECT_DOUBLE_EQ(tr.ratioOf(-2), -47.6);   // R2 = F3
  EXPECT_DOUBLE_EQ(tr.ratioOf(-3), -21.1);   // R3 = F5
  EXPECT_EQ(tr.ratioOf(0), 0.0);
  EXPECT_THROW(tr.ratioOf(7), std::invalid_argument);
  EXPECT_THROW(tr.ratioOf(-4), std::invalid_argument);
}

TEST(Transmission, EfficiencyFollowsPowerFlow) {
  const TransmissionParams tp = TransmissionParams::from(defaults());
  Transmission tr(tp);
  EXPECT_DOUBLE_EQ(tr.inputTorqueFactor(1e5), 1.0 / tp.efficiency);  // T_out = i eta T_in
  EXPECT_DOUBLE_EQ(tr.inputTorqueFactor(-1e5), tp.efficiency);       // T_out = i T_in / eta
  EXPECT_DOUBLE_EQ(tr.inputTorqueFactor(0), 0.5 * (tp.efficiency + 1 / tp.efficiency));
}

TEST(Transmission, NeutralAndShiftGiveZeroTorque) {
  Powertrain pt(PowertrainParams::from(defaults()));
  pt.reset(1500, 0);
  PowertrainInput in;
  in.throttle_pct = 80;
  in.sprocket_speed_left_radps = 2.0;
  in.sprocket_speed_right_radps = 1.0;
  for (int k = 0; k < 100; ++k) {
    const PowertrainOutput o = pt.step(in);
    EXPECT_EQ(o.sprocket_torque_left_Nm, 0.0);
    EXPECT_EQ(o.sprocket_torque_right_Nm, 0.0);
    EXPECT_EQ(o.ratio, 0.0);
    EXPECT_EQ(o.clutch_torque_Nm, 0.0);
  }
  in.gear_cmd = 2;  // shift from neutral: open for 0.4 s
  for (int k = 0; k < 200; ++k) {
    const PowertrainOutput o = pt.step(in);
    EXPECT_TRUE(o.shifting);
    EXPECT_EQ(o.gear_engaged, 0);
    EXPECT_EQ(o.sprocket_torque_left_Nm + o.sprocket_torque_right_Nm, 0.0);
  }
  const PowertrainOutput o = pt.step(in);
  EXPECT_EQ(o.gear_engaged, 2);
  EXPECT_DOUBLE_EQ(o.ratio, 73.0);
  EXPECT_NE(o.sprocket_torque_left_Nm, 0.0);
}

// ---------------------------------------------------------------- differential

TEST(Differential, OpenSplitsTorqueEquallyWhateverTheSpeeds) {
  Differential d(DifferentialParams::from(defaults()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int k = 0; k < 1000; ++k) {
    const double t = 1000 * u(rng);
    const SprocketTorques s = d.split(t, u(rng), u(rng), false, kDt);
    EXPECT_EQ(s.left_Nm, 0.5 * t);
    EXPECT_EQ(s.right_Nm, 0.5 * t);
  }
  EXPECT_DOUBLE_EQ(Differential::outputSpeed(3.0, 1.0), 2.0);
}

TEST(Differential, LockKeepsSprocketsTogether) {
  // Output torque 10 kNm; the left sprocket is free, the right one carries 4 kNm: open, the left
  // one runs away; locked, the relative speed dies out and the relative angle settles at the
  // elastic value, drifting < 1e-9 rad over the last 5 s.
  const DifferentialParams dp = DifferentialParams::from(defaults());
  for (bool locked : {false, true}) {
    Differential d(dp);
    double wl = 0, wr = 0, ql = 0, qr = 0, rel_mid = 0;
    const double J = 140, t_out = 10000, load_r = 4000;
    for (int k = 0; k < 5000; ++k) {
      const SprocketTorques s = d.split(t_out, wl, wr, locked, kDt);
      wl += kDt * s.left_Nm / J;
      wr += kDt * (s.right_Nm - load_r) / J;
      ql += kDt * wl;
      qr += kDt * wr;
      if (k == 2499) rel_mid = ql - qr;
    }
    if (locked) {
      EXPECT_LT(std::abs(wl - wr), 1e-9);
      EXPECT_LT(std::abs((ql - qr) - rel_mid), 1e-9);
      // Lock torque: each side then accelerates equally: T_lock = load_r / 2.
      EXPECT_NEAR(d.lockTorqueNm(), 0.5 * load_r, 1e-6);
      EXPECT_FALSE(d.lockSlipping());
    } else {
      EXPECT_NEAR(wl - wr, load_r / J * 10.0, 1e-6);  // open: speeds drift apart
    }
  }
}

// ---------------------------------------------------------------- service brake

TEST(BrakeService, HoldsTheMachineOnA30PercentGradeWithoutCreep) {
  // 16 t on a 30 % grade, 4 braked wheels, r = 0.66 m: 7.4 kNm per wheel. Wheel + chained
  // partner + a quarter of the vehicle's translational inertia: 140 + 16000 x 0.66^2 / 4.
  // After a 10 s settle (decay C/2J = 2.7 1/s), creep at the tyre must be < 1 mm in 10 s; we
  // require 1e-9 rad (0.7 nm), i.e. none beyond round-off.
  const BrakeParams bp = BrakeParams::from(defaults());
  ServiceBrake b(bp);
  const double r = 0.66, m = 16000, g = 9.81;
  const double load = m * g * std::sin(std::atan(0.3)) * r / 4;
  Shaft s{140 + m * r * r / 4};
  double q_settled = 0;
  for (int k = 0; k < 10000; ++k) {
    s.w += kDt * (load + b.torque(s.w, 100, kDt)) / s.J;
    s.q += kDt * s.w;
    if (k == 4999) q_settled = s.q;
  }
  EXPECT_FALSE(b.slipping());
  EXPECT_LT(std::abs(s.q - q_settled) * r, 1e-3);
  EXPECT_LT(std::abs(s.q - q_settled), 1e-9);
  EXPECT_GE(b.capacityNm(100), 2 * 7400 - 1e-9);
  EXPECT_DOUBLE_EQ(b.capacityNm(40), 0.4 * bp.max_torque_per_wheel_Nm);
}

TEST(BrakeService, ReleasedBrakeGivesNoTorque) {
  ServiceBrake b(BrakeParams::from(defaults()));
  for (int k = 0; k < 10; ++k) EXPECT_EQ(b.torque(5.0, 0.0, kDt), 0.0);
  // Applied on a spinning wheel: the torque opposes the motion and reaches the full capacity
  // within two steps (the released element winds up by K dt w = 1e4 Nm per step).
  EXPECT_LT(b.torque(5.0, 100.0, kDt), 0.0);
  EXPECT_DOUBLE_EQ(b.torque(5.0, 100.0, kDt), -15000.0);
  EXPECT_TRUE(b.slipping());
}

// ---------------------------------------------------------------- parameters

TEST(PowertrainParamsTest, TablesMustMatchGearCount) {
  EXPECT_NO_THROW(PowertrainParams::from(defaults()));
  // A governor table with fewer entries than neutral + forward gears is bad input, reported at
  // the parameter's file and line.
  std::ifstream f(std::string(GRADER_SIM_MODELS_DIR) + "/params/engine.xml");
  std::stringstream text;
  text << f.rdbuf();
  std::string xml = text.str();
  const std::string full = "value=\"15 15 15 15 15 15 15\"";
  ASSERT_NE(xml.find(full), std::string::npos);
  xml.replace(xml.find(full), full.size(), "value=\"15 15 15\"");
  const std::string path = ::testing::TempDir() + "engine_short_table.xml";
  std::ofstream(path) << xml;
  ParamSet ps;
  ps.loadFile(path);
  ps.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/transmission.xml");
  try {
    PowertrainParams::from(ps);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("governor.kp_Nm_per_rpm needs 7 values (got 3)"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs
