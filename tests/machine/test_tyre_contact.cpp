// Tyre-ground contact on the whole machine (issue: trustworthy tyre contact, (a)-(f)).
#include <algorithm>
#include <cmath>
#include <map>

#include "../common/harness.h"

using namespace gs;
using namespace gs::test;

namespace {

std::string slopeScenario(double grade, double heading, double mu) {
  return "<scenario name=\"hold\" duration=\"20\"><terrain type=\"slope\" grade_percent=\"" + std::to_string(grade) +
         "\" friction=\"" + std::to_string(mu) + "\" rolling_resistance=\"0.02\"/><initial heading_deg=\"" +
         std::to_string(heading) + "\"/><schedule><at t=\"0\" gear=\"0\" brake=\"100\"/></schedule></scenario>";
}

// Displacement of the tandem centre from t0 to t1 on a braked slope [m].
double creep(double grade, double heading, double mu, double t0, double t1) {
  Simulation sim(scenario("hold", slopeScenario(grade, heading, mu)), GRADER_SIM_MODELS_DIR);
  sim.settle();
  double x0[3] = {0, 0, 0};
  while (sim.time() < t1) {
    sim.step();
    if (std::fabs(sim.time() - t0) < 1e-9) {
      x0[0] = sim.signals().x_m; x0[1] = sim.signals().y_m; x0[2] = sim.signals().z_m;
    }
  }
  const Signals& s = sim.signals();
  return std::sqrt(std::pow(s.x_m - x0[0], 2) + std::pow(s.y_m - x0[1], 2) + std::pow(s.z_m - x0[2], 2));
}

}  // namespace

TEST(TyreContact, BrakedMachineHoldsOn20PercentGrade) {
  // (a): below 1 mm per 10 s after the tyres and brakes have taken up the load.
  EXPECT_LT(creep(20, 0, 0.6, 5, 15), 1e-3);
}

TEST(TyreContact, HoldIsIndependentOfHeading) {
  // (d): the same hold with the machine turned 45 deg across the fall line.
  EXPECT_LT(creep(20, 45, 0.6, 5, 15), 1e-3);
}

TEST(TyreContact, GradeSteeperThanFrictionAllowsSlides) {
  // Only the four tandem wheels are braked. Moments about the front contact give the rear load
  // N_r = m g (cos a (L - d)/L + sin a h/L) (d: CG ahead of the tandem, h: CG height), so the
  // braked hold limit is tan a = mu (1 - d/L) / (1 - mu h/L) = 0.48 at mu 0.6 (d/L = 0.3,
  // h/L = 0.21). 60 % is well past it: the machine must slide.
  EXPECT_GT(creep(60, 0, 0.6, 1, 4), 0.5);
  // and 35 % (below the limit) still holds.
  EXPECT_LT(creep(35, 0, 0.6, 5, 15), 1e-3);
}

TEST(TyreContact, SpinningWheelsPullMuSlideTimesNormalWithoutChatter) {
  // Drawbar rig: the machine anchored, rear wheels spinning at ~3 m/s in F3 on ice.
  const Scenario sc = scenario("spin", R"(<scenario name="spin" duration="8">
      <terrain type="flat" surface="ice"/>
      <schedule><at t="0" gear="3" throttle="100"/></schedule></scenario>)");
  Simulation sim(sc, GRADER_SIM_MODELS_DIR);
  sim.settle();
  const double x0[2] = {sim.data()->xpos[3 * sim.vehicle().ids().rear_frame],
                        sim.data()->xpos[3 * sim.vehicle().ids().rear_frame + 1]};
  const double muSlide = sc.terrain.left.mu * sc.terrain.left.slide_ratio;
  double sumT = 0, sumN = 0, slipV = 0;
  long steps = 0, zeroN = 0;
  const double R = sim.vehicle().wheelRadius();
  while (sim.time() < 8) {
    anchor(sim, x0);
    sim.step();
    if (sim.time() < 4) continue;
    const Signals& s = sim.signals();
    for (int w : {RL_F, RL_B, RR_F, RR_B}) {
      sumT += s.traction_N[w];
      sumN += s.normal_N[w];
      zeroN += s.normal_N[w] <= 0;
      slipV += s.wheel_speed_rpm[w] * 2 * M_PI / 60 * R / 4;
    }
    ++steps;
  }
  slipV /= steps;
  ASSERT_GT(slipV, 2.5) << "the rig did not spin the wheels at ~3 m/s";
  // (b)+(e): traction = mu_slide N within 3 % (the issue's bound).
  EXPECT_NEAR(sumT / (muSlide * sumN), 1.0, 0.03);
  // (e): normal force zero in under 5 % of wheel-steps.
  EXPECT_LT(double(zeroN) / (4.0 * steps), 0.05);
}

TEST(TyreContact, TractionSlipCurvePeaksWhereConfigured) {
  // (c): the machine towed at a fixed 0.5 m/s by the rig while the throttle ramps the rear wheels
  // from rolling to spinning; traction/N is binned by slip and its maximum must sit at the
  // surface's slip_peak.
  const Scenario sc = scenario("curve", R"(<scenario name="curve" duration="30">
      <terrain type="flat" surface="dry_clay_loam"/>
      <schedule><at t="0" gear="1" throttle="0"/><at t="30" throttle="100"/></schedule></scenario>)");
  Simulation sim(sc, GRADER_SIM_MODELS_DIR);
  sim.settle();
  mjData* d = sim.data();
  const int b = sim.vehicle().ids().rear_frame, dof = sim.vehicle().ids().root_dof;
  std::map<int, std::pair<double, int>> bins;  // slip in 1 % bins -> (sum of mu, count)
  while (sim.time() < 30) {
    d->xfrc_applied[6 * b] = -2e5 * (d->qvel[dof] - 0.5);  // speed servo
    sim.step();
    const Signals& s = sim.signals();
    for (int w : {RL_F, RL_B, RR_F, RR_B}) {
      if (s.normal_N[w] <= 0) continue;
      auto& bin = bins[static_cast<int>(std::lround(100 * s.slip[w]))];
      bin.first += s.traction_N[w] / s.normal_N[w];
      bin.second++;
    }
  }
  int best = 0;
  double bestMu = -1;
  for (const auto& [pct, acc] : bins)
    if (acc.second >= 20 && acc.first / acc.second > bestMu) bestMu = acc.first / acc.second, best = pct;
  // 2 points of slip: the bin width plus the relaxation lag of the slow ramp.
  EXPECT_NEAR(best / 100.0, sc.terrain.left.slip_peak, 0.02);
  EXPECT_NEAR(bestMu, sc.terrain.left.mu, 0.03 * sc.terrain.left.mu);
}

TEST(TyreContact, SplitMuOpenDifferentialSpinsTheIceSide) {
  // Left track on ice, right on concrete, anchored, F3 full throttle, open rear differential:
  // the ice side spins at its sliding friction, and the open differential gives the concrete
  // side the same torque, so it does not spin. Torque balance of each side's wheels: the ice
  // side's torque goes into traction plus its rolling moment c_rr N R, the standing concrete
  // side has no rolling moment, so it pulls F_R = F_L + c_rr N_L.
  const Scenario sc = scenario("split", R"(<scenario name="split" duration="6">
      <terrain type="flat" surface="ice" surface_right="concrete"/>
      <schedule><at t="0" gear="3" throttle="100"/></schedule></scenario>)");
  Simulation sim(sc, GRADER_SIM_MODELS_DIR);
  sim.settle();
  const double x0[2] = {sim.data()->xpos[3 * sim.vehicle().ids().rear_frame],
                        sim.data()->xpos[3 * sim.vehicle().ids().rear_frame + 1]};
  double tL = 0, nL = 0, tR = 0, spinL = 0, spinR = 0;
  long n = 0;
  while (sim.time() < 6) {
    anchor(sim, x0);
    sim.step();
    if (sim.time() < 3) continue;
    const Signals& s = sim.signals();
    tL += s.traction_N[RL_F] + s.traction_N[RL_B];
    nL += s.normal_N[RL_F] + s.normal_N[RL_B];
    tR += s.traction_N[RR_F] + s.traction_N[RR_B];
    spinL += s.wheel_speed_rpm[RL_F];
    spinR += s.wheel_speed_rpm[RR_F];
    ++n;
  }
  const double muSlide = sc.terrain.left.mu * sc.terrain.left.slide_ratio;
  EXPECT_NEAR(tL / (muSlide * nL), 1.0, 0.03);  // the ice side slides (3 %: as for one wheel)
  const double crr = sc.terrain.left.rolling_resistance;
  EXPECT_NEAR(tR / (tL + crr * nL), 1.0, 0.02);  // equal torques; 2 %: spin-speed ripple
  EXPECT_GT(spinL / n, 30.0);       // ice side spins (F3 at ~2200 rpm: ~46 rpm at the wheel)
  EXPECT_LT(std::fabs(spinR / n), 1.0);  // concrete side stands still
}

TEST(TyreContact, LaunchDoesNotOverrunTheWheels) {
  // F1 full throttle from rest on flat dry clay loam. During the clutch engagement the rear
  // wheels spin (slip 40-85 %); once they grip again (slip back below s_p) the machine may not
  // run away from its wheels. What the tyres still push with at grip comes back as an overshoot
  // of the body riding on the tread springs, dv ~ F / sqrt(c m): the tread holds at most
  // mu_p N / c = 7 mm (src/tyre/README.md T6) and relaxes with sigma/v ~ 0.1 s, which gives a
  // few % (measured 4.1 %); the old model's 0.4 m "deflection" (lag 0.32 s) gave 19 %. Bound 5 %:
  // the measured value plus the signals' one-step lag; anything above it is a tyre that keeps
  // pushing after it has stopped slipping. (The wheels' own overshoot of the governed speed,
  // from the drive line, does not enter: the ratio is against the wheels' actual speed.)
  const Scenario sc = scenario("launch", R"(<scenario name="launch" duration="3" output_dt="0.002">
      <terrain type="flat" surface="dry_clay_loam"/>
      <schedule><at t="0" gear="1" throttle="100"/></schedule></scenario>)");
  Simulation sim(sc, GRADER_SIM_MODELS_DIR);
  sim.settle();
  const double R = sim.vehicle().wheelRadius();
  const double sp = sc.terrain.left.slip_peak;
  bool slipped = false, gripped = false;
  double worst = 0, worst_t = 0, v_max = 0, t_grip = 0;
  while (sim.time() < 3) {
    sim.step();
    const Signals& s = sim.signals();
    double wR = 0, slip = 0;
    for (int w : {RL_F, RL_B, RR_F, RR_B}) {
      wR += s.wheel_speed_rpm[w] * 2 * M_PI / 60 * R / 4;
      slip += s.slip[w] / 4;
    }
    const double v = s.vehicle_speed_kmh / 3.6;
    if (wR > 0.05 && slip > 2 * sp) slipped = true;  // spinning (not the settling's noise)
    if (slipped && !gripped && slip < sp) gripped = true, t_grip = sim.time();
    if (!gripped) continue;
    v_max = std::max(v_max, v);
    if (v - wR > worst * wR) worst = (v - wR) / wR, worst_t = sim.time();
  }
  ASSERT_TRUE(slipped) << "the launch did not spin the rear wheels";
  ASSERT_TRUE(gripped) << "the rear wheels never gripped again";
  EXPECT_LT(worst, 0.05) << "at t=" << worst_t << " s (grip at " << t_grip << " s, v_max "
                         << 3.6 * v_max << " km/h)";
}
