// Drawbar pull with the AWD against the rear drive alone, under the load car (issue 25, defect
// 10: lugging). The AWD's pump load must never drag the engine below its lug speed (the power
// regulation of thesis 2.1, eq. 2.7, as ecu.lug_speed_rpm), and AWD must pull at least what RWD
// pulls at every speed: on main at 1 km/h on concrete the AWD lugged the engine to 549 rpm,
// the transmission's anti-stall slipped its clutch, and it pulled 62 kN where RWD pulls 87.
// RWD = the same machine with the AWD button off (its pump still turns, test_awd_allocation.cpp).
// Names start with AwdAcceptance: .ci/run leaves them out of the sanitizer stage.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/params.h"
#include "turn_stats.h"

namespace gs::test {
namespace {

struct Pull {
  double pull_N = 0, speed_kmh = 0, min_engine_rpm = 1e9, max_relief_lpm = 0;
};

// F1 full throttle, the load car holding `kmh`; the pull is the mean over the last 5 s
// (loadcar.steady_window_s: the PI has settled, 2 rad/s), the engine's minimum over the whole
// run after the launch (t > 1 s: the transmission clutch's own engagement takes the engine
// through idle, AWD or not).
Pull pull(const char* surface, double kmh, int awd) {
  char rows[256];
  std::snprintf(rows, sizeof rows,
                "    <at t=\"0\" gear=\"1\" throttle=\"100\" awd=\"%d\" mode=\"work\" load_speed_kmh=\"%g\"/>\n", awd, kmh);
  const std::string terrain = std::string("<terrain type=\"flat\" surface=\"") + surface + "\"/>";
  Pull p;
  int n = 0;
  const double duration = 15;
  runWindow("pull", awdScenario("pull", duration, terrain, "single_pump_divider", rows), nullptr, [&](const Signals& s) {
    if (s.t_s > 1) p.min_engine_rpm = std::min(p.min_engine_rpm, s.engine_speed_rpm);
    p.max_relief_lpm = std::max(p.max_relief_lpm, s.hyd.relief_flow_lpm);
    if (s.t_s >= duration - 5) {
      p.pull_N += s.draft_force_N;
      p.speed_kmh += s.vehicle_speed_kmh;
      ++n;
    }
  });
  p.pull_N /= n;
  p.speed_kmh /= n;
  return p;
}

TEST(AwdAcceptance, LoadCarPullIsNeverBelowTheRearDrives) {
  ParamSet ps;
  ps.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  const double lug_rpm = ps.get("ecu.lug_speed_rpm");
  for (const char* surface : {"concrete", "dry_clay_loam"}) {
    for (double kmh : {1.0, 2.0, 3.0}) {
      const Pull awd = pull(surface, kmh, 1), rwd = pull(surface, kmh, 0);
      std::printf("%s %.0f km/h: AWD %.1f kN at %.2f km/h (engine >= %.0f rpm)  RWD %.1f kN at %.2f km/h\n", surface,
                  kmh, awd.pull_N / 1e3, awd.speed_kmh, awd.min_engine_rpm, rwd.pull_N / 1e3, rwd.speed_kmh);
      // The load car held its speed (within 0.1 km/h: its PI, 2 rad/s), so the pulls compare.
      EXPECT_NEAR(awd.speed_kmh, kmh, 0.1) << surface << kmh;
      EXPECT_GE(awd.pull_N, rwd.pull_N) << surface << kmh;
      EXPECT_GE(awd.min_engine_rpm, lug_rpm) << surface << kmh;
      // The launch against the load car with the motors still at minimum displacement: the
      // pressure cut-off keeps the torque loop's overshoot below the relief (main: 442 bar,
      // 10.8 L/min over it, dual pump at 18 t).
      EXPECT_EQ(awd.max_relief_lpm, 0.0) << surface << kmh;
    }
  }
}

}  // namespace
}  // namespace gs::test
