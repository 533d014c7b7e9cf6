// The ECU drives the dual-pump configuration too: thesis simulation 1 with dual_pump_pto, the
// front wheel torque tracks the desired within the 10 % RMS in each constant-gear phase
// (after 1 s of settling, as for the single pump in test_thesis_sims.cpp).
#include <cmath>
#include <fstream>
#include <sstream>

#include "../common/harness.h"

using namespace gs;
using namespace gs::test;

TEST(EcuDual, Simulation1TracksTheDesiredTorque) {
  std::ifstream in(std::string(GRADER_SIM_SCENARIOS_DIR) + "/sim1.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string from = "single_pump_divider";
  ASSERT_NE(xml.find(from), std::string::npos);
  xml.replace(xml.find(from), from.size(), "dual_pump_pto");
  Simulation sim(scenario("sim1dual", xml), GRADER_SIM_MODELS_DIR);
  sim.settle();
  const double phases[][2] = {{6, 10}, {11, 15}, {16, 20}, {21, 25}};  // throttle steps at 10, 15, 17, 20 s
  double se[4] = {}, sd[4] = {};
  int n[4] = {};
  while (sim.time() < 25) {
    sim.step();
    const FrontDriveSignals& h = sim.signals().hyd;
    for (int k = 0; k < 4; ++k)
      if (sim.time() >= phases[k][0] && sim.time() < phases[k][1]) {
        const double e = h.front_torque_actual_Nm - h.front_torque_desired_Nm;
        se[k] += e * e;
        sd[k] += h.front_torque_desired_Nm;
        ++n[k];
      }
  }
  for (int k = 0; k < 4; ++k) {
    ASSERT_GT(n[k], 0);
    const double rms = std::sqrt(se[k] / n[k]) / (sd[k] / n[k]);
    EXPECT_LT(rms, 0.10) << "phase " << phases[k][0] << "-" << phases[k][1] << " s";
  }
}
