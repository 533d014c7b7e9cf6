// AWD in sustained turns and over obstacles, judged over the WHOLE run (issue 25, defect 1):
// the divider valve locks (position 2) only when a front wheel really skids, judged from the
// tyres' true slips (turn_stats.h), not from the ECU's speed sensors; in a turn under load it
// does not stay locked; the motors never cavitate. Both configurations, turns up to full lock
// (25 deg articulation), with and without a 60 kN draft, the AWD engaged before or during the
// turn. Names start with AwdAcceptance: .ci/run leaves them out of the sanitizer stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "turn_stats.h"

namespace gs::test {
namespace {

// F1, full throttle (the draft cases: the machine's grading gear); the steering ramps from 0 to
// `steer` over `turn_in_s` starting at 1 s; the AWD button at `awd_t` (0: engaged before the
// turn; 4: during it). Draft ramped over 1 s from 2 s, or from 1 s after the button: engaged
// under 60 kN the rear already spins at 50 % slip, and the synchronisation to that spinning rear
// (issue 25 defect 7, not fixed here) makes a real front skid at the engagement (warranted, 1.1 s
// locked).
std::string turnRows(double steer, double draft, double awd_t, double turn_in_s, double throttle = 100, int gear = 1) {
  // Every row sets every channel (steering and draft linear between the break points, the
  // button held), at the sorted break points of both ramps and the button.
  const double d0 = std::max(2.0, awd_t + 1);
  std::vector<double> ts = {0, 1, d0, d0 + 1, 1 + turn_in_s, awd_t};
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  auto ramp = [](double t, double t0, double t1, double v) { return v * std::clamp((t - t0) / (t1 - t0), 0.0, 1.0); };
  std::string rows;
  for (double t : ts) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "    <at t=\"%g\" gear=\"%d\" throttle=\"%g\" awd=\"%d\" mode=\"work\" steer_deg=\"%.6f\" blade_force_N=\"%.3f\"/>\n",
                  t, gear, throttle, t >= awd_t ? 1 : 0, ramp(t, 1, 1 + turn_in_s, steer), ramp(t, d0, d0 + 1, draft));
    rows += b;
  }
  return rows;
}

void expectTurnBounds(const RunStats& r, const std::string& at, bool draft, double min_heading_deg = 20) {
  std::printf("%s: locked %.3f (%d onsets, %d unwarranted)  eta %.3f  cavitation %.2f L/min  v %.2f km/h  heading %.0f deg\n",
              at.c_str(), r.lockedFraction(), r.lock_onsets, r.unwarranted_locks, r.eta(), r.max_cavitation_lpm,
              r.meanSpeed(), r.heading1 - r.heading0);
  ASSERT_GT(std::fabs(r.heading1 - r.heading0), min_heading_deg) << at << ": the machine must really turn";
  // Issue bounds: locked <= 5 % of the run and only after a real skid; no cavitation at all
  // (the circuit books any vapour volume as cavitation flow: 0 means none formed).
  EXPECT_LE(r.lockedFraction(), 0.05) << at;
  EXPECT_EQ(r.unwarranted_locks, 0) << at;
  EXPECT_EQ(r.max_cavitation_lpm, 0.0) << at;
  // eta_hyd >= 0.70 with draft (issue bound): at 60 kN the circuit runs at 150-250 bar where its
  // fixed losses are small; without draft (~50 bar) they cap it near 0.6 straight too
  // (test_awd_allocation.cpp), so there only the lock's throttling is excluded (>= 0.45).
  EXPECT_GE(r.eta(), draft ? 0.70 : 0.45) << at;
}

TEST(AwdAcceptance, SustainedTurnsNeverLockTheDividerFalsely) {
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    for (double steer : {15.0, 25.0}) {
      for (double draft : {0.0, 60000.0}) {
        for (double awd_t : {0.0, 4.0}) {
          const std::string at = std::string(config) + " " + std::to_string(int(steer)) + " deg draft " +
                                 std::to_string(int(draft / 1e3)) + " kN awd at " + std::to_string(int(awd_t)) + " s";
          const RunStats r = runStats("turn", awdScenario("turn", 16, kFlat, config, turnRows(steer, draft, awd_t, 1.0)));
          expectTurnBounds(r, at, draft > 0);
        }
      }
    }
  }
}

// A turn-in at low speed (F1 and R1 at idle, 1.6 km/h, 0 -> 25 deg over 2 and 4 s): the front
// frame's yaw about the pin moves the two front wheels apart by (t/2) x its yaw rate, a
// difference the steady geometry does not have (on main the 2 s turn-in locked the divider for
// 83 % of the run, 7 onsets, eta 0.01; in R1 68 %). Reversing, the speed sensors' magnitudes see
// that difference with the other sign.
TEST(AwdAcceptance, SlowTurnInAtLowSpeedDoesNotLock) {
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    for (double turn_in : {2.0, 4.0}) {
      for (int gear : {1, -1}) {
        const std::string rows = turnRows(25, 0, 0, turn_in, 0, gear);
        const RunStats r = runStats("turn_in", awdScenario("turn_in", 14, kFlat, config, rows));
        // At this speed the rear frame first yaws back while the front swings in (-15 deg), then
        // turns: its heading ends near where it started, so the articulation shows the turn
        // (reversing it reaches 23.6 deg: the steering works against the rolling front).
        const std::string at =
            std::string(config) + (gear > 0 ? " F1" : " R1") + " turn-in over " + std::to_string(int(turn_in)) + " s";
        ASSERT_GT(r.max_articulation_deg, 23.0) << at;
        expectTurnBounds(r, at, false, -1);
      }
    }
  }
}

// 25 deg turn, 60 kN draft, 10 % grade: the single pump with its divider must not nearly stall
// where the dual pump keeps going (issue: 0.68 against 3.9 km/h on main). Bound: the single
// pump's mean speed over the run within 15 % of the dual pump's (the divider's loss, ~5-10 bar
// of 200, and its balance orifice are the only differences).
TEST(AwdAcceptance, TurnUnderDraftOnAGradeDoesNotStallTheSinglePump) {
  const std::string terrain = "<terrain type=\"slope\" grade_percent=\"10\" surface=\"dry_clay_loam\"/>";
  double v[2] = {0, 0};
  int k = 0;
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    const RunStats r = runStats("turn_grade", awdScenario("turn_grade", 16, terrain, config, turnRows(25, 60000, 0, 1.0)));
    std::printf("%s: v %.2f km/h locked %.3f eta %.3f cavitation %.2f\n", config, r.meanSpeed(), r.lockedFraction(),
                r.eta(), r.max_cavitation_lpm);
    EXPECT_LE(r.lockedFraction(), 0.05) << config;
    EXPECT_EQ(r.unwarranted_locks, 0) << config;
    EXPECT_EQ(r.max_cavitation_lpm, 0.0) << config;
    v[k++] = r.meanSpeed();
  }
  EXPECT_GE(v[0], 0.85 * v[1]);
}

// A front wheel climbing a block 0.1-0.3 m high (left track, straight, F1 60 %): the climb
// changes that wheel's speed for a moment; that is not a skid. No unwarranted lock, no
// cavitation of the climbing wheel's motor.
TEST(AwdAcceptance, ObstacleUnderAFrontWheelNeitherLocksNorCavitates) {
  for (double h : {0.1, 0.2, 0.3}) {
    const std::string terrain = std::string(kFlat) + "\n  <obstacle x_m=\"11\" y_m=\"1.25\" length_m=\"1.2\" width_m=\"0.8\" height_m=\"" +
                                std::to_string(h) + "\"/>";
    double climbed = 0;
    const RunStats r = runStats("obstacle", awdScenario("obstacle", 14, terrain, "single_pump_divider",
                                                         "    <at t=\"0\" gear=\"1\" throttle=\"60\" awd=\"1\" mode=\"work\"/>\n"),
                                [&](const Signals& s) { climbed = std::max(climbed, s.x_m); });
    std::printf("%.1f m block: locks %d (%d unwarranted)  cavitation %.2f L/min  x %.1f m\n", h, r.lock_onsets,
                r.unwarranted_locks, r.max_cavitation_lpm, climbed);
    ASSERT_GT(climbed, 8.0) << h << ": the front wheel must have passed the block";
    EXPECT_EQ(r.unwarranted_locks, 0) << h;
    EXPECT_EQ(r.max_cavitation_lpm, 0.0) << h;
  }
}

}  // namespace
}  // namespace gs::test
