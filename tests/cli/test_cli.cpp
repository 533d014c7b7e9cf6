// The command line as a user meets it: exit codes, one-line errors, no partial output,
// byte-identical reruns (docs/design.md section 4).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/harness.h"

namespace {

using gs::test::readAll;
using gs::test::runCli;
using gs::test::testTag;

std::string write(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + testTag() + "_" + name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

// Bad input of every class and format: tests/cli/test_bad_input.cpp (table in tests/README.md).

TEST(Cli, UnwritableOutputIsBadInput) {
  const std::string sc = write("ok.xml", "<scenario name=\"ok\" duration=\"0.1\"/>");
  const auto r = runCli("run " + sc + " -o /proc/grader-sim-cannot-write");
  EXPECT_EQ(r.rc, 2) << r.err;
}

TEST(Cli, HelpAndUnknownCommand) {
  EXPECT_EQ(runCli("--help").rc, 0);
  EXPECT_EQ(runCli("run --help").rc, 0);
  EXPECT_EQ(runCli("fly").rc, 2);
}

TEST(Cli, TwoRunsGiveIdenticalBytes) {
  const std::string sc = write("det.xml", R"(<scenario name="det" duration="4">
    <terrain type="flat" surface="wet_clay_loam"/><hydraulics config="single_pump_divider"/>
    <schedule><at t="0" gear="2" throttle="60" steer_deg="0" awd="1"/><at t="2" steer_deg="15" brake="0"/>
    <at t="3" gear="3"/></schedule></scenario>)");
  const std::string a = ::testing::TempDir() + testTag() + "_a", b = ::testing::TempDir() + testTag() + "_b";
  ASSERT_EQ(runCli("run " + sc + " -q -o " + a).rc, 0);
  ASSERT_EQ(runCli("run " + sc + " -q -o " + b).rc, 0);
  const std::string ca = readAll(a + "/timeseries.csv");
  EXPECT_GT(ca.size(), 1000u);
  EXPECT_TRUE(ca == readAll(b + "/timeseries.csv"));
}

TEST(Cli, EveryShippedScenarioParses) {
  for (const char* s : {"sim1", "sim2", "sim3", "flat_acceleration", "slope_hold", "platform", "ramp_climb"}) {
    const auto r = runCli(std::string("params ") + GRADER_SIM_SCENARIOS_DIR + "/" + s + ".xml");
    EXPECT_EQ(r.rc, 0) << s << ": " << r.err;
  }
}

// The four parameter values the issue found failing inside their declared ranges (issue 26): at
// the ends of the ranges as they are now, the shipped hydraulic scenarios run (exit 0); the pump's
// filling edges reversed (fill_zero at its maximum, above fill_full) are refused at the user's line.
TEST(Cli, ParameterRangeEndsRunOrAreRefusedAtTheUsersLine) {
  const std::string ends =
      "<param name=\"charge.line_volume_m3\" value=\"1e-4\"/><param name=\"hydro.newton_max_iterations\" value=\"15\"/>"
      "<param name=\"divider.loss_b_bar_per_lpm\" value=\"0\"/><hydraulics";
  for (const char* s : {"hydro_dual_pump", "hydro_platform_single", "sim1"}) {
    std::string xml = readAll(std::string(GRADER_SIM_SCENARIOS_DIR) + "/" + s + ".xml");
    const auto at = xml.find("<hydraulics");
    ASSERT_NE(at, std::string::npos) << s;
    xml.replace(at, std::string("<hydraulics").size(), ends);
    const std::string sc = write(std::string(s) + "_ends.xml", xml);
    const auto r = runCli("run " + sc + " -q -o " + ::testing::TempDir() + testTag() + "_" + s);
    EXPECT_EQ(r.rc, 0) << s << ": " << r.err;
  }
  const std::string bad = write("fill.xml", "<scenario name=\"f\" duration=\"0.1\">\n<hydraulics config=\"single_pump_divider\"/>\n"
                                            "<param name=\"pump.fill_zero_bar\" value=\"50\"/>\n</scenario>\n");
  const auto r = runCli("run " + bad + " -q -o " + ::testing::TempDir() + testTag() + "_fill");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind(bad + ":3: parameter pump.fill_zero_bar must be below pump.fill_full_bar", 0), 0u) << r.err;
}
