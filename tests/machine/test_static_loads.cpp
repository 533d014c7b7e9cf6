// Static loads from the contact normal forces: the measured machine, not the parameters.
#include "../common/harness.h"

using namespace gs;
using namespace gs::test;

TEST(StaticLoads, NormalForcesSumToWeightAndFrontShareMatches) {
  Simulation sim(scenario("static", R"(<scenario name="static" duration="3">
      <terrain type="flat" surface="concrete"/><schedule><at t="0" brake="100"/></schedule></scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  double nF = 0, nAll = 0;
  int n = 0;
  for (double t = 0; t < 3.0; t += sim.model()->opt.timestep) {
    sim.step();
    if (sim.time() > 2.0) {  // after the tyres have settled; averaged over the last second
      nF += normalFront(sim.signals());
      nAll += normalFront(sim.signals()) + normalRear(sim.signals());
      ++n;
    }
  }
  nF /= n;
  nAll /= n;
  const double weight = machineMass(sim.model()) * kG;
  // 0.5 %: the issue's bound; at rest the only other vertical forces are the tiny tyre moments.
  EXPECT_NEAR(nAll / weight, 1.0, 0.005);
  EXPECT_NEAR(machineMass(sim.model()), 16000.0, 1.0);
  // 1 point: the issue's bound (the parameter sets the share from the rigid-body moments; the
  // measured one also carries tyre compliance and frame pitch).
  EXPECT_NEAR(nF / nAll, sim.scenario().params.get("vehicle.front_axle_share"), 0.01);
}

TEST(StaticLoads, TandemSharesLoadOverABump) {
  // F1 at idle (~1.6 km/h) over a 10 cm block under the left tandem's track. A walking beam
  // pivoted midway between its wheels splits its load equally whatever the wheel heights.
  Simulation sim(scenario("bump", R"(<scenario name="bump" duration="30">
      <terrain type="flat" surface="concrete"/>
      <obstacle x_m="4" y_m="1.25" length_m="1.2" width_m="0.8" height_m="0.1"/>
      <schedule><at t="0" gear="1" throttle="0"/></schedule></scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  const int wf = sim.vehicle().ids().wheel_body[RL_F];
  double worst = 0;
  int onTop = 0;
  while (sim.time() < 30) {
    sim.step();
    const mjtNum* p = sim.data()->xpos + 3 * wf;
    const Signals& s = sim.signals();
    // The front tandem wheel is fully on the block top (centre within the flat top, not at an edge).
    if (p[0] > 3.7 && p[0] < 4.3 && p[2] > 0.70) {
      const double a = s.normal_N[RL_F], b = s.normal_N[RL_B];
      worst = std::max(worst, std::fabs(a - b) / (0.5 * (a + b)));
      ++onTop;
    }
  }
  ASSERT_GT(onTop, 50) << "the wheel never rode on the block";
  EXPECT_LT(worst, 0.10);  // the issue's 10 % (drive torque and pitch acceleration add a little)
}
