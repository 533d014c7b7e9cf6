// Gradeability two ways against the closed forms (issue 14, item 2), bracketed by the sweep's
// bisection (<bisect>) to 0.5 % grade on custom surfaces with rolling resistance c = 0.02:
//   steady climb: a rolling start at F1's full-throttle speed (~4.5 km/h) onto a 15 m slope
//                 (scenarios/experiments/ramp_base.xml); passes when it reaches the top;
//   hill start:   from rest on a whole-plane slope, the operator's hill start (brakes on until the
//                 drive holds the machine, inching pedal feathered against wheel spin,
//                 src/operator/hill_start.h; scenarios/experiments/slope_base.xml); passes when it
//                 still climbs after 20 s and rolled back less than 0.1 m.
//
// Closed form, rear drive (front axle undriven), machine facing uphill on grade angle a:
//   geometry: wheelbase L = 6.1 m (front axle to tandem centre), CG a_f = 0.7 L = 4.27 m behind
//   the front axle (vehicle.front_axle_share 0.30), CG height h = 1.3 m.
//   Moments about the front contact line (ground forces there have no arm):
//     N_r L = m g (a_f cos a + h sin a),   N_f = m g cos a - N_r = m g ((L - a_f) cos a - h sin a) / L.
//   The tyre model's rolling resistance is a moment c N R on each rolling wheel
//   (src/tyre/README.md T11). On the driven tandem wheels it only costs sprocket torque; the
//   contact force there saturates at mu N_r. The undriven front wheels must be pushed through
//   their rolling moment: a ground force c N_f against the motion. Steady limit along the slope:
//     mu N_r = m g sin a + c N_f   =>   tan a = (mu a_f - c (L - a_f)) / (L - (mu + c) h)
//   mu 0.3: 21.9 %, mu 0.6: 47.7 %.
// All-wheel drive: every contact can saturate at mu N, so the limit is tan a = mu (rolling moments
// cost torque only); the reference mu - c (28 %, 58 %) lies below that by c, and the
// hydrostatic front drive is torque and pressure limited, so the machine reaches about mu - c.
//
// Tolerance 10 % (the issue's): the tyre's traction peak is reached at a finite slip that the
// machine must hold steadily, the CG height is the model's to within a few cm, and the bisection
// resolution is 0.5 % grade (2 % of 22 %).
//
// Cost in Release (2 threads, one per friction; each bisection 7-8 runs of 20 s (hill start) or
// 35 s (climb) simulated): measured on a shared, loaded 2-core machine 33 s (RWD climb), 16 s (RWD
// hill start), 25 s (AWD climb), 1.4 s (the hill-start check).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../common/harness.h"
#include "sim/runner.h"
#include "sweep/sweep.h"

using namespace gs;
using namespace gs::test;

namespace {

constexpr double kRR = 0.02, kL = 6.1, kA = 0.7 * 6.1, kH = 1.3;

double rearDriveClosedForm(double mu) { return (mu * kA - kRR * (kL - kA)) / (kL - (mu + kRR) * kH); }

const std::string kExperiments = std::string(GRADER_SIM_SCENARIOS_DIR) + "/experiments/";

struct Limit {
  double grade = NAN;  // steepest passing grade [%]
  std::string result;  // ok / lower_bound / none
  double rollback_m = NAN;
  std::string failed;  // runs of the bisection that diverged
};

// Steepest grade at friction mu, by bisection in [lo, hi] % to 0.5 %, on the experiment base
// `base` (slope_base.xml: hill start; ramp_base.xml: steady climb) with hydraulics `config`.
// `surface` (a preset) instead of mu and c when given. The sweep's columns are read by name.
Limit bisect(const std::string& base, const std::string& config, double mu, double lo, double hi,
             const std::string& surface = "") {
  const std::string tag = ::testing::TempDir() + testTag() + "_" + config + "_" + std::to_string(mu) + surface;
  const bool hill = base == "slope_base.xml";
  const std::string path = tag + "_grade.xml";
  {
    std::ofstream spec(path);
    spec << "<sweep name=\"g\" base=\"" << kExperiments << base << "\">\n";
    if (surface.empty())
      spec << "<vary name=\"terrain.friction\" values=\"" << mu << "\"/>\n"
           << "<vary name=\"terrain.rolling_resistance\" values=\"" << kRR << "\"/>\n";
    else
      spec << "<vary name=\"terrain.surface\" values=\"" << surface << "\"/>\n";
    spec << "<vary name=\"hydraulics.config\" values=\"" << config << "\"/>\n"
         << "<bisect name=\"terrain.grade_percent\" from=\"" << lo << "\" to=\"" << hi
         << "\" resolution=\"0.5\" pass=\"" << (hill ? "climbed rollback_m&lt;0.1" : "climbed") << "\"/>\n"
         << "<output column=\"rollback_m\"/>\n</sweep>\n";
  }
  const SweepSpec sp = loadSweep(path, GRADER_SIM_MODELS_DIR);
  SweepOptions o;
  o.quiet = true;
  o.out_dir = tag + "_out";
  runSweep(sp, expandSweep(sp), o);
  std::ifstream f(o.out_dir + "/sweep.csv");
  auto split = [](const std::string& line) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    return c;
  };
  std::string line;
  std::getline(f, line);
  const std::vector<std::string> head = split(line);
  std::getline(f, line);
  std::vector<std::string> c = split(line);
  c.resize(head.size());
  const auto col = [&](const char* n) { return c[std::find(head.begin(), head.end(), n) - head.begin()]; };
  // run,name,(friction,rr | surface),config,grade,grade_fail,result,runs,failed,complete,rollback_m
  Limit l;
  l.result = col("bisect_result");
  if (!col("terrain.grade_percent").empty()) l.grade = std::stod(col("terrain.grade_percent"));
  if (!col("rollback_m").empty()) l.rollback_m = std::stod(col("rollback_m"));
  l.failed = col("bisect_failed");
  return l;
}

// Both frictions at once (a thread each), bracketed at 0.8..1.2 x their reference grade.
std::vector<Limit> bisectBoth(const std::string& base, const std::string& config, double (*ref)(double)) {
  std::vector<Limit> out(2);
  std::vector<std::thread> th;
  const double mus[2] = {0.3, 0.6};
  for (int k = 0; k < 2; ++k)
    th.emplace_back([&, k] { out[k] = bisect(base, config, mus[k], 80 * ref(mus[k]), 120 * ref(mus[k])); });
  for (auto& t : th) t.join();
  return out;
}

double awdReference(double mu) { return mu - kRR; }

void expectNear(const Limit& l, double ref, const char* what, double mu) {
  std::printf("%s mu %.1f: steepest grade %.2f %% (%s), closed form %.2f %% (%+.1f %%)\n", what, mu, l.grade,
              l.result.c_str(), 100 * ref, 100 * (l.grade / 100 - ref) / ref);
  EXPECT_EQ(l.result, "ok") << what << " mu " << mu << ": the bracket (0.8..1.2 x closed form) must hold the limit";
  EXPECT_EQ(l.failed, "0") << what << " mu " << mu << ": a run of the bisection diverged";
  EXPECT_NEAR(l.grade / 100, ref, 0.10 * ref) << what << " mu " << mu;
}

}  // namespace

TEST(Gradeability, RearDriveSteadyClimbMatchesClosedForm) {
  const auto r = bisectBoth("ramp_base.xml", "none", rearDriveClosedForm);
  expectNear(r[0], rearDriveClosedForm(0.3), "RWD steady climb", 0.3);
  expectNear(r[1], rearDriveClosedForm(0.6), "RWD steady climb", 0.6);
}

TEST(Gradeability, RearDriveHillStartMatchesClosedForm) {
  const auto r = bisectBoth("slope_base.xml", "none", rearDriveClosedForm);
  expectNear(r[0], rearDriveClosedForm(0.3), "RWD hill start", 0.3);
  expectNear(r[1], rearDriveClosedForm(0.6), "RWD hill start", 0.6);
  for (const Limit& l : r) EXPECT_LT(l.rollback_m, 0.1);
}

TEST(Gradeability, AllWheelDriveSteadyClimbReachesMuMinusC) {
  const auto r = bisectBoth("ramp_base.xml", "single_pump_divider", awdReference);
  expectNear(r[0], 0.3 - kRR, "AWD steady climb", 0.3);
  expectNear(r[1], 0.6 - kRR, "AWD steady climb", 0.6);
  // And beats rear drive by more than the bisection's resolution: 3 points at mu 0.3.
  EXPECT_GT(r[0].grade / 100, rearDriveClosedForm(0.3) + 0.03);
}

// The hill start with AWD (issue 25, defect 11): a real AWD machine parked on a grade with its
// drive engaged holds its front wheels hydrostatically. The run now settles with the first row's
// drive engaged (sim/simulation.cpp: gear, AWD, inching pedal down), and braked at a standstill
// the ECU never gives less pump flow than the motors' zero-speed flow (their leakage at the
// measured dp), so the front holds its share of the slope from the start instead of engaging
// after the tandem brakes have let the machine slide. Before: 22.8 % at mu 0.3 (RWD 20.9 %),
// 44.7 % at mu 0.6 (RWD 43.8 %), dry clay loam 41.3 % (RWD 39.8 %). Bounds: at least 5 points
// above RWD on dry clay loam (the issue's) and at mu 0.6, 3 at mu 0.3 (the front's load share
// 0.2-0.25 of less grip), and never above the steady climb's mu - c (+ the 10 % tolerance).
TEST(Gradeability, AllWheelDriveHillStartGainsOnTheRearDrive) {
  const auto awd = bisectBoth("slope_base.xml", "single_pump_divider", awdReference);
  const auto rwd = bisectBoth("slope_base.xml", "none", rearDriveClosedForm);
  for (int k = 0; k < 2; ++k) {
    const double mu = k == 0 ? 0.3 : 0.6;
    std::printf("AWD hill start mu %.1f: %.2f %% (%s), RWD %.2f %%\n", mu, awd[k].grade, awd[k].result.c_str(), rwd[k].grade);
    EXPECT_EQ(awd[k].result, "ok") << "mu " << mu;
    EXPECT_EQ(awd[k].failed, "0") << "mu " << mu;
    EXPECT_GE(awd[k].grade, rwd[k].grade + (k == 0 ? 3.0 : 5.0)) << "mu " << mu;
    EXPECT_LE(awd[k].grade / 100, 1.10 * awdReference(mu)) << "mu " << mu;
    EXPECT_LT(awd[k].rollback_m, 0.1);
  }
  // Dry clay loam (mu 0.55): the bound, 5 points above RWD. A thread each.
  Limit clay[2];
  std::thread a([&] { clay[0] = bisect("slope_base.xml", "single_pump_divider", 0, 30, 60, "dry_clay_loam"); });
  std::thread b([&] { clay[1] = bisect("slope_base.xml", "none", 0, 30, 60, "dry_clay_loam"); });
  a.join();
  b.join();
  std::printf("dry clay loam hill start: AWD %.2f %% (%s), RWD %.2f %% (%s)\n", clay[0].grade, clay[0].result.c_str(),
              clay[1].grade, clay[1].result.c_str());
  EXPECT_EQ(clay[0].result, "ok");
  EXPECT_EQ(clay[1].result, "ok");
  EXPECT_GE(clay[0].grade, clay[1].grade + 5.0);
  EXPECT_LT(clay[0].rollback_m, 0.1);
}

// The hill start itself, 2 points below the RWD limit at mu 0.3 (20 %): the brakes stay fully on
// until the clutch carries torque, the machine rolls back less than 0.1 m and climbs. Released at
// t = 0 as the old gradeability runs did (brakes off, clutch closing, full throttle), the same
// machine rolls back more than that: the hill start is what makes the difference.
TEST(Gradeability, HillStartHoldsTheMachineUntilTheDriveDoes) {
  auto run = [](bool hillStart) {
    char buf[768];
    std::snprintf(buf, sizeof buf,
                  "<scenario name=\"hs\" duration=\"12\" output_dt=\"0.01\">"
                  "<terrain type=\"slope\" grade_percent=\"20\" friction=\"0.3\" rolling_resistance=\"0.02\"/>"
                  "<hydraulics config=\"none\"/>"
                  "<schedule><at t=\"0\" gear=\"1\" throttle=\"100\" hill_start=\"%d\"/></schedule></scenario>",
                  hillStart ? 1 : 0);
    RunOptions o;
    o.out_dir = ::testing::TempDir() + testTag() + (hillStart ? "_hs" : "_free");
    return std::make_pair(runScenario(scenario("hs", buf), GRADER_SIM_MODELS_DIR, o), o.out_dir);
  };
  const auto [j, dir] = run(true);
  EXPECT_LT(j["rollback_m"].get<double>(), 0.1);
  EXPECT_TRUE(j["climbed"].get<bool>());
  // Brake release only once the clutch carries torque.
  std::ifstream f(dir + "/timeseries.csv");
  std::string line;
  std::getline(f, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string x; std::getline(hs, x, ',');) head.push_back(x);
  const auto col = [&](const char* n) { return std::find(head.begin(), head.end(), n) - head.begin(); };
  const auto iBrake = col("brake_pct"), iClutch = col("clutch_torque_Nm");
  bool released = false;
  while (std::getline(f, line) && !released) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(std::stod(x));
    if (v[iBrake] < 100) {
      released = true;
      EXPECT_GT(v[iClutch], 100.0) << "brakes released before the clutch carried torque";
    }
  }
  EXPECT_TRUE(released);
  const auto [free, freeDir] = run(false);
  EXPECT_GT(free["rollback_m"].get<double>(), 0.1) << "without the hill start the machine should roll back";
}
