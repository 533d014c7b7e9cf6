// Driving over every join of a road profile (the shipped ramp, a profile of several grades): the
// front and rear normal forces move only as the grade explains. Bound: within the quasi-static
// loads of the straights either side of a join (measured in the same run, machine wholly on the
// straight) widened by 3 %: the vertical-curve and pitch dynamics measured 1.6 % at most (v^2/R at
// 4.5 km/h on the 20 m curve is 0.8 % of g); the old box ramp's joins dipped 16-29 %.
#include <algorithm>
#include <vector>

#include "../common/harness.h"
#include "sim/scene_builder.h"

using namespace gs;
using namespace gs::test;

namespace {

// Tandem-centre x reach of the machine: rear tyres behind it, front tyres ahead (grader.xml).
constexpr double kRearReach_m = 0.76 + 0.66, kFrontReach_m = 6.1 + 0.66, kTolerance = 0.03;

void checkJoins(Simulation& sim, double duration_s) {
  std::vector<double> x, nf, nr;
  for (double t = 0; t < duration_s; t += sim.model()->opt.timestep) {
    sim.step();
    x.push_back(sim.signals().x_m);
    nf.push_back(normalFront(sim.signals()));
    nr.push_back(normalRear(sim.signals()));
  }
  const RoadProfile& road = *sim.scenario().terrain.road;
  // The straights between curves, as tandem-x windows with the whole machine on them.
  std::vector<std::pair<double, double>> windows;
  double start = -1e9;
  for (const auto& c : road.curves()) {
    if (c.half_m == 0) continue;
    windows.push_back({std::max(start + kRearReach_m, 3.0), c.x_m - c.half_m - kFrontReach_m});
    start = c.x_m + c.half_m;
  }
  windows.push_back({start + kRearReach_m, start + kRearReach_m + 1});
  // The joins the run reached (the ramp's last one lies beyond a 60 s climb): at least two.
  const double reached = *std::max_element(x.begin(), x.end());
  while (!windows.empty() && windows.back().first > reached) windows.pop_back();
  ASSERT_GE(windows.size(), 3u);
  std::vector<std::pair<double, double>> plateau;  // mean front, rear on each window
  for (const auto& [a, b] : windows) {
    double f = 0, r = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] >= a && x[i] <= b) f += nf[i], r += nr[i], ++n;
    ASSERT_GT(n, 0) << "the run never reached the straight at x = " << a;
    plateau.push_back({f / n, r / n});
  }
  for (std::size_t k = 0; k + 1 < windows.size(); ++k) {
    const auto [f0, r0] = plateau[k];
    const auto [f1, r1] = plateau[k + 1];
    double fmin = 1e12, fmax = 0, rmin = 1e12, rmax = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] > windows[k].first && x[i] < windows[k + 1].first) {
        fmin = std::min(fmin, nf[i]), fmax = std::max(fmax, nf[i]);
        rmin = std::min(rmin, nr[i]), rmax = std::max(rmax, nr[i]);
      }
    EXPECT_GE(fmin, std::min(f0, f1) * (1 - kTolerance)) << "front dip at join " << k;
    EXPECT_LE(fmax, std::max(f0, f1) * (1 + kTolerance)) << "front peak at join " << k;
    EXPECT_GE(rmin, std::min(r0, r1) * (1 - kTolerance)) << "rear dip at join " << k;
    EXPECT_LE(rmax, std::max(r0, r1) * (1 + kTolerance)) << "rear peak at join " << k;
  }
}

}  // namespace

TEST(TerrainJoins, ShippedRampHasNoSeams) {
  Scenario sc = loadScenario(std::string(GRADER_SIM_MODELS_DIR) + "/../scenarios/ramp_climb.xml", GRADER_SIM_MODELS_DIR);
  Simulation sim(sc, GRADER_SIM_MODELS_DIR);
  checkJoins(sim, 60);
}

TEST(TerrainJoins, ProfileOfSeveralGradesHasNoSeams) {
  Simulation sim(scenario("profile", R"(<scenario name="profile" duration="80">
      <terrain type="profile" surface="dry_clay_loam">
        <point x_m="12" z_m="0"/><point x_m="32" z_m="2"/><point x_m="52" z_m="2"/>
        <point x_m="72" z_m="0.8"/><point x_m="92" z_m="0.8"/>
      </terrain><hydraulics config="none"/>
      <schedule><at t="0" gear="1" throttle="100"/></schedule></scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  checkJoins(sim, 80);
}
