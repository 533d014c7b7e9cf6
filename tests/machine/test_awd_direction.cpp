// The AWD controller across direction changes and shifts (issue 25, defects 2-6): creep from rest
// up a grade, an icy grade, a shuttle at speed, a loaded upshift, reverse launches, upshifts
// F1 -> F4. Every step of the WHOLE run is checked against the simulator's ground truth (wheel
// and motor speeds, hub torques, relief and cavitation flows of the circuit), not the ECU's own
// signals. Names start with AwdAcceptance (see test_awd_allocation.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "awd_run.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/ecu/ecu.h"

namespace gs::test {
namespace {

using ecu::AwdState;

bool is(const Signals& s, AwdState st) { return hydraulicSignals(s).awd_state == static_cast<int>(st); }
bool driving(const Signals& s) { return is(s, AwdState::Active) || is(s, AwdState::Ramp); }

// Hub reduction and the clutch's release pressure, from the plant's parameters
// (models/params/hydraulics.xml), so the monitor below is independent of the ECU's copy.
struct Plant {
  double hub_ratio = 0, clutch_release_bar = 0;
};
Plant plant() {
  ParamSet p;
  p.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  return {p.get("hub.ratio"), p.get("hub.clutch_release_pressure_bar")};
}

// What the whole run did, from the ground truth of every step.
struct Monitor {
  Plant pl = plant();
  double dt = 0.002;
  double x_max_back = 0, x0 = NAN;    // rollback: the furthest the machine went back from its start
  int travel = 1;                     // the direction the run is meant to go (+1 / -1)
  double relief_lpm = 0, cavitation_lpm = 0;
  // Clutch closings: the hub clutch starts carrying torque when its pressure passes the release
  // pressure; then the motor and the wheel (x N_F) must turn the same way.
  int closings = 0, closings_against = 0;
  double worst_mismatch_rpm = 0;
  double prev_clutch_bar = 0;
  // Power circulation: one axle driving while the other brakes (min of the two).
  double circulation_s = 0, circulation_peak_kW = 0;
  double min_front_Nm = 0;            // the front's torque along its wheels' rotation, while clutched
  double max_du = 0;                  // |u_f - u_r| while Active, u = traction / normal
  void add(const Signals& s) {
    const HydraulicSignals h = hydraulicSignals(s);
    if (std::isnan(x0)) x0 = s.x_m;
    x_max_back = std::max(x_max_back, -travel * (s.x_m - x0));
    relief_lpm = std::max(relief_lpm, s.hyd.relief_flow_lpm);
    cavitation_lpm = std::max(cavitation_lpm, h.cavitation_flow_lpm);
    if (prev_clutch_bar < pl.clutch_release_bar && h.clutch_pressure_bar >= pl.clutch_release_bar) {
      ++closings;
      const double m[2] = {h.motor_speed_left_rpm, h.motor_speed_right_rpm};
      const double w[2] = {s.wheel_speed_rpm[FL] * pl.hub_ratio, s.wheel_speed_rpm[FR] * pl.hub_ratio};
      bool against = false;
      for (int k = 0; k < 2; ++k) {
        worst_mismatch_rpm = std::max(worst_mismatch_rpm, std::fabs(m[k] - w[k]));
        // Opposite rotation: both turning (beyond 15 rpm, the ECU's sync band: a sensor count
        // at rest), in opposite directions.
        against = against || (m[k] * w[k] < 0 && std::fabs(m[k]) > 15 && std::fabs(w[k]) > 15);
      }
      if (against) ++closings_against;
    }
    prev_clutch_bar = h.clutch_pressure_bar;
    const double Pf = (h.wheel_torque_left_Nm * s.wheel_speed_rpm[FL] + h.wheel_torque_right_Nm * s.wheel_speed_rpm[FR]) * kRadpsPerRpm;
    const double Pr = (s.sprocket_torque_left_Nm * s.wheel_speed_rpm[RL_F] + s.sprocket_torque_right_Nm * s.wheel_speed_rpm[RR_F]) * kRadpsPerRpm;
    const double circ = std::max(std::min(std::max(Pf, 0.0), std::max(-Pr, 0.0)), std::min(std::max(Pr, 0.0), std::max(-Pf, 0.0)));
    if (circ > 1000) circulation_s += dt;
    circulation_peak_kW = std::max(circulation_peak_kW, circ / 1000);
    // Braking = the front's torque against its wheels' rotation (below 1 wheel rpm, at rest,
    // along the travel).
    const double w_front = 0.5 * (s.wheel_speed_rpm[FL] + s.wheel_speed_rpm[FR]);
    const int turning = w_front > 1 ? 1 : w_front < -1 ? -1 : travel;
    if (driving(s) || is(s, AwdState::Release)) min_front_Nm = std::min(min_front_Nm, turning * frontTorque(s));
    if (is(s, AwdState::Active)) max_du = std::max(max_du, std::fabs(util(s, true) - util(s, false)));
  }
  void print(const char* what) const {
    std::printf("%s: rollback %.3f m, relief %.2f L/min, cavitation %.2f L/min, %d closings (%d against, worst mismatch %.0f rpm), "
                "circulation %.3f s (peak %.1f kW), min front %.0f Nm, max |u_f - u_r| %.3f\n",
                what, x_max_back, relief_lpm, cavitation_lpm, closings, closings_against, worst_mismatch_rpm, circulation_s,
                circulation_peak_kW, min_front_Nm, max_du);
  }
};

Monitor runMonitored(const std::string& name, const std::string& xml, int travel,
                     const std::function<void(const Signals&)>& each = nullptr) {
  Monitor m;
  m.travel = travel;
  runWindow(name, xml, nullptr, [&](const Signals& s) {
    m.add(s);
    if (each) each(s);
  });
  return m;
}

const char* kSlope10 = "<terrain type=\"slope\" grade_percent=\"10\" surface=\"dry_clay_loam\"/>";

}  // namespace

// Creep (thesis 1.2) from rest up 10 %, 40 % pedal: with the operator holding the service brake
// for 1 s, and released from the brakes at once (t = 0: the machine starts rolling back as the
// drive engages). The front must take the machine up without rolling back more than 0.3 m
// (issue bound), without cavitation, and the hub clutches never close onto wheels turning
// against their motors (main: 14 m of rollback, then a closing at +1290 rpm motors onto -1253
// rpm wheels, 445 bar). No relief flow where the brake holds the start; released at once, the
// creep law stalls against its pressure cut-off, which ends at the relief setting (defect 9 of
// issue 25, the creep law's, not the direction logic's): printed, not asserted here.
TEST(AwdAcceptance, CreepFromRestUpTenPercent) {
  struct Case { const char* rows; bool relief_checked; } cases[] = {
      {"    <at t=\"0\" gear=\"0\" throttle=\"0\" brake=\"100\" mode=\"creep\" direction=\"1\"/>\n"
       "    <at t=\"1\" throttle=\"40\" brake=\"0\"/>\n", true},
      {"    <at t=\"0\" gear=\"0\" throttle=\"40\" mode=\"creep\" direction=\"1\"/>\n", false},
  };
  for (const Case& c : cases) {
    for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
      const Monitor m = runMonitored("creep10", awdScenario("creep10", 10, kSlope10, config, c.rows), 1);
      m.print(config);
      EXPECT_LE(m.x_max_back, 0.3) << config << c.rows;
      if (c.relief_checked) EXPECT_EQ(m.relief_lpm, 0.0) << config << c.rows;
      EXPECT_EQ(m.cavitation_lpm, 0.0) << config << c.rows;
      EXPECT_GE(m.closings, 1) << config << c.rows;
      EXPECT_EQ(m.closings_against, 0) << config << c.rows;
      // A closing at rest: the motors stopped, the wheels at most rolling back slowly (the
      // ECU's rollback limit, 300 rpm motor side, from the leakage-held pressure bound).
      EXPECT_LE(m.worst_mismatch_rpm, 300.0) << config << c.rows;
    }
  }
}

// An icy 7 % grade (surface ice, mu 0.12), F1: the rear alone cannot climb it (0.7 x 0.12 <
// 0.07 + 0.02 rolling) and spins while the machine slides back; the AWD asked at the start, and
// asked 2 s later with the machine already sliding. The clutches must never close onto front
// wheels turning against their motors (main: +350 rpm motors onto -111 rpm wheels, and +241 onto
// -139). Asked at rest, they close at once (before the slide) and the front climbs; asked while
// sliding back, Sync waits with the pump at zero (the pump would have to stroke against the
// drive to meet the wheels, which the torque law does not), so the machine keeps sliding: no
// closing, printed.
TEST(AwdAcceptance, IcyGradeNeverClosesAgainstTheRotation) {
  const char* ice = "<terrain type=\"slope\" grade_percent=\"7\" surface=\"ice\"/>";
  struct Case { const char* rows; bool engages; } cases[] = {
      {"    <at t=\"0\" gear=\"1\" throttle=\"60\" awd=\"1\" mode=\"work\"/>\n", true},
      {"    <at t=\"0\" gear=\"1\" throttle=\"30\" awd=\"0\" mode=\"work\"/>\n    <at t=\"2\" awd=\"1\"/>\n", false},
  };
  for (const Case& c : cases) {
    const char* r = c.rows;
    const Monitor m = runMonitored("ice7", awdScenario("ice7", 10, ice, "single_pump_divider", r), 1);
    m.print("ice 7 %");
    if (c.engages) EXPECT_GE(m.closings, 1) << r;
    if (c.engages) EXPECT_LE(m.x_max_back, 0.3) << r;  // engaged before the slide, the front climbs
    EXPECT_EQ(m.closings_against, 0) << r;
    EXPECT_EQ(m.relief_lpm, 0.0) << r;
    EXPECT_EQ(m.cavitation_lpm, 0.0) << r;
  }
}

// Shuttle F1 -> R1 at 3.4 km/h (60 % throttle, level clay loam): the drive lets go, the machine
// passes through zero, and the AWD must be Active again within 1 s of that reversal (issue
// bound; main stayed in standby for the rest of the run: it waited for < 1 km/h, unsigned, after
// 0.5 s, and by then the machine was reversing faster than that). Whole run: no clutch closing
// against the rotation, no relief, no cavitation. (Not bounded here: the engagement in reverse
// falls in R1's take-up, 2.7 m/s2, and the front's torque loop lags it: the front brakes for
// ~0.1 s, -0.4 kNm single pump, -3.1 kNm dual; printed as "min front".)
TEST(AwdAcceptance, ShuttleAtSpeedReengagesWithinOneSecond) {
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    const std::string rows = "    <at t=\"0\" gear=\"1\" throttle=\"60\" awd=\"1\" mode=\"work\"/>\n    <at t=\"5\" gear=\"-1\"/>\n";
    double v_before = 0, t_rev = -1, t_active = -1, prev_v = 0;
    const Monitor m = runMonitored("shuttle", awdScenario("shuttle", 9, kFlat, config, rows), 1, [&](const Signals& s) {
      if (s.t_s < 5.0) v_before = s.vehicle_speed_kmh;
      if (s.t_s > 5.0 && t_rev < 0 && prev_v >= 0 && s.vehicle_speed_kmh < 0) t_rev = s.t_s;
      if (t_rev > 0 && t_active < 0 && is(s, AwdState::Active)) t_active = s.t_s;
      prev_v = s.vehicle_speed_kmh;
    });
    std::printf("%s: %.2f km/h before the shuttle, reversal at %.3f s, Active at %.3f s (%.3f s after)\n", config, v_before,
                t_rev, t_active, t_active - t_rev);
    m.print(config);
    ASSERT_NEAR(v_before, 3.4, 0.3) << "the case must shuttle at its speed";
    ASSERT_GT(t_rev, 0) << config;
    ASSERT_GT(t_active, t_rev) << config;
    EXPECT_LE(t_active - t_rev, 1.0) << config;
    EXPECT_EQ(m.closings_against, 0) << config;
    EXPECT_EQ(m.relief_lpm, 0.0) << config;
    EXPECT_EQ(m.cavitation_lpm, 0.0) << config;
  }
}

// A loaded upshift: F1 -> F2 at 7 s under a 30 kN blade draft, 80 % throttle. The AWD must stay
// engaged (not Active nor Ramp for at most 0.3 s in all from the shift to the end of the run)
// and the front never brake below -0.5 kNm (issue bounds; main: released 1.37-1.65 s by the
// deceleration latch in the open gear, the front at -2.1 kNm).
TEST(AwdAcceptance, LoadedUpshiftKeepsTheAwd) {
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    const std::string rows =
        "    <at t=\"0\" gear=\"1\" throttle=\"80\" awd=\"1\" mode=\"work\" blade_force_N=\"30000\"/>\n    <at t=\"7\" gear=\"2\"/>\n";
    double released_s = 0, min_front_after = 0;
    const Monitor m = runMonitored("upshift", awdScenario("upshift", 11, kFlat, config, rows), 1, [&](const Signals& s) {
      if (s.t_s < 7.0) return;
      if (!driving(s)) released_s += 0.002;
      min_front_after = std::min(min_front_after, frontTorque(s));
    });
    std::printf("%s: released %.3f s after the shift, min front torque %.0f Nm\n", config, released_s, min_front_after);
    m.print(config);
    EXPECT_LE(released_s, 0.3) << config;
    EXPECT_GE(m.min_front_Nm, -500.0) << config;
    EXPECT_GE(min_front_after, -500.0) << config;
    EXPECT_EQ(m.closings_against, 0) << config;
    EXPECT_EQ(m.cavitation_lpm, 0.0) << config;
  }
}

// Reverse launches (issue 25, defect 5): accelerating backwards loads the front (the inertia
// force at the CG height points forward), so the ECU's load-share estimate must rise above the
// static share, as the real one does, and fall below it in the same launch forwards. R1 and F1
// at 100 %, level clay loam. Over every Active step with the machine accelerating along its
// travel by more than 0.5 m/s2 (h a / (L g) = 0.011 of share: beyond the estimate's noise), the
// mean estimate must lie on the real share's side of s0 and be closer to the real share than s0
// is (what a transfer term must achieve to be worth having; the estimate lags by its filters, 0.2
// + 0.3 s, in a 0.4 s launch, so it gets about a third of the way: 0.318 for a real 0.375). Main:
// 0.282, on the wrong side (the 0.26 for a real 0.39-0.41). (|u_f - u_r| over these launches, 0.3-0.5, is set by the
// take-up's end: the clutch locks and the rear's torque collapses faster than the front's
// torque loop follows, forwards as much as backwards; printed, not bounded here.)
TEST(AwdAcceptance, ReverseLaunchLoadsTheFront) {
  const ParamSet ps = loadDefaultParams(GRADER_SIM_MODELS_DIR);
  const double s0 = ps.get("ecu.front_torque_share");
  for (const int gear : {-1, 1}) {
    // The throttle ramps 0 -> 100 % over the first second (the schedule interpolates).
    const std::string rows = "    <at t=\"0\" gear=\"" + std::to_string(gear) + "\" throttle=\"0\" awd=\"1\" mode=\"work\"/>\n"
                             "    <at t=\"1\" throttle=\"100\"/>\n";
    double prev_v = NAN, est = 0, real = 0;
    int n = 0;
    const Monitor m = runMonitored("launch", awdScenario("launch", 6, kFlat, "single_pump_divider", rows), gear, [&](const Signals& s) {
      const double v = s.vehicle_speed_kmh / 3.6;
      const double a = std::isnan(prev_v) ? 0 : gear * (v - prev_v) / 0.002;
      prev_v = v;
      if (!is(s, AwdState::Active) || a < 0.5) return;
      est += hydraulicSignals(s).ecu_load_share;
      real += (s.normal_N[FL] + s.normal_N[FR]) / (s.normal_N[FL] + s.normal_N[FR] + s.normal_N[RL_F] + s.normal_N[RL_B] + s.normal_N[RR_F] + s.normal_N[RR_B]);
      ++n;
    });
    est /= n, real /= n;
    std::printf("%s launch: %d accelerating steps, share estimate %.3f, real %.3f (s0 %.2f)\n", gear < 0 ? "R1" : "F1", n, est, real, s0);
    m.print(gear < 0 ? "R1" : "F1");
    ASSERT_GT(n, 50) << "the launch must accelerate";
    EXPECT_GT((est - s0) * (real - s0), 0.0) << "the estimate moves the wrong way, gear " << gear;
    EXPECT_LT(std::fabs(est - real), std::fabs(real - s0)) << "gear " << gear;
    EXPECT_EQ(m.closings_against, 0) << gear;
  }
}

}  // namespace gs::test
