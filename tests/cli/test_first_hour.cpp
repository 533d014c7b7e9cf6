// What a new user meets first: the CSV names every column once and docs/columns.md lists them;
// both replays read a run's own timeseries.csv and reproduce the run; `compare` reports the
// difference of two runs; the sample hydro-replay log runs.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../common/harness.h"
#include "sim/columns.h"
#include "sim/timeseries.h"

using namespace gs;
using namespace gs::test;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  return f;
}

// A CSV as columns of numbers by name (non-numeric cells: NaN).
std::map<std::string, std::vector<double>> readColumns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const auto h = split(line);
  std::map<std::string, std::vector<double>> c;
  while (std::getline(in, line)) {
    const auto f = split(line);
    for (std::size_t i = 0; i < h.size() && i < f.size(); ++i) c[h[i]].push_back(std::strtod(f[i].c_str(), nullptr));
  }
  return c;
}

// Mean of column y over rows with t in [a, b).
double mean(const std::map<std::string, std::vector<double>>& c, const std::string& y, double a, double b) {
  double s = 0;
  int n = 0;
  const auto& t = c.at("t_s");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a && t[i] < b) s += c.at(y)[i], ++n;
  return n ? s / n : NAN;
}

std::string runDir(const std::string& name) { return ::testing::TempDir() + testTag() + "_" + name; }

}  // namespace

TEST(Columns, EveryNameOnceWithUnitAndMeaning) {
  const auto cols = split(TimeseriesWriter::header());
  EXPECT_EQ(std::set<std::string>(cols.begin(), cols.end()).size(), cols.size()) << TimeseriesWriter::header();
  const auto docs = timeseriesColumnDocs();  // throws for a column without a meaning
  ASSERT_EQ(docs.size(), cols.size());
  EXPECT_EQ(unitOfColumn("front_torque_actual_Nm"), "N m");
  EXPECT_EQ(unitOfColumn("blade_force_N"), "N");
  EXPECT_EQ(unitOfColumn("slip_fl"), "-");
}

// docs/columns.md is what `grader-sim columns` prints: regenerate it with
// build/grader-sim columns > docs/columns.md
TEST(Columns, DocsAreCurrent) {
  std::ifstream f(std::string(GRADER_SIM_SCENARIOS_DIR) + "/../docs/columns.md");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), columnsMarkdown()) << "docs/columns.md is out of date: build/grader-sim columns > docs/columns.md";
}

// hydro-replay of a manual rig run's own timeseries.csv drives the same circuit with the logged
// stroke as command: in the steady stretch (pump held at 50 %, motors at full displacement,
// 6-8 s) the motor speed must come back. 2 %: the command is the actual stroke sampled every
// 10 ms, so only the swashplate's lag (0.1 s order) is added once more; in steady state that
// leaves the leakage difference of a slightly different pressure history.
TEST(HydroReplay, ReadsARunsOwnTimeseries) {
  const std::string sc = writeScenario("rig", R"(<scenario name="rig" duration="8">
  <terrain type="platform"/>
  <hydraulics config="single_pump_divider" control="manual"/>
  <schedule>
    <at t="0" gear="N" throttle="100" awd="1" pump_cmd_pct="0" motor_cmd_pct="100"/>
    <at t="2" pump_cmd_pct="0"/>
    <at t="4" pump_cmd_pct="50"/>
  </schedule>
</scenario>)");
  const std::string dir = runDir("rig");
  ASSERT_EQ(runCli("run " + sc + " -q -o " + dir).rc, 0);
  const auto r = runCli("hydro-replay " + dir + "/timeseries.csv -o " + dir + "/replay.csv");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto run = readColumns(dir + "/timeseries.csv"), rep = readColumns(dir + "/replay.csv");
  const double a = mean(run, "motor_speed_left_rpm", 6, 8), b = mean(rep, "motor_speed_left_rpm", 6, 8);
  EXPECT_GT(a, 100) << "the rig run did not turn the motors";
  EXPECT_NEAR(b, a, 0.02 * a);
}

// ecu-replay of an ECU run's timeseries.csv: the controller rebuilt from the logged signals asks
// for the front torque the machine's controller asked for. 2 % on the mean over 7-9 s: the log
// holds one sample per 10 ms of a 2 ms controller and the engine torque in its frames is the
// sample before (not the step before), so the replayed demand is a resampled copy (measured
// within 0.05 % on sim1).
TEST(EcuReplay, ReadsARunsOwnTimeseries) {
  const std::string sc = writeScenario("awd", R"(<scenario name="awd" duration="9">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="F3" awd="0" throttle="30" mode="work"/>
    <at t="4" awd="1"/>
    <at t="6" throttle="60"/>
  </schedule>
</scenario>)");
  const std::string dir = runDir("awd");
  ASSERT_EQ(runCli("run " + sc + " -q -o " + dir).rc, 0);
  const auto r = runCli("ecu-replay " + dir + "/timeseries.csv -o " + dir + "/ecu.csv");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto run = readColumns(dir + "/timeseries.csv"), rep = readColumns(dir + "/ecu.csv");
  ASSERT_EQ(rep.at("t_s").size(), run.at("t_s").size());
  const double a = mean(run, "front_torque_desired_Nm", 7, 9), b = mean(rep, "front_torque_desired_Nm", 7, 9);
  EXPECT_GT(a, 500) << "the run's controller asked for no front torque";
  EXPECT_NEAR(b, a, 0.02 * a);
  EXPECT_EQ(mean(rep, "active", 0, 3.5), 0) << "active before the AWD button";
}

TEST(HydroReplay, SampleLogRuns) {
  const std::string out = runDir("sample") + ".csv";
  const auto r = runCli("hydro-replay " GRADER_SIM_TEST_DATA "/hydro_replay_rig.csv -o " + out);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto c = readColumns(out);
  // Pump at 50 % of 56 cc, motors at 75 cc, no load (the row at 8 s): the pump's flow shared by
  // two motors, n_m = 0.5 x 56 x 2195 / (2 x 75) = 410 rpm. 3 %: leakage at the few bar the
  // unloaded rig needs is well under the 4 % of the nominal volumetric efficiency.
  const double n = mean(c, "motor_speed_left_rpm", 7.9, 8.1);
  EXPECT_NEAR(n, 0.5 * 56 * 2195 / (2 * 75), 0.03 * 410);
}

// compare: the summary difference of two runs is the difference of their summary.json values.
TEST(Compare, PrintsSummaryDifferences) {
  const std::string a = writeScenario("ca", "<scenario name=\"ca\" duration=\"1\"><schedule><at t=\"0\" gear=\"F1\" throttle=\"40\"/></schedule></scenario>");
  const std::string b = writeScenario("cb", "<scenario name=\"cb\" duration=\"2\"><schedule><at t=\"0\" gear=\"F1\" throttle=\"40\"/></schedule></scenario>");
  ASSERT_EQ(runCli("run " + a + " -q -o " + runDir("ca")).rc, 0);
  ASSERT_EQ(runCli("run " + b + " -q -o " + runDir("cb")).rc, 0);
  const auto r = runCli("compare " + runDir("ca") + " " + runDir("cb"));
  ASSERT_EQ(r.rc, 0) << r.err;
  std::stringstream ss(r.out);
  bool found = false;
  for (std::string line; std::getline(ss, line);) {
    std::stringstream ls(line);
    std::string key, va, vb, d;
    ls >> key >> va >> vb >> d;
    if (key == "duration_s") {
      found = true;
      EXPECT_EQ(va, "1");
      EXPECT_EQ(vb, "2");
      EXPECT_EQ(d, "1");
    }
  }
  EXPECT_TRUE(found) << r.out;
  const auto bad = runCli("compare " + runDir("ca") + " " + runDir("cb") + " --plots " + runDir("cplots") +
                          " --columns vehicle_sped_kmh");
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.err.find("did you mean vehicle_speed_kmh?"), std::string::npos) << bad.err;
}
