// A simulation that diverges stops with exit code 3 and one line giving the simulated time and
// the cause; what was written is closed cleanly (whole rows) and summary.json says complete:
// false with the failure's time and cause (docs/design.md section 4, exit codes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/input_error.h"
#include "../common/harness.h"

using namespace gs;
using gs::test::readAll;
using gs::test::runCli;
using gs::test::scenario;
using gs::test::testTag;

namespace {

// Steps until a SimulationError; returns it (fails the test when none comes within `t_max`).
SimulationError stepUntilFailure(Simulation& sim, double t_max) {
  try {
    while (sim.time() < t_max) sim.step();
  } catch (const SimulationError& e) {
    return e;
  }
  ADD_FAILURE() << "no SimulationError within " << t_max << " s";
  return SimulationError(-1, "none");
}

const char* kDrive =
    "<scenario name=\"div\" duration=\"3\"><hydraulics config=\"single_pump_divider\"/>"
    "<schedule><at t=\"0\" gear=\"2\" throttle=\"60\" awd=\"1\"/></schedule></scenario>";

}  // namespace

// Through the CLI: a run whose wheel speeds pass the divergence threshold (sim.max_dof_speed, set
// low here so that top gear crosses it: 10 rad/s at the wheels = 24 km/h) stops at that time.
TEST(Divergence, CliExitThreeLineSummaryAndWholeRows) {
  const std::string sc = gs::test::writeScenario("runaway", R"(<scenario name="runaway" duration="60">
    <param name="sim.max_dof_speed" value="10"/>
    <schedule><at t="0" gear="6" throttle="100"/></schedule></scenario>)");
  const std::string out = ::testing::TempDir() + testTag() + "_out";
  std::system(("rm -rf '" + out + "'").c_str());
  const auto r = runCli("run " + sc + " -q -o " + out);
  const std::string& msg = r.err;
  ASSERT_EQ(r.rc, 3) << msg;
  double t_fail = 0;
  ASSERT_EQ(std::sscanf(msg.c_str(), "simulation failed at t=%lf s: runaway velocity", &t_fail), 1) << msg;
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1) << msg;
  EXPECT_GT(t_fail, 1.0);
  EXPECT_LT(t_fail, 60.0);

  const nlohmann::json j = nlohmann::json::parse(readAll(out + "/summary.json"));
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_NEAR(j["failure"]["t_s"].get<double>(), t_fail, 1e-3);
  EXPECT_NE(j["failure"]["cause"].get<std::string>().find("runaway velocity"), std::string::npos);

  // timeseries.csv: every row whole (as many fields as the header, newline-terminated), the last
  // one no later than the failure.
  const std::string csv = readAll(out + "/timeseries.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto fields = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  double last_t = -1;
  while (std::getline(in, line)) {
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), fields) << "row " << rows;
    last_t = std::stod(line);
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_LE(last_t, t_fail + 1e-9);
  EXPECT_GT(last_t, t_fail - 0.05);  // written up to the last output sample before the failure
}

// Drives for 0.5 s, lets `corrupt` break the state, steps on: the failure must come at once.
static void expectFailureAfter(const char* name, const std::function<void(Simulation&)>& corrupt) {
  Simulation sim(scenario(name, kDrive), GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 0.5) sim.step();
  corrupt(sim);
  const SimulationError e = stepUntilFailure(sim, 1.0);
  EXPECT_NEAR(e.t_s, 0.5, 0.01) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("simulation failed at t=", 0), 0u);
  std::printf("%s\n", e.what());
}

// NaN in a wheel's speed: MuJoCo finds it first (mj_checkVel), warns and resets mjData to time 0;
// the run must still stop, at the time the step would have ended, not at 0 or after the reset.
TEST(Divergence, NanInAWheelSpeedIsASimulationFailure) {
  expectFailureAfter("nan_wheel", [](Simulation& sim) {
    const int j = mj_name2id(sim.model(), mjOBJ_JOINT, "wheel_rl_f");
    ASSERT_GE(j, 0);
    sim.data()->qvel[sim.model()->jnt_dofadr[j]] = std::numeric_limits<double>::quiet_NaN();
  });
}

// NaN in the hydrostatic circuit's state (a line pressure): the plugin stops the run.
TEST(Divergence, NanInTheHydraulicStateIsASimulationFailure) {
  expectFailureAfter("nan_hydro", [](Simulation& sim) {
    ASSERT_GT(sim.model()->nuserdata, 0);
    sim.data()->userdata[1] = std::numeric_limits<double>::quiet_NaN();  // CircuitState::p[0]
  });
}

// A runaway body velocity (what a blown-up contact produces) is caught at the step it appears
// (MuJoCo's bad-acceleration warning; it too resets mjData).
TEST(Divergence, RunawayVelocityIsASimulationFailure) {
  expectFailureAfter("runaway_body", [](Simulation& sim) { sim.data()->qvel[2] = 1e7; });  // free joint, vertical [m/s]
}
