// Skid -> lock -> release on the machine: split-mu with the right track on ice, a 15 % slope, the
// rear differential locked, AWD in F1 at full throttle: the front asks ~5 kNm, more than the ice
// wheel's half can carry (mu 0.12 x 23 kN x 0.66 m = 1.8 kNm). The ice front wheel speeds up, the
// ECU's skid detection puts the divider valve in position 2 (equal split), the wheels come back
// together, and after the release time without skid the valve returns to position 1.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../common/harness.h"

using namespace gs;
using namespace gs::test;

namespace {

struct SkidRun {
  int locks = 0, releases = 0;
  double maxRatioLocked = 0;  // ice / grip front wheel speed while position 2 holds (after 0.3 s)
  double maxRatioOpen = 0;    // same, whole run
};

SkidRun run(const std::string& dividerPos) {
  Simulation sim(scenario("skid", R"(<scenario name="skid" duration="12">
      <terrain type="slope" grade_percent="15" surface="dry_clay_loam" surface_right="ice"/>
      <hydraulics config="single_pump_divider"/>
      <schedule><at t="0" gear="1" throttle="100" awd="1" diff_lock="1" divider_pos=")" + dividerPos + R"("/></schedule>
      </scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  SkidRun r;
  bool locked = false;
  double since = 0;
  while (sim.time() < 12) {
    sim.step();
    const Signals& s = sim.signals();
    if (s.hyd.diff_lock != locked) {
      (s.hyd.diff_lock ? r.locks : r.releases)++;
      locked = s.hyd.diff_lock;
      since = sim.time();
    }
    if (sim.time() < 3 || s.wheel_speed_rpm[FL] < 1) continue;  // after the start-up
    const double ratio = s.wheel_speed_rpm[FR] / s.wheel_speed_rpm[FL];
    r.maxRatioOpen = std::max(r.maxRatioOpen, ratio);
    if (locked && sim.time() - since > 0.3) r.maxRatioLocked = std::max(r.maxRatioLocked, ratio);
  }
  return r;
}

}  // namespace

TEST(EcuSkid, SkidLocksTheDividerAndReleases) {
  const SkidRun ecu = run("0");  // the ECU decides
  EXPECT_GE(ecu.locks, 1);
  EXPECT_GE(ecu.releases, 1);  // released after the skid stopped (hysteresis + release time)
  // Locked, the ice wheel is held to the grip wheel: within the divider's 3 % plus the two
  // motors' different leakage at their different pressures (measured ~2 %; 6 % allows both).
  EXPECT_LT(ecu.maxRatioLocked, 1.06);
}

TEST(EcuSkid, PositionOneLetsTheIceWheelSpin) {
  // Forced to position 1 (differential) the flow goes where the resistance is least: the ice
  // wheel runs ahead of the grip wheel (the slip limiter caps how far: the loop's mean speed may
  // lead the expected by slip_band + slip_cut_width); locked, it is held within 6 % (above).
  const SkidRun open = run("1");
  std::printf("position 1: ice / grip wheel speed up to %.3f\n", open.maxRatioOpen);
  EXPECT_EQ(open.locks, 0);
  EXPECT_GT(open.maxRatioOpen, 1.08);
}
