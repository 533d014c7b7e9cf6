// Parameter sweeps (src/sweep): strict parsing, substitution on the parsed scenario, grid order,
// results byte-identical whatever the thread count, shards that merge to the same bytes, CLI.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "core/input_error.h"
#include "../common/harness.h"
#include "sweep/sweep.h"

using namespace gs;
using namespace gs::test;

namespace {

const char* kBase = R"(<scenario name="base" duration="1.5" output_dt="0.05">
  <terrain type="slope" grade_percent="5" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule><at t="0" gear="1" throttle="100" awd="0"/><at t="1" throttle="80"/></schedule>
</scenario>)";

std::string dir() { return ::testing::TempDir() + testTag(); }

std::string writeSweep(const std::string& body) {
  const std::string base = dir() + "_base.xml";
  std::ofstream(base) << kBase;
  const std::string p = dir() + "_sweep.xml";
  std::ofstream(p) << "<sweep name=\"s\" base=\"" << base << "\">\n" << body << "</sweep>\n";
  return p;
}

std::string errorOf(const std::string& body) {
  const std::string p = writeSweep(body);
  try {
    expandSweep(loadSweep(p, GRADER_SIM_MODELS_DIR));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Sweep, StrictParsingNamesFileAndLine) {
  const std::string f = dir() + "_sweep.xml";
  EXPECT_EQ(errorOf("<vary name=\"terrain.grade\" values=\"1\"/>\n").rfind(f + ":2: unknown sweep field (got \"terrain.grade\"", 0), 0u);
  EXPECT_EQ(errorOf("<vary name=\"terrain.grade_percent\" values=\"5 150\"/>\n"),
            f + ":2: terrain.grade_percent out of range (got 150, expected -100 .. 100)");
  EXPECT_NE(errorOf("<vary name=\"terrain.surface\" values=\"dry_clay_loam mud\"/>\n").find(":2: unknown surface (got \"mud\""), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"param:vehicle.mass_kg\" values=\"1\"/>\n").find(f + ":2:"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"param:no.such_param\" values=\"1\"/>\n").find(f + ":2:"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"schedule.gear\" values=\"1 7\"/>\n").find(":2: schedule.gear out of range (got 7"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"schedule.mode\" values=\"fly\"/>\n").find(":2: unknown mode"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"hydraulics.config\" values=\"triple\"/>\n").find(":2: unknown hydraulics config"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"schedule.awd\" values=\"0 0\"/>\n").find(":2: duplicate value"), std::string::npos);
  EXPECT_NE(errorOf("<output column=\"wall_time_s\"/>\n").find(":2: wall-time columns go to timing.csv"), std::string::npos);
  EXPECT_NE(errorOf("<output column=\"speed\"/>\n").find(":2: unknown output column (got \"speed\""), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"x\" values=\"1\" step=\"2\"/>\n").find(":2: give either values or from/to/step"), std::string::npos);
  EXPECT_NE(errorOf("<bogus/>\n").find(":2: unknown element (got <bogus>"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"schedule.load_speed_kmh\" values=\"2 41\"/>\n").find(":2: schedule.load_speed_kmh out of range (got 41"), std::string::npos);
  EXPECT_NE(errorOf("<vary name=\"schedule.hill_start\" values=\"1 3\"/>\n").find(":2: schedule.hill_start out of range (got 3"), std::string::npos);
  // <bisect>: range, resolution, pass columns, one only, not also varied.
  const char* bis = "<bisect name=\"terrain.grade_percent\" from=\"0\" to=\"30\" resolution=\"0.5\" pass=\"climbed\"/>\n";
  EXPECT_EQ(errorOf(bis), "");
  EXPECT_NE(errorOf("<bisect name=\"terrain.grade_percent\" from=\"10\" to=\"5\" resolution=\"0.5\" pass=\"climbed\"/>\n").find(":2: bad bisection (got from=10 to=5"), std::string::npos);
  EXPECT_NE(errorOf("<bisect name=\"terrain.grade_percent\" from=\"0\" to=\"150\" resolution=\"1\" pass=\"climbed\"/>\n").find(":2: terrain.grade_percent out of range (got 150"), std::string::npos);
  EXPECT_NE(errorOf("<bisect name=\"terrain.grade_percent\" from=\"0\" to=\"30\" resolution=\"1\" pass=\"climbed speed<3\"/>\n").find(":2: unknown output column (got \"speed\""), std::string::npos);
  EXPECT_NE(errorOf("<bisect name=\"terrain.grade_percent\" from=\"0\" to=\"30\" resolution=\"1\" pass=\"rollback_m<x\"/>\n").find(":2: "), std::string::npos);
  EXPECT_NE(errorOf(std::string(bis) + bis).find(":3: duplicate <bisect>"), std::string::npos);
  EXPECT_NE(errorOf(std::string("<vary name=\"terrain.grade_percent\" values=\"1\"/>\n") + bis).find(":3: the bisected field is also varied"), std::string::npos);
  // The base has no draft: a load car is accepted, a load car with a fixed draft is not.
  EXPECT_EQ(errorOf("<vary name=\"schedule.load_speed_kmh\" values=\"2\"/>\n"), "");
  EXPECT_NE(errorOf("<vary name=\"schedule.load_speed_kmh\" values=\"2\"/>\n<vary name=\"schedule.blade_force_N\" values=\"5000\"/>\n")
                .find(":3: blade_force_N and load_speed_kmh both set"), std::string::npos);
  // A combination that only fails together: a grade on flat terrain.
  EXPECT_NE(errorOf("<vary name=\"terrain.type\" values=\"slope flat\"/>\n").find("grade_percent needs type slope or ramp"), std::string::npos);
  EXPECT_EQ(errorOf("<vary name=\"terrain.type\" values=\"slope flat\"/>\n<vary name=\"terrain.grade_percent\" values=\"0\"/>\n"), "");
}

TEST(Sweep, GridOrderAndSubstitutions) {
  const SweepSpec sp = loadSweep(writeSweep(
      "<vary name=\"param:vehicle.mass_kg\" values=\"16000 18000\"/>\n"
      "<vary name=\"terrain.surface\" values=\"ice wet_sand\"/>\n"
      "<vary name=\"schedule.awd\" values=\"0 1\"/>\n"
      "<vary name=\"terrain.grade_percent\" from=\"2\" to=\"3\" step=\"0.5\"/>\n"), GRADER_SIM_MODELS_DIR);
  const auto runs = expandSweep(sp);
  ASSERT_EQ(runs.size(), 2u * 2 * 2 * 3);
  EXPECT_EQ(runs[0].name, "s_0000");
  EXPECT_EQ(runs[23].name, "s_0023");
  // Last <vary> fastest.
  EXPECT_EQ(runs[1].values, (std::vector<std::string>{"16000", "ice", "0", "2.5"}));
  EXPECT_EQ(runs[3].values, (std::vector<std::string>{"16000", "ice", "1", "2"}));
  EXPECT_EQ(runs[12].values[0], "18000");
  EXPECT_DOUBLE_EQ(sweepScenario(sp, runs[12]).params.get("vehicle.mass_kg"), 18000);
  EXPECT_DOUBLE_EQ(sweepScenario(sp, runs[1]).terrain.grade_percent, 2.5);
  EXPECT_EQ(sweepScenario(sp, runs[6]).terrain.left.name, "wet_sand");
  EXPECT_EQ(sweepScenario(sp, runs[6]).terrain.right.name, "wet_sand");
  EXPECT_DOUBLE_EQ(sweepScenario(sp, runs[6]).terrain.left.mu, sweepScenario(sp, runs[6]).params.get("surface.wet_sand.mu"));
  // Schedule channels apply to every row; the others keep their schedule.
  const Scenario sc3 = sweepScenario(sp, runs[3]);
  for (const ScheduleRow& r : sc3.schedule.rows()) EXPECT_TRUE(r.in.awd);
  EXPECT_DOUBLE_EQ(sc3.schedule.rows().back().in.throttle_pct, 80);
  // A parameter override of a surface preset reaches the base's surface.
  const SweepSpec sp2 = loadSweep(writeSweep("<vary name=\"param:surface.dry_clay_loam.mu\" values=\"0.4\"/>\n"), GRADER_SIM_MODELS_DIR);
  EXPECT_DOUBLE_EQ(sweepScenario(sp2, expandSweep(sp2)[0]).terrain.left.mu, 0.4);
}

TEST(Sweep, SameBytesWhateverThreadsAndShards) {
  const SweepSpec sp = loadSweep(writeSweep(
      "<vary name=\"hydraulics.config\" values=\"none single_pump_divider\"/>\n"
      "<vary name=\"schedule.awd\" values=\"0 1\"/>\n"
      "<output column=\"displacement_x_m\"/><output column=\"max_speed_kmh\"/>"
      "<output column=\"mean_traction_front_N\"/><output column=\"hydraulic_efficiency\"/>\n"), GRADER_SIM_MODELS_DIR);
  const auto runs = expandSweep(sp);
  SweepOptions o;
  o.quiet = true;
  o.jobs = 1;
  o.out_dir = dir() + "_j1";
  runSweep(sp, runs, o);
  o.jobs = 2;
  o.out_dir = dir() + "_j2";
  runSweep(sp, runs, o);
  const std::string a = readAll(dir() + "_j1/sweep.csv");
  EXPECT_EQ(a, readAll(dir() + "_j2/sweep.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 5);
  EXPECT_EQ(a.find("run,name,hydraulics.config,schedule.awd,complete,displacement_x_m"), 0u);
  o.shards = 3;
  std::vector<std::string> dirs;
  for (int s = 2; s >= 0; --s) {
    o.shard = s;
    o.jobs = 1;
    o.out_dir = dir() + "_shard" + std::to_string(s);
    runSweep(sp, runs, o);
    dirs.push_back(o.out_dir);
  }
  mergeSweeps(dirs, dir() + "_merged");
  EXPECT_EQ(a, readAll(dir() + "_merged/sweep.csv"));
  dirs.pop_back();
  EXPECT_THROW(mergeSweeps(dirs, dir() + "_merged2"), InputError);  // a shard missing
}

TEST(Sweep, CliExitCodes) {
  const std::string bad = writeSweep("<vary name=\"terrain.grade_percent\" values=\"5 150\"/>\n");
  const std::string out = dir() + "_cli";
  ASSERT_EQ(std::system(("rm -rf " + out + " " + out + "_m " + out + "_full").c_str()), 0);  // no stale shards
  auto rc = [](const std::string& cmd) { return WEXITSTATUS(std::system(cmd.c_str())); };
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " sweep " + bad + " -o " + out + " 2>/dev/null"), 2);
  const std::string good = writeSweep("<vary name=\"schedule.throttle\" values=\"50 100\"/>\n");
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " sweep " + good + " -q -j 2 --shard 1/2 -o " + out), 0);
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " sweep " + good + " -q --shard 2/2 -o " + out + " 2>/dev/null"), 2);
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " merge " + out + " -o " + out + "_m 2>/dev/null"), 2);  // shard 0 missing
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " sweep " + good + " -q --shard 0/2 -o " + out), 0);
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " merge " + out + " -o " + out + "_m >/dev/null"), 0);
  EXPECT_EQ(rc(std::string(GRADER_SIM_BIN) + " sweep " + good + " -q -o " + out + "_full"), 0);
  EXPECT_EQ(readAll(out + "_m/sweep.csv"), readAll(out + "_full/sweep.csv"));
}

// What a cluster does to shards: a task killed mid-run, a task requeued after it finished, two
// writers racing on one shard. merge must name what is missing and never merge rows it cannot trust.
TEST(Sweep, MergeRefusesKilledShardsAndReportsRewrites) {
  const SweepSpec sp = loadSweep(writeSweep("<vary name=\"schedule.throttle\" values=\"40 60 80 100\"/>\n"), GRADER_SIM_MODELS_DIR);
  const auto runs = expandSweep(sp);
  ASSERT_EQ(std::system(("rm -rf " + dir() + "_k*").c_str()), 0);
  SweepOptions o;
  o.quiet = true;
  o.jobs = 1;
  o.shards = 2;
  std::vector<std::string> dirs;
  for (int s = 0; s < 2; ++s) {
    o.shard = s;
    o.out_dir = dir() + "_k" + std::to_string(s);
    runSweep(sp, runs, o);
    dirs.push_back(o.out_dir);
  }
  EXPECT_TRUE(mergeSweeps(dirs, dir() + "_kmerged").empty());
  const std::string whole = readAll(dir() + "_kmerged/sweep.csv");

  // Shard 1 runs again (a requeued task): same rows, so merge goes on and says so.
  o.shard = 1;
  runSweep(sp, runs, o);
  auto warn = mergeSweeps(dirs, dir() + "_kmerged");
  ASSERT_EQ(warn.size(), 1u);
  EXPECT_NE(warn[0].find("shard 1 written 2 times"), std::string::npos) << warn[0];
  EXPECT_EQ(readAll(dir() + "_kmerged/sweep.csv"), whole);

  // Shard 1 again, killed (SIGKILL) mid-run: the earlier complete mark must not survive it.
  const std::string mark = dirs[1] + "/shard.json";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    runSweep(sp, runs, o);
    _exit(0);
  }
  // The mark goes before the first run starts and comes back after the last (two runs of 1.5 s
  // simulated, hundreds of ms at least): polling every ms cannot miss the gap.
  const auto t0 = std::chrono::steady_clock::now();
  while (exists(mark) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(child, SIGKILL);
  int st = 0;
  waitpid(child, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st)) << "the shard finished before it could be killed";
  try {
    mergeSweeps(dirs, dir() + "_kmerged2");
    ADD_FAILURE() << "merge accepted a killed shard";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the shard did not finish"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(exists(dir() + "_kmerged2/sweep.csv"));

  // Two writers of one shard at once: sweep.csv from one, shard.json from the other.
  runSweep(sp, runs, o);
  {
    std::ofstream f(dirs[1] + "/sweep.csv", std::ios::app);
    f << "1,s_0001,60,1\n";
  }
  try {
    mergeSweeps(dirs, dir() + "_kmerged2");
    ADD_FAILURE() << "merge accepted a sweep.csv its shard.json does not describe";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not match its shard.json"), std::string::npos) << e.what();
  }
  // A rewrite whose rows differ from the first write (a different binary between the attempts):
  // the history is edited to say so, as the real case cannot be made on purpose.
  runSweep(sp, runs, o);
  std::string meta = readAll(mark);
  const auto at = meta.find("\"sweep_csv_fnv1a64\": \"", meta.find("\"writes\""));
  ASSERT_NE(at, std::string::npos);
  meta[at + 22] = meta[at + 22] == '0' ? '1' : '0';
  std::ofstream(mark) << meta;
  try {
    mergeSweeps(dirs, dir() + "_kmerged2");
    ADD_FAILURE() << "merge accepted a shard written twice with different rows";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("with different results"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(exists(dir() + "_kmerged2/sweep.csv"));

  // Shard 0 re-run after the base scenario was edited: its rows are not of the same sweep.
  std::remove(mark.c_str());
  runSweep(sp, runs, o);
  EXPECT_TRUE(mergeSweeps(dirs, dir() + "_kmerged2").empty());
  std::ofstream(dir() + "_base.xml", std::ios::app) << "<!-- edited -->\n";
  o.shard = 0;
  o.out_dir = dirs[0];
  runSweep(sp, runs, o);
  try {
    mergeSweeps(dirs, dir() + "_kmerged3");
    ADD_FAILURE() << "merge accepted shards of different inputs";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("base scenario, a params file, the models or the program"), std::string::npos) << e.what();
  }
}

// The fingerprint covers every input a run reads (issue 26): a <params file> the base names, and
// the models (another GRADER_SIM_MODELS with a different grader.xml). Either edited between two
// shards: merge refuses; nothing edited: it merges.
TEST(Sweep, FingerprintCoversParamsFilesAndModels) {
  const std::string params = dir() + "_p.xml", models = dir() + "_models";
  std::ofstream(params) << "<params><param name=\"vehicle.mass_kg\" value=\"16000\"/></params>\n";
  const std::string base = dir() + "_fbase.xml", file = dir() + "_fsweep.xml";
  std::ofstream(base) << "<scenario name=\"b\" duration=\"0.2\"><params file=\"" + params + "\"/></scenario>\n";
  std::ofstream(file) << "<sweep name=\"f\" base=\"" + base + "\">\n<vary name=\"schedule.throttle\" values=\"40 60\"/>\n</sweep>\n";
  ASSERT_EQ(std::system(("rm -rf " + dir() + "_f[01] " + models + " && cp -r " GRADER_SIM_MODELS_DIR " " + models).c_str()), 0);
  SweepOptions o;
  o.quiet = true;
  o.shards = 2;
  o.models_dir = models;
  const std::vector<std::string> dirs = {dir() + "_f0", dir() + "_f1"};
  auto shard = [&](int s) {
    const SweepSpec sp = loadSweep(file, models);
    o.shard = s;
    o.out_dir = dirs[s];
    runSweep(sp, expandSweep(sp), o);
  };
  auto refused = [&](const char* what) {
    try {
      mergeSweeps(dirs, dir() + "_fmerged");
      ADD_FAILURE() << "merge accepted shards after " << what << " changed";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("changed between shards"), std::string::npos) << e.what();
    }
  };
  shard(0);
  shard(1);
  EXPECT_NO_THROW(mergeSweeps(dirs, dir() + "_fmerged"));
  std::ofstream(params, std::ios::app) << "<!-- edited -->\n";
  shard(1);
  refused("a params file");
  shard(0);  // both after the edit again
  EXPECT_NO_THROW(mergeSweeps(dirs, dir() + "_fmerged"));
  std::ofstream(models + "/grader.xml", std::ios::app) << "<!-- edited -->\n";
  shard(1);
  refused("the models");
}

// <bisect> against an analytic boundary: in neutral the engine settles at the governor's desired
// speed 800 + 14 throttle rpm (thesis eq. 3.1, checked to 1 % in the driveline tests), so
// "final_engine_speed_rpm<1500" passes below throttle 50 % and fails above. The bracket must hold
// 50 (to 1 %: 15 rpm of the governor's steady error is about 1 % throttle) and be at most the
// resolution wide; ends that both pass give lower_bound, a first end that fails gives none.
TEST(Sweep, BisectionBracketsAnAnalyticBoundary) {
  auto run = [](const std::string& pass) {
    const SweepSpec sp = loadSweep(writeSweep(
        "<vary name=\"schedule.gear\" values=\"0\"/>\n"
        "<bisect name=\"schedule.throttle\" from=\"0\" to=\"100\" resolution=\"2\" pass=\"" + pass + "\"/>\n"
        "<output column=\"final_engine_speed_rpm\"/>\n"), GRADER_SIM_MODELS_DIR);
    SweepOptions o;
    o.quiet = true;
    o.jobs = 2;
    o.out_dir = dir() + "_bisect";
    runSweep(sp, expandSweep(sp), o);
    std::istringstream is(readAll(o.out_dir + "/sweep.csv"));
    std::string header, row;
    std::getline(is, header);
    std::getline(is, row);
    // The outputs, then every run's event counts (docs/events.md).
    EXPECT_EQ(header.substr(0, header.find(",events_")),
              "run,name,schedule.gear,schedule.throttle,schedule.throttle_fail,bisect_result,bisect_runs,bisect_failed,complete,final_engine_speed_rpm");
    EXPECT_NE(header.find(",events_defects,events_axle_fight,"), std::string::npos);
    std::vector<std::string> c;
    std::stringstream rs(row);
    for (std::string x; std::getline(rs, x, ',');) c.push_back(x);
    c.resize(10);
    return c;
  };
  const auto ok = run("final_engine_speed_rpm<1500");
  EXPECT_EQ(ok[5], "ok");
  const double lo = std::stod(ok[3]), hi = std::stod(ok[4]);
  EXPECT_LE(lo, 50.0 + 1.0);
  EXPECT_GE(hi, 50.0 - 1.0);
  EXPECT_LE(hi - lo, 2.0);
  EXPECT_EQ(ok[6], "8");  // both ends, then widths 50, 25, 12.5, 6.25, 3.125, 1.5625: 6 more
  EXPECT_EQ(ok[7], "0");
  EXPECT_LT(std::stod(ok[9]), 1500);  // outputs are the passing run's
  const auto all = run("final_engine_speed_rpm<3000");
  EXPECT_EQ(all[5], "lower_bound");
  EXPECT_EQ(all[3], "100");
  const auto none = run("final_engine_speed_rpm<500");
  EXPECT_EQ(none[5], "none");
  EXPECT_EQ(none[3], "");
}
