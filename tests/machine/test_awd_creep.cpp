// Creep mode (thesis 1.2: transmission in neutral, front wheels only, speed from the pedal) over
// the WHOLE run (issue 25, defects 8 and 9): pedal steps neither spin nor skid the front (its
// speed reference is ramped and held within a slip band of the free-rolling rear wheels' speed),
// the machine does not spring back at the stop, and a stall against a wall holds the pressure
// below the relief setting (the cut-off ends at ecu.max_pressure_bar, looking ahead by the
// pressure's rate). Judged from the tyres' true slips and the circuit's true flows. Names start
// with AwdAcceptance: .ci/run leaves them out of the sanitizer stage.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/params.h"
#include "turn_stats.h"

namespace gs::test {
namespace {

std::string creepScenario(const std::string& name, const std::string& terrain, const std::string& rows, double duration) {
  return awdScenario(name, duration, terrain, "single_pump_divider", rows);
}

// Pedal 0 -> 100 % (6 km/h) step, 100 -> 20 % step down, 20 -> 0 step to a stop, on firm clay
// and on packed snow (mu 0.20: the front's 30 % of the load carries little). Bounds: |true slip|
// of each front wheel <= 0.2 while the machine moves (issue bound; "moves": above 0.5 km/h, where
// a slip of 0.2 is 0.03 m/s and the tyres' standstill spring no longer dominates), and at the
// stop no roll back faster than 0.1 km/h (main: 0.26-0.42 km/h: the tyres and lines unloading).
TEST(AwdAcceptance, CreepPedalStepsNeitherSpinNorSkidTheFront) {
  for (const char* surface : {"dry_clay_loam", "packed_snow"}) {
    const std::string terrain = std::string("<terrain type=\"flat\" surface=\"") + surface + "\"/>";
    const std::string rows =
        "    <at t=\"0\" gear=\"0\" throttle=\"0\" awd=\"1\" mode=\"creep\" direction=\"1\"/>\n"
        "    <at t=\"1\" throttle=\"0\"/>\n    <at t=\"1\" throttle=\"100\"/>\n"
        "    <at t=\"7\" throttle=\"100\"/>\n    <at t=\"7\" throttle=\"20\"/>\n"
        "    <at t=\"11\" throttle=\"20\"/>\n    <at t=\"11\" throttle=\"0\"/>\n";
    double max_slip = 0, max_back_kmh = 0, vmax = 0, x_prev = 0, t_prev = -1;
    const RunStats r = runStats("creep", creepScenario("creep", terrain, rows, 15), [&](const Signals& s) {
      if (s.vehicle_speed_kmh > 0.5) max_slip = std::max({max_slip, std::fabs(s.slip[FL]), std::fabs(s.slip[FR])});
      vmax = std::max(vmax, s.vehicle_speed_kmh);
      if (t_prev >= 0 && s.t_s > 11) max_back_kmh = std::max(max_back_kmh, -(s.x_m - x_prev) / (s.t_s - t_prev) * 3.6);
      x_prev = s.x_m;
      t_prev = s.t_s;
    });
    std::printf("%s: max |front slip| in motion %.3f  roll back %.3f km/h  v max %.2f km/h  cavitation %.2f  relief %.2f\n",
                surface, max_slip, max_back_kmh, vmax, r.max_cavitation_lpm, r.max_relief_lpm);
    ASSERT_GT(vmax, 4.0) << surface << ": the pedal step must set the machine going";
    EXPECT_LE(max_slip, 0.2) << surface;
    EXPECT_LE(max_back_kmh, 0.1) << surface;
    EXPECT_EQ(r.max_cavitation_lpm, 0.0) << surface;
    EXPECT_EQ(r.max_relief_lpm, 0.0) << surface;
  }
}

// Creep at 60 % pedal (3.6 km/h) into a 0.5 m wall on concrete: the front stalls against it.
// The cut-off must hold the pressure below the relief setting (relief.pressure_bar, 420 bar)
// with margin (10 bar: the relief's softplus knee, valve.smoothing_bar 0.2 bar, opens nothing
// there), so no oil crosses the relief (main: 428 bar, 26 L/min over the relief).
TEST(AwdAcceptance, CreepStallHoldsThePressureBelowTheRelief) {
  ParamSet ps;
  ps.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  const double relief_bar = ps.get("relief.pressure_bar");
  const std::string terrain =
      "<terrain type=\"flat\" surface=\"concrete\"/>\n  <obstacle x_m=\"9\" y_m=\"0\" length_m=\"1.0\" width_m=\"4\" height_m=\"0.5\"/>";
  const std::string rows =
      "    <at t=\"0\" gear=\"0\" throttle=\"0\" awd=\"1\" mode=\"creep\" direction=\"1\"/>\n"
      "    <at t=\"1\" throttle=\"0\"/>\n    <at t=\"2\" throttle=\"60\"/>\n";
  double x_max = 0;
  const RunStats r = runStats("creep_wall", creepScenario("creep_wall", terrain, rows, 10),
                              [&](const Signals& s) { x_max = std::max(x_max, s.x_m); });
  std::printf("wall: p max %.1f bar (relief %.0f)  relief flow %.2f L/min  cavitation %.2f  x max %.2f m\n",
              r.max_pressure_bar, relief_bar, r.max_relief_lpm, r.max_cavitation_lpm, x_max);
  ASSERT_LT(x_max, 2.5) << "the machine must have been stopped by the wall";
  EXPECT_LE(r.max_pressure_bar, relief_bar - 10);
  EXPECT_EQ(r.max_relief_lpm, 0.0);
  EXPECT_EQ(r.max_cavitation_lpm, 0.0);
  EXPECT_EQ(r.unwarranted_locks, 0);
}

}  // namespace
}  // namespace gs::test
