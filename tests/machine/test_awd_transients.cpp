// Bumpless hydrostatic drive (plugins/hydrostatic/ecu/README.md "State diagram"): engagement at
// speed through Sync -> Engage -> Ramp, and throttle lift-off through Release, on the whole
// machine, every step observed. Names start with AwdAcceptance (see test_awd_allocation.cpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "awd_run.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/ecu/ecu.h"

namespace gs::test {
namespace {

bool suspended(int state) {
  return state == static_cast<int>(ecu::AwdState::Release) || state == static_cast<int>(ecu::AwdState::Standby);
}

// The AWD button at 6 s with the machine at 3 / 8 / 15 km/h (F1 45 %, F3 58 %, F4 80 %).
TEST(AwdAcceptance, EngagementAtSpeedWithoutJolt) {
  struct Case { double kmh; int gear; double throttle; } cases[] = {{3, 1, 45}, {8, 3, 58}, {15, 4, 80}};
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    for (const Case& c : cases) {
      const double t0 = 6.0;
      char rows[256];
      std::snprintf(rows, sizeof rows, "    <at t=\"0\" gear=\"%d\" throttle=\"%g\" awd=\"0\" mode=\"work\"/>\n    <at t=\"6\" awd=\"1\"/>\n",
                    c.gear, c.throttle);
      double v0 = -1, v_min = 1e9, T_min = 0, opposite_s = 0, relief = 0, err_sum = 0, des_sum = 0;
      bool suspend = false;
      runWindow("engage", awdScenario("engage", 8.5, kFlat, config, rows), nullptr, [&](const Signals& s) {
        if (s.t_s < t0) return;
        if (v0 < 0) v0 = s.vehicle_speed_kmh;
        const double T = frontTorque(s);
        if (s.t_s <= t0 + 1.0) {
          v_min = std::min(v_min, s.vehicle_speed_kmh);
          T_min = std::min(T_min, T);
          if (T < -50) opposite_s += 0.002;  // the desired torque is >= 0 here: braking is opposite
          relief = std::max(relief, s.hyd.relief_flow_lpm);
          suspend = suspend || (s.hyd.awd_active && suspended(hydraulicSignals(s).awd_state));
        } else {  // from 1 s after the button: tracking
          err_sum += std::fabs(T - s.hyd.front_torque_desired_Nm);
          des_sum += s.hyd.front_torque_desired_Nm;
        }
      });
      const double err = err_sum / des_sum;
      std::printf("%s %.0f km/h (at %.2f): min torque %.0f Nm, opposite %.3f s, dip %.3f km/h, relief %.2f L/min, tracking error %.3f\n",
                  config, c.kmh, v0, T_min, opposite_s, v0 - v_min, relief, err);
      ASSERT_NEAR(v0, c.kmh, 0.6 + 0.05 * c.kmh) << "the case must engage at its speed";
      EXPECT_GE(T_min, -500.0) << config << c.kmh;
      EXPECT_LE(opposite_s, 0.05) << config << c.kmh;
      EXPECT_LE(v0 - v_min, 0.05) << config << c.kmh;
      EXPECT_EQ(relief, 0.0) << config << c.kmh;
      EXPECT_FALSE(suspend) << config << c.kmh;
      // Tracking within 10 % from 1 s after the button (the bound; Sync ~0.4 s, fill
      // 0.15 s, ramp 0.2 s): measured 2-7 %. At 3 km/h the motors' displacement is still ramping
      // x 4 to the F1 entry then, the case that needs the torque loop's V_M term.
      EXPECT_LE(err, 0.10) << config << c.kmh;
    }
  }
}

// Turning points of a signal beyond a band: a reversal counts once the signal has moved `band`
// back from its last extreme (so noise inside the band is not chatter).
int reversals(const std::vector<double>& v, double band) {
  int n = 0, dir = 0;
  double ext = v.empty() ? 0 : v[0];
  for (double x : v) {
    if (dir >= 0 && x > ext) ext = x;
    if (dir <= 0 && x < ext) ext = x;
    if (dir >= 0 && x < ext - band) {
      if (dir > 0) ++n;
      dir = -1;
      ext = x;
    } else if (dir <= 0 && x > ext + band) {
      if (dir < 0) ++n;
      dir = 1;
      ext = x;
    }
  }
  return n;
}

// Throttle F3 60 -> 0 and F1 100 -> 0 at 8 s, back at 11 s: the front lets go of its torque at once, never
// brakes the machine, suspends and resumes once, and the pump does not chatter.
TEST(AwdAcceptance, LiftOffAndResumeWithoutBraking) {
  // The bounds: <= 0.3 kNm from 0.1 s after the drop, >= -1 kNm, resume >= -0.5 kNm.
  // Measured: 0.03 / 0.28 kNm (single pump, F3 / F1), >= -0.33 kNm, resume >= -0.16 kNm.
  struct Case { int gear; double throttle; } cases[] = {{3, 60}, {1, 100}};
  for (const char* config : {"single_pump_divider", "dual_pump_pto"})
  for (const Case& lc : cases) {
    char rows[512];
    std::snprintf(rows, sizeof rows,
                  "    <at t=\"0\" gear=\"%d\" throttle=\"%g\" awd=\"1\" mode=\"work\"/>\n    <at t=\"8\" throttle=\"%g\"/>\n"
                  "    <at t=\"8\" throttle=\"0\"/>\n    <at t=\"11\" throttle=\"0\"/>\n    <at t=\"11\" throttle=\"%g\"/>\n",
                  lc.gear, lc.throttle, lc.throttle, lc.throttle);
    double T_max_after = -1e9, T_min_off = 0, T_min_resume = 0;
    int suspends = 0, resumes = 0;
    bool was_active = true;
    std::vector<double> pump;
    runWindow("liftoff", awdScenario("liftoff", 15, kFlat, config, rows), nullptr, [&](const Signals& s) {
      if (s.t_s < 7.5) return;
      const double T = frontTorque(s);
      const bool active = s.hyd.awd_active;
      if (was_active && !active) ++suspends;
      if (!was_active && active) ++resumes;
      was_active = active;
      // "Lets go": until the drive resumes (in F1 the idling engine still drives the machine,
      // and the AWD rightly re-engages to share that torque before the throttle comes back).
      if (s.t_s >= 8.1 && s.t_s < 11 && resumes == 0) T_max_after = std::max(T_max_after, T);
      if (s.t_s >= 8 && s.t_s < 11) T_min_off = std::min(T_min_off, T);
      if (s.t_s >= 11) T_min_resume = std::min(T_min_resume, T);
      if (s.t_s >= 8) pump.push_back(s.hyd.pump_displacement_cc);
    });
    const double seconds = 7.0;
    const int rev = reversals(pump, 0.5);
    std::printf("%s F%d %.0f %%: max torque from 0.1 s after the drop %.0f Nm, min %.0f Nm, resume min %.0f Nm, %d suspend(s), %d resume(s), %d pump reversals in %.0f s\n",
                config, lc.gear, lc.throttle, T_max_after, T_min_off, T_min_resume, suspends, resumes, rev, seconds);
    EXPECT_LE(T_max_after, 300.0) << config << " F" << lc.gear;
    EXPECT_GE(T_min_off, -1000.0) << config << " F" << lc.gear;
    EXPECT_GE(T_min_resume, -500.0) << config << " F" << lc.gear;
    EXPECT_LE(suspends, 1) << config;
    EXPECT_LE(resumes, 1) << config;
    EXPECT_LE(rev, static_cast<int>(seconds)) << config;  // at most one per second beyond 0.5 cc
  }
}

}  // namespace
}  // namespace gs::test
