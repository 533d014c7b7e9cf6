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

// Every run writes events.csv and counts it in summary.json; `run` prints the one-line count;
// `grader-sim events DIR` prints the table; a run with a model used outside its stated validity
// (here a tyre rating lowered below the machine's static wheel loads, ~23-28 kN) is complete but
// exits 6 with a warning and says so in summary.json (docs/events.md).
TEST(Cli, EventsFileLineTableAndOutOfRangeExit) {
  const std::string body = R"(<terrain type="flat" surface="dry_clay_loam"/><hydraulics config="single_pump_divider"/>
    <schedule><at t="0" gear="1" throttle="40" awd="1"/></schedule></scenario>)";
  const std::string ok = write("ev.xml", "<scenario name=\"ev\" duration=\"2\">" + body);
  const std::string dir = ::testing::TempDir() + testTag() + "_ev";
  auto r = runCli("run " + ok + " -o " + dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("  events: "), std::string::npos) << r.out;
  const std::string csv = readAll(dir + "/events.csv");
  EXPECT_EQ(csv.rfind("start_s,end_s,duration_s,kind,where,tag,peak,peak_unit,defect,explanation\n", 0), 0u);
  EXPECT_NE(readAll(dir + "/summary.json").find("\"events\""), std::string::npos);
  r = runCli("events " + dir);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("awd_state"), std::string::npos) << r.out;  // the controller engaging
  EXPECT_EQ(runCli("events " + dir + " --kind axel_fight").rc, 2);
  EXPECT_EQ(runCli("events " + dir + "_missing").rc, 2);

  const std::string low = write("evlow.xml", "<scenario name=\"evlow\" duration=\"1\">"
                                             "<param name=\"events.tyre_rated_load_N\" value=\"10000\"/>" + body);
  r = runCli("run " + low + " -q -o " + dir + "_low");
  EXPECT_EQ(r.rc, 6) << r.err;
  EXPECT_NE(r.err.find("warning: "), std::string::npos);
  EXPECT_NE(r.err.find("out_of_range"), std::string::npos);
  const std::string sum = readAll(dir + "_low/summary.json");
  EXPECT_NE(sum.find("\"models_in_range\": false"), std::string::npos) << sum;
  EXPECT_NE(sum.find("\"complete\": true"), std::string::npos);
}

// Quick what-ifs: `run --set NAME=VALUE --duration S` applies a parameter, a scenario field or a
// schedule channel after the file, with the file's checks and one-line messages (naming --set),
// and says so in summary.json; `sweep --set` on every run.
TEST(Cli, SetAndDurationWithoutEditingTheFile) {
  const std::string sc = write("whatif.xml", R"(<scenario name="whatif" duration="6">
    <terrain type="flat" surface="dry_clay_loam"/><hydraulics config="none"/>
    <schedule><at t="0" gear="2" throttle="40"/><at t="5" throttle="60"/></schedule></scenario>)");
  const std::string dir = ::testing::TempDir() + testTag() + "_whatif";
  auto r = runCli("run " + sc + " -q -o " + dir + " --set vehicle.mass_kg=18000 --set hydraulics.config=dual_pump_pto"
                  " --set schedule.throttle=70 --duration 1.5");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string sum = readAll(dir + "/summary.json");
  EXPECT_NE(sum.find("\"duration_s\": 1.5"), std::string::npos) << sum;
  EXPECT_NE(sum.find("\"hydraulics\": \"dual_pump_pto\""), std::string::npos);
  EXPECT_NE(sum.find("\"vehicle.mass_kg=18000\""), std::string::npos);
  const std::string csv = readAll(dir + "/timeseries.csv");
  EXPECT_NE(csv.find("\n1.5000,70,"), std::string::npos) << "throttle 70 % on every row, to the new end";
  r = runCli("run " + sc + " -o " + dir + "_bad --set vehicle.mas_kg=1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("--set: unknown parameter or field (got \"vehicle.mas_kg\"", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("did you mean vehicle.mass_kg?"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  r = runCli("run " + sc + " -o " + dir + "_bad --set vehicle.mass_kg=1");
  EXPECT_EQ(r.err.rfind("--set: parameter vehicle.mass_kg out of range (got 1", 0), 0u) << r.err;
  EXPECT_EQ(runCli("run " + sc + " -o " + dir + "_bad --set terrain.grade_percent=5").rc, 2);  // needs a slope
  struct stat st;
  EXPECT_NE(::stat((dir + "_bad").c_str(), &st), 0) << "nothing written on bad input";

  const std::string sw = write("whatif_sweep.xml", "<sweep name=\"ws\" base=\"" + sc + "\"><vary name=\"schedule.gear\" values=\"1 2\"/>"
                                                   "<output column=\"duration_s\"/></sweep>");
  r = runCli("sweep " + sw + " -q -j 1 -o " + dir + "_sweep --set duration=1");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string rows = readAll(dir + "_sweep/sweep.csv");
  EXPECT_NE(rows.find("\n0,ws_0000,1,1,1,"), std::string::npos) << rows;
}

// Typos get a "did you mean": an option of the subcommand, an option before the subcommand, a
// value of a scenario field (README exit codes: one line, exit 2).
TEST(Cli, OptionTyposGetDidYouMean) {
  const std::string sc = write("typo.xml", R"(<scenario name="typo" duration="1"><hydraulics config="single_pump"/></scenario>)");
  auto r = runCli("run " + sc + " --plot");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("grader-sim run: unknown option (got \"--plot\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean --plots?"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  r = runCli("-o /tmp/x run " + sc);
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("grader-sim: options go after the subcommand (got \"-o\" before \"run\"", 0), 0u) << r.err;
  r = runCli("run " + sc);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("did you mean single_pump_divider?"), std::string::npos) << r.err;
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
