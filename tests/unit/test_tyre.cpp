// Tyre-ground force model (src/tyre). Each test checks against an independent reference:
// the specified curve properties, analytic steady states of a single-wheel rig integrated here
// (explicit Euler at 2 ms, the host's scheme), rotation of the inputs, or c_rr*N*R.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.h"
#include "tyre/tyre_model.h"

namespace gs {
namespace {

const double kPi = std::acos(-1.0);

// Rig constants (from the brief: per-wheel share of the 16 t machine, front wheel inertia).
constexpr double kMassKg = 2700.0;
constexpr double kWheelInertiaKgm2 = 65.0;
constexpr double kGravity = 9.81;
constexpr double kDt = 0.002;  // the host's coarser step

// Tolerances, named with their reason.
constexpr double kCurveTol = 1e-6;        // brief: peak value exact within 1e-6
constexpr double kSteadySlipTol = 1e-4;   // fixed point of the discrete scheme is exact; residual
                                          // is the un-settled transient (e^-12)
constexpr double kSlideTol = 0.01;        // brief: mu_slide*N within 1 %
constexpr double kSteadinessTol = 0.01;   // brief: std/mean < 1 %
constexpr double kCreepTol_m = 1e-3;      // brief: < 1 mm per 10 s
constexpr double kRoundoffTol = 1e-9;     // same arithmetic up to rotation round-off

ParamSet loadParams() {
  ParamSet ps;
  ps.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/tyre.xml");
  ps.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/surfaces.xml");
  return ps;
}

TyreParams tyreParams() { return TyreParams::from(loadParams()); }

// Inverse of the rising branch of the curve by bisection: the slip where mu(s) = mu_target.
double slipOnCurve(const TyreParams& t, const SurfaceParams& s, double mu_target) {
  double lo = 0.0, hi = s.slip_peak;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (steadyTraction(t, s, mid) < mu_target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Single-wheel rig: body of mass M moving along x (the contact frame's e_x), one wheel of
// inertia J, radius R; explicit Euler like the host.
struct Rig {
  TyreModel tyre;
  double R;
  double x = 0, v = 0, omega = 0;
  TyreOutput last;
  Rig(const TyreParams& tp, const SurfaceParams& sp) : tyre(tp, sp), R(tp.rolling_radius_m) {}
  double transient_slip() const { return last.transient_slip_x; }
  // One step. drive: wheel torque; f_ext: external force on the body; drag: viscous drag on the
  // body; locked: wheel spin held at zero (brake as a joint lock).
  void step(double N, double drive_Nm, double f_ext_N, double drag_Ns_per_m, bool locked) {
    TyreInput in;
    in.normal_force_N = N;
    in.v_slip_x_mps = v - omega * R;
    in.v_hub_x_mps = v;
    in.omega_R_mps = omega * R;
    in.dt_s = kDt;
    last = tyre.step(in);
    const double a = (last.force_x_N + f_ext_N - drag_Ns_per_m * v) / kMassKg;
    const double alpha =
        (drive_Nm - last.force_x_N * R + last.rolling_moment_Nm) / kWheelInertiaKgm2;
    x += kDt * v;
    v += kDt * a;
    if (!locked) omega += kDt * alpha;
  }
};

// ---------------------------------------------------------------------------------------------
TEST(TyreParamsFile, LoadsTyreAndTenSurfaces) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  EXPECT_DOUBLE_EQ(t.rolling_radius_m, 0.66);
  // Caterpillar Performance Handbook traction factors (docs/design.md 6).
  const std::vector<std::pair<std::string, double>> cat = {
      {"concrete", 0.90},     {"dry_clay_loam", 0.55}, {"dry_sand", 0.20}, {"ice", 0.12},
      {"loose_gravel", 0.36}, {"packed_snow", 0.20},   {"quarry", 0.65},   {"rutted_clay", 0.40},
      {"wet_clay_loam", 0.45}, {"wet_sand", 0.40}};
  const auto names = SurfaceParams::names(ps);
  ASSERT_EQ(names.size(), cat.size());
  for (const auto& [name, mu] : cat) {
    const SurfaceParams s = SurfaceParams::from(ps, name);
    EXPECT_DOUBLE_EQ(s.mu, mu) << name;
    EXPECT_GE(s.rolling_resistance, 0.02) << name;  // Cat handbook range 2 .. 20 %
    EXPECT_LE(s.rolling_resistance, 0.20) << name;
  }
  EXPECT_LT(SurfaceParams::from(ps, "concrete").slip_peak,
            SurfaceParams::from(ps, "dry_clay_loam").slip_peak);  // firm ground peaks earlier
  EXPECT_THROW(SurfaceParams::from(ps, "lava"), std::out_of_range);
  EXPECT_THROW(SurfaceParams::custom(0.6, 0.03, 1.2, 0.9), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
TEST(TyreCurve, PeakExactMonotoneAndSlideAtFullSlip) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  for (const auto& name : SurfaceParams::names(ps)) {
    const SurfaceParams s = SurfaceParams::from(ps, name);
    const double mu_slide = s.slide_ratio * s.mu;
    EXPECT_NEAR(steadyTraction(t, s, s.slip_peak), s.mu, kCurveTol) << name;
    EXPECT_NEAR(steadyTraction(t, s, 1.0), mu_slide, kCurveTol) << name;
    EXPECT_NEAR(steadyTraction(t, s, 1.7), mu_slide, kCurveTol) << name;  // flat beyond 1
    EXPECT_EQ(steadyTraction(t, s, 0.0), 0.0) << name;
    EXPECT_DOUBLE_EQ(steadyTraction(t, s, -0.3), -steadyTraction(t, s, 0.3)) << name;  // odd
    // Initial slope a*mu/s_peak (finite difference; h small against s_peak, O(h) error).
    const double h = 1e-7;
    EXPECT_NEAR(steadyTraction(t, s, h) / h, t.initial_slope_ratio * s.mu / s.slip_peak,
                1e-4 * t.initial_slope_ratio * s.mu / s.slip_peak)
        << name;
    // Grid scan: strictly rising below the peak, non-increasing above, never above mu_peak,
    // continuous (no step: successive values differ by at most slope * spacing).
    const int n = 100000;
    double prev = 0.0, best = -1.0, best_s = -1.0;
    const double max_slope = t.initial_slope_ratio * s.mu / s.slip_peak;
    for (int i = 1; i <= n; ++i) {
      const double sl = double(i) / n;
      const double mu = steadyTraction(t, s, sl);
      if (sl < s.slip_peak) {
        EXPECT_GT(mu, prev) << name << " s=" << sl;
      }
      if (sl > s.slip_peak + 1.0 / n) {
        EXPECT_LE(mu, prev + 1e-15) << name << " s=" << sl;
      }
      EXPECT_LE(std::fabs(mu - prev), max_slope / n * (1 + 1e-9)) << name << " s=" << sl;
      EXPECT_LE(mu, s.mu + 1e-15) << name;
      if (mu > best) best = mu, best_s = sl;
      prev = mu;
    }
    EXPECT_NEAR(best_s, s.slip_peak, 1.0 / n) << name;
  }
}

// ---------------------------------------------------------------------------------------------
// At standstill (v_ref = 0) the deflection is the integral of the sliding velocity: a spring.
TEST(TyreStandstill, DeflectionIsIntegratedSlipDisplacement) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const SurfaceParams s = SurfaceParams::from(ps, "dry_clay_loam");
  TyreModel m(t, s);
  const double N = 25000, vs = -0.001;
  const int steps = 100;
  TyreOutput out;
  for (int i = 0; i < steps; ++i) out = m.step({N, vs, 0.0, 0.0, 0.0, kDt});
  const double u = -vs * steps * kDt;  // 2e-4 m
  EXPECT_NEAR(m.state().u_x_m, u, 1e-15);
  // Linear tread spring c*u plus tread damping d*du/dt = d*(-vs) (T6, T8: patch stuck).
  const double ref = t.tread_stiffness_N_per_m * u + t.low_speed_damping_Ns_per_m * (-vs);
  EXPECT_NEAR(out.force_x_N, ref, 1e-9 * ref);
  EXPECT_EQ(out.force_y_N, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Rig (1): constant drive torque below mu*N*R against a viscous drag; at steady state the
// traction equals (T - c_rr N R)/R and the slip must be the curve's slip for that traction.
TEST(TyreRig, ConstantTorqueGivesSlipOnTheCurve) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const double N = kMassKg * kGravity;
  const double v_target = 3.0;
  for (const std::string name : {"dry_clay_loam", "concrete", "ice"}) {
    const SurfaceParams s = SurfaceParams::from(ps, name);
    for (double frac : {0.3, 0.7, 0.95}) {
      const double F = frac * s.mu * N;
      const double T = F * t.rolling_radius_m + s.rolling_resistance * N * t.rolling_radius_m;
      Rig rig(t, s);
      // Settle for 12 body time constants M/b (drag b = F/v_target) plus 10 s.
      const double settle_s = 12.0 * kMassKg * v_target / F + 10.0;
      for (int i = 0; i < int(settle_s / kDt); ++i) rig.step(N, T, 0.0, F / v_target, false);
      const double slip = (rig.omega * rig.R - rig.v) / (rig.omega * rig.R);
      EXPECT_NEAR(slip, slipOnCurve(t, s, frac * s.mu), kSteadySlipTol) << name << " " << frac;
      EXPECT_NEAR(rig.last.force_x_N, F, 1e-4 * F) << name << " " << frac;
      EXPECT_NEAR(rig.last.slip_x, slip, 1e-6);  // logged slip is one step older
      EXPECT_NEAR(rig.v, v_target, 1e-3);
    }
  }
}

// Rig (2): wheel spinning at a constant 3 m/s slip velocity, body held: traction mu_slide*N,
// steady. Also at partial slip 0.75 (body 1 m/s, wheel 4 m/s): mu(0.75)*N.
TEST(TyreRig, SpinningWheelGivesSteadySlidingForce) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const double N = kMassKg * kGravity;
  for (const std::string name : {"dry_clay_loam", "concrete", "loose_gravel"}) {
    const SurfaceParams s = SurfaceParams::from(ps, name);
    struct Case { double v, wR, mu_ref; };
    for (const Case c : {Case{0.0, 3.0, s.slide_ratio * s.mu},
                         Case{1.0, 4.0, steadyTraction(t, s, 0.75)}}) {
      TyreModel m(t, s);
      double sum = 0, sum2 = 0;
      int n = 0;
      for (int i = 0; i < int(5.0 / kDt); ++i) {
        const TyreOutput o = m.step({N, c.v - c.wR, 0.0, c.v, c.wR, kDt});
        EXPECT_LE(std::hypot(o.force_x_N, o.force_y_N), s.mu * N * (1 + 1e-12));
        if (i * kDt >= 3.0) sum += o.force_x_N, sum2 += o.force_x_N * o.force_x_N, ++n;
      }
      const double mean = sum / n;
      const double sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
      EXPECT_NEAR(mean, c.mu_ref * N, kSlideTol * c.mu_ref * N) << name << " v=" << c.v;
      EXPECT_LT(sd / mean, kSteadinessTol) << name << " v=" << c.v;
    }
  }
}

// A drive torque twice the friction limit: the wheel spins up; traction never exceeds mu_peak*N.
TEST(TyreRig, TractionNeverExceedsPeak) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const double N = kMassKg * kGravity;
  for (const auto& name : SurfaceParams::names(ps)) {
    const SurfaceParams s = SurfaceParams::from(ps, name);
    Rig rig(t, s);
    double f_max = 0;
    for (int i = 0; i < int(3.0 / kDt); ++i) {
      rig.step(N, 2.0 * s.mu * N * rig.R, 0.0, 0.0, false);
      f_max = std::max(f_max, std::fabs(rig.last.force_x_N));
    }
    EXPECT_LE(f_max, s.mu * N * (1 + 1e-12)) << name;
    // The peak is reached on the way; sampled by 2 ms steps while the patch slip passes it at
    // ~0.3 per step (rim acceleration ~100 m/s^2), the top is hit within 5 % (measured: 3.1 %
    // on concrete, whose peak is the narrowest, s_p = 0.08).
    EXPECT_GT(f_max, 0.95 * s.mu * N) << name;
    EXPECT_GT(rig.omega * rig.R - rig.v, 1.0) << name;  // and the wheel spins
  }
}

// Rig (3): braked (locked) wheel on a 20 % grade at mu 0.6: the downhill force m g sin(theta)
// is held; after settling the displacement over 10 s is below 1 mm. From rest and from a
// 0.5 m/s downhill slide, on a soil-like and a firm 0.6 surface.
TEST(TyreRig, BrakedWheelHoldsOnTwentyPercentGrade) {
  const TyreParams t = tyreParams();
  const double theta = std::atan(0.20);
  const double N = kMassKg * kGravity * std::cos(theta);
  const double f_slope = -kMassKg * kGravity * std::sin(theta);  // 0.196 m g downhill (-x)
  for (const SurfaceParams s : {SurfaceParams::custom(0.6, 0.03, 0.15, 0.9),
                                SurfaceParams::custom(0.6, 0.02, 0.08, 0.95)}) {
    for (double v0 : {0.0, -0.5}) {
      Rig rig(t, s);
      rig.v = v0;
      for (int i = 0; i < int(5.0 / kDt); ++i) rig.step(N, 0.0, f_slope, 0.0, true);
      const double x0 = rig.x;
      for (int i = 0; i < int(10.0 / kDt); ++i) rig.step(N, 0.0, f_slope, 0.0, true);
      EXPECT_LT(std::fabs(rig.x - x0), kCreepTol_m) << "slip_peak " << s.slip_peak << " v0 " << v0;
      EXPECT_NEAR(rig.last.force_x_N, -f_slope, 1e-6 * -f_slope);  // static equilibrium
    }
  }
}

// Rig (4): above mu_peak*N the locked wheel slides (acceleration at least (F - mu_peak N)/M);
// just below it (0.97 mu_peak N, above mu_slide N), applied quasi-statically (1 s ramp, so the
// spring does not overshoot past the peak), the wheel holds.
TEST(TyreRig, ForceAbovePeakSlidesBelowHolds) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const SurfaceParams s = SurfaceParams::from(ps, "dry_clay_loam");
  const double N = kMassKg * kGravity;
  {
    const double F = 1.05 * s.mu * N;
    Rig rig(t, s);
    const double T = 2.0;
    for (int i = 0; i < int(T / kDt); ++i) {
      rig.step(N, 0.0, F, 0.0, true);
      EXPECT_LE(std::fabs(rig.last.force_x_N), s.mu * N * (1 + 1e-12));
    }
    const double a_min = (F - s.mu * N) / kMassKg;
    EXPECT_GT(rig.x, 0.5 * a_min * T * T);
    EXPECT_NEAR(rig.last.force_x_N, -s.slide_ratio * s.mu * N, kSlideTol * s.mu * N);
  }
  {
    const double F = 0.97 * s.mu * N;
    ASSERT_GT(F, s.slide_ratio * s.mu * N);
    Rig rig(t, s);
    for (int i = 0; i < int(5.0 / kDt); ++i) rig.step(N, 0.0, F * std::min(1.0, i * kDt), 0.0, true);
    const double x0 = rig.x;
    for (int i = 0; i < int(10.0 / kDt); ++i) rig.step(N, 0.0, F, 0.0, true);
    EXPECT_LT(std::fabs(rig.x - x0), kCreepTol_m);
  }
  {
    // The same load as a step: the spring overshoots, the wheel slides a little, stops, and
    // then must not walk back against the load (negative stiffness on the falling branch, T7).
    const double F = 0.97 * s.mu * N;
    Rig rig(t, s);
    for (int i = 0; i < int(5.0 / kDt); ++i) rig.step(N, 0.0, F, 0.0, true);
    const double x0 = rig.x;
    for (int i = 0; i < int(10.0 / kDt); ++i) rig.step(N, 0.0, F, 0.0, true);
    EXPECT_LT(std::fabs(rig.x - x0), kCreepTol_m);
    EXPECT_LE(std::fabs(rig.transient_slip()), s.slip_peak);  // at rest on the rising branch
  }
}

// ---------------------------------------------------------------------------------------------
// Heading independence: rotating the sliding-velocity vector in the contact plane rotates the
// force and keeps its magnitude, step by step (transient included); at full slide with slip at
// 45 deg the force is mu_slide*N, not mu/sqrt(2) (the pyramidal-cone failure, docs/design.md 7).
TEST(TyreHeading, RotatedSlipGivesRotatedForceOfSameMagnitude) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const SurfaceParams s = SurfaceParams::from(ps, "dry_clay_loam");
  const double N = 26000;
  const double c45 = std::cos(kPi / 4);
  const double vs_x = -0.3 * c45, vs_y = -0.3 * c45;  // combined slip at 45 deg
  for (double phi_deg : {30.0, 45.0, 90.0, 180.0, 251.0}) {
    const double c = std::cos(phi_deg * kPi / 180), sn = std::sin(phi_deg * kPi / 180);
    TyreModel a(t, s), b(t, s);
    for (int i = 0; i < 2000; ++i) {
      const double ramp = std::min(1.0, i / 500.0);  // slip velocity ramps in, then holds
      const TyreOutput oa = a.step({N, ramp * vs_x, ramp * vs_y, 1.0, 1.2, kDt});
      const TyreOutput ob = b.step({N, ramp * (c * vs_x - sn * vs_y),
                                    ramp * (sn * vs_x + c * vs_y), 1.0, 1.2, kDt});
      const double fa = std::hypot(oa.force_x_N, oa.force_y_N);
      EXPECT_NEAR(std::hypot(ob.force_x_N, ob.force_y_N), fa, kRoundoffTol * (fa + 1));
      EXPECT_NEAR(ob.force_x_N, c * oa.force_x_N - sn * oa.force_y_N, kRoundoffTol * (fa + 1));
      EXPECT_NEAR(ob.force_y_N, sn * oa.force_x_N + c * oa.force_y_N, kRoundoffTol * (fa + 1));
    }
  }
  // Full slide along 45 deg at standstill of the hub (sliding sideways-forward, v_ref small).
  TyreModel m(t, s);
  TyreOutput o;
  for (int i = 0; i < 2000; ++i) o = m.step({N, 2.0 * c45, 2.0 * c45, 0.0, 0.0, kDt});
  EXPECT_NEAR(std::hypot(o.force_x_N, o.force_y_N), s.slide_ratio * s.mu * N, 1e-9 * N);
  EXPECT_NEAR(o.force_x_N, o.force_y_N, 1e-9 * N);
  EXPECT_LT(o.force_x_N, 0.0);  // opposes the sliding velocity
}

// ---------------------------------------------------------------------------------------------
// Rolling resistance moment = c_rr*N*R opposing spin, proportional to each wheel's N; smooth
// through zero spin with a bounded slope (no chatter), zero on a locked wheel.
TEST(TyreRolling, MomentProportionalToLoadAndOpposesSpin) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const SurfaceParams s = SurfaceParams::from(ps, "rutted_clay");
  for (double N : {5000.0, 15000.0, 30000.0}) {
    for (double wR : {2.0, -2.0}) {
      TyreModel m(t, s);
      const TyreOutput o = m.step({N, 0.0, 0.0, wR, wR, kDt});
      const double ref = -std::copysign(s.rolling_resistance * N * t.rolling_radius_m, wR);
      EXPECT_NEAR(o.rolling_moment_Nm, ref, 1e-6 * std::fabs(ref)) << N << " " << wR;
    }
    TyreModel m(t, s);
    EXPECT_EQ(m.step({N, 0.0, 0.0, 0.0, 0.0, kDt}).rolling_moment_Nm, 0.0);
    // Slope through zero spin bounded by c_rr N R / v_rr (the smoothing), checked on a grid.
    const double slope_max =
        s.rolling_resistance * N * t.rolling_radius_m / t.rolling_resistance_smoothing_mps;
    double prev = 0;
    const double dv = 1e-3;
    for (int i = -500; i <= 500; ++i) {
      TyreModel mm(t, s);
      const double wR = i * dv;
      const double M = mm.step({N, 0.0, 0.0, wR, wR, kDt}).rolling_moment_Nm;
      if (i > -500) {
        EXPECT_LE(std::fabs(M - prev), slope_max * dv * (1 + 1e-9));
      }
      prev = M;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Explicit-stability numbers of README section 4 for every surface at 30 kN and 2 ms, and a
// dynamic check: a free wheel + body at standstill, kicked, rings down (concrete: stiffest).
TEST(TyreStability, StandstillSpringIsExplicitStableOnEverySurface) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const double N = 30000;
  const double m_wheel = kWheelInertiaKgm2 / (t.rolling_radius_m * t.rolling_radius_m);
  const double m_red = 1.0 / (1.0 / m_wheel + 1.0 / kMassKg);
  for (const auto& name : SurfaceParams::names(ps)) {
    const SurfaceParams s = SurfaceParams::from(ps, name);
    const double K = standstillStiffness(t, s, N);
    EXPECT_LT(std::sqrt(K / m_red) * kDt, 0.3) << name;
    EXPECT_LT(t.low_speed_damping_Ns_per_m * kDt / m_red, 0.5) << name;
    EXPECT_LT(s.rolling_resistance * N * t.rolling_radius_m * t.rolling_radius_m /
                  (t.rolling_resistance_smoothing_mps * kWheelInertiaKgm2) * kDt,
              0.5)
        << name;
  }
  const SurfaceParams s = SurfaceParams::from(ps, "concrete");
  Rig rig(t, s);
  rig.omega = 0.5;  // kick: 0.33 m/s at the rim
  double peak_late = 0;
  for (int i = 0; i < int(3.0 / kDt); ++i) {
    rig.step(N, 0.0, 0.0, 0.0, false);
    if (i * kDt > 2.0) peak_late = std::max(peak_late, std::fabs(rig.last.force_x_N));
  }
  EXPECT_LT(peak_late, 1e-3 * s.mu * N);  // rung down, not growing
  // Rolling without slip: the residual is the spring's rate while rolling resistance brings the
  // rig to rest (exponentially, ~1/s), well below any slip the logger resolves.
  EXPECT_LT(std::fabs(rig.v - rig.omega * rig.R), 1e-5);
}

// ---------------------------------------------------------------------------------------------
// Slip-step responses at v_ref = 1.25 m/s (the launch's wheel speed): from sliding (s = 0.5) to
// rolling (s = 0) the force falls fast while the patch slides (it follows the patch's sliding
// speed, not a relaxation length), the adhesive tail relaxes with sigma/v_ref; a small step
// 0 -> 0.02 rises with the adhesive lag sigma/v_ref. The deflection stays below mu_p N / c.
TEST(TyreTransient, SlidingRespondsFastSmallSlipLags) {
  const ParamSet ps = loadParams();
  const TyreParams t = TyreParams::from(ps);
  const SurfaceParams s = SurfaceParams::from(ps, "dry_clay_loam");
  const double N = kMassKg * kGravity, v = 1.25;
  const double c = t.tread_stiffness_N_per_m;
  const double sigma = relaxationLength(t, s, N);
  const double x_bound = 1.2 * s.mu * N / c;  // brief: 1.2 x the physical maximum
  auto in = [&](double slip) {  // wheel at v, hub at v(1 - slip): practical slip `slip`
    return TyreInput{N, -slip * v, 0.0, v * (1 - slip), v, kDt};
  };
  // (i) sliding -> rolling.
  TyreModel m(t, s);
  for (int i = 0; i < int(2.0 / kDt); ++i) m.step(in(0.5));
  const double f0 = m.step(in(0.5)).force_x_N;
  EXPECT_NEAR(f0, steadyTraction(t, s, 0.5) * N, 1e-6 * N);
  double t50 = -1, t10 = -1;
  for (int i = 1; i <= int(2.0 / kDt); ++i) {
    const double f = m.step(in(0.0)).force_x_N;
    EXPECT_LE(std::fabs(m.state().u_x_m), x_bound);
    if (t50 < 0 && f < 0.5 * f0) t50 = i * kDt;
    if (t10 < 0 && f < 0.1 * f0) t10 = i * kDt;
  }
  std::printf("sliding->rolling: t50 %.3f s, t10 %.3f s, sigma/v %.3f s, x_max %.4f m\n", t50,
              t10, sigma / v, s.mu * N / c);
  // Half the force is gone within 0.06 s (about 1/2 sigma/v: the patch slides the saturated
  // deflection off at ~s_p v); 10 % takes the adhesive tail, at most ln(10) sigma/v plus 10 %
  // (a first-order lag sigma/v alone). Old model (u up to 0.2 m): t50 0.82 s, t10 1.39 s.
  EXPECT_GT(t50, 0.0);
  EXPECT_LT(t50, 0.06);
  EXPECT_GT(t10, 0.0);
  EXPECT_LT(t10, 1.1 * std::log(10.0) * sigma / v);
  // (ii) rolling -> small slip 0.02: 63 % rise time.
  TyreModel k(t, s);
  const double f_ss = steadyTraction(t, s, 0.02) * N;
  double t63 = -1;
  for (int i = 1; i <= int(3.0 / kDt); ++i) {
    const double f = k.step(in(0.02)).force_x_N;
    if (t63 < 0 && f > (1 - std::exp(-1.0)) * f_ss) t63 = i * kDt;
  }
  std::printf("small step 0->0.02: t63 %.3f s (sigma/v %.3f s)\n", t63, sigma / v);
  // Adhesive range: a first-order lag sigma/v (T12) less the part the damper passes at once.
  EXPECT_GT(t63, 0.5 * sigma / v);
  EXPECT_LT(t63, 1.2 * sigma / v);
  // (iii) deflection bound at any slip, both directions, incl. the transient from rest.
  for (double slip : {0.05, 0.15, 0.3, 0.6, 1.0, -0.15, -1.0}) {
    TyreModel q(t, s);
    for (int i = 0; i < int(1.0 / kDt); ++i) {
      q.step(in(slip));
      EXPECT_LE(std::hypot(q.state().u_x_m, q.state().u_y_m), x_bound) << slip;
    }
  }
}

TEST(TyreModelInput, AirborneWheelHasNoForceAndRelaxes) {
  const ParamSet ps = loadParams();
  TyreModel m(TyreParams::from(ps), SurfaceParams::from(ps, "concrete"));
  m.step({20000, -0.01, 0.0, 0.0, 0.0, kDt});
  EXPECT_NE(m.state().u_x_m, 0.0);
  const TyreOutput o = m.step({0.0, -0.01, 0.0, 1.0, 1.01, kDt});
  EXPECT_EQ(o.force_x_N, 0.0);
  EXPECT_EQ(o.rolling_moment_Nm, 0.0);
  EXPECT_EQ(m.state().u_x_m, 0.0);
  EXPECT_THROW(m.step({20000, std::nan(""), 0.0, 0.0, 0.0, kDt}), std::invalid_argument);
  EXPECT_THROW(m.step({20000, 0.0, 0.0, 0.0, 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace gs
