// Gradeability from rest at full throttle in F1 against the closed forms (issue: sweeps and
// traction on slopes, item 3). Surface: custom mu = 0.3, rolling resistance c = 0.02.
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
//     mu N_r = m g sin a + c N_f
//   Dividing by m g cos a / L:  mu (a_f + h t) = L t + c (L - a_f - h t),  t = tan a:
//     tan a = (mu a_f - c (L - a_f)) / (L - (mu + c) h)
//   (c = 0 gives the tan a = mu a_f / (L - mu h) = 0.224; with c = 0.02: 0.219).
// All-wheel drive: every wheel driven, so every contact can saturate at mu N and the grade
// limit is tan a = mu (rolling moments cost torque only); the issue's reference "mu minus
// rolling resistance" = 0.28 (as if each wheel also had to overcome c N as a force) lies 7 %
// below that. The hydrostatic front drive is torque limited, so the machine reaches somewhat
// less than mu; we check against mu - c within 15 %.
//
// A climb: from rest (settled), full throttle in F1, the tandem centre moves > 1 m uphill in
// the run and is still moving up at its end (summary "climbed"). The limit is bracketed by
// bisection on the grade with 20 s runs (on steep grades the machine first rolls back while
// the wheels spin up at launch, then recovers: shorter runs would miss slow climbs).
#include <cmath>
#include <cstdio>
#include <string>

#include "harness.h"
#include "sim/runner.h"

using namespace gs;
using namespace gs::test;

namespace {

constexpr double kMu = 0.3, kRR = 0.02, kL = 6.1, kA = 0.7 * 6.1, kH = 1.3;

bool climbs(double grade, bool awd, double duration = 20) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "<scenario name=\"climb\" duration=\"%g\" output_dt=\"0.05\">"
                "<terrain type=\"slope\" grade_percent=\"%.4f\" friction=\"%g\" rolling_resistance=\"%g\"/>"
                "<hydraulics config=\"%s\"/>"
                "<schedule><at t=\"0\" gear=\"1\" throttle=\"100\" awd=\"%d\"/></schedule></scenario>",
                duration, grade, kMu, kRR, awd ? "single_pump_divider" : "none", awd ? 1 : 0);
  const Scenario sc = scenario(awd ? "awd" : "rwd", buf);
  RunOptions o;
  o.out_dir = ::testing::TempDir() + testTag() + "_out";
  o.write_csv = false;
  const nlohmann::json j = runScenario(sc, GRADER_SIM_MODELS_DIR, o);
  return j["displacement_x_m"].get<double>() > 1.0 && j["climbed"].get<bool>();
}

// Steepest grade [%] climbed, bisected in [lo, hi] (lo must climb, hi must not).
double gradeability(bool awd, double lo, double hi, int steps) {
  EXPECT_TRUE(climbs(lo, awd)) << "lower bracket " << lo << " % must be climbable";
  EXPECT_FALSE(climbs(hi, awd)) << "upper bracket " << hi << " % must not be";
  for (int k = 0; k < steps; ++k) {
    const double mid = 0.5 * (lo + hi);
    (climbs(mid, awd) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double rearDriveClosedForm() { return (kMu * kA - kRR * (kL - kA)) / (kL - (kMu + kRR) * kH); }

}  // namespace

TEST(Gradeability, RearDriveMatchesClosedForm) {
  const double tanMeasured = gradeability(false, 12, 32, 5) / 100;
  const double tanRef = rearDriveClosedForm();
  std::printf("RWD gradeability: measured tan a = %.4f, closed form %.4f (no rolling resistance %.4f)\n",
              tanMeasured, tanRef, kMu * kA / (kL - kMu * kH));
  EXPECT_NEAR(tanMeasured, tanRef, 0.15 * tanRef);
}

TEST(Gradeability, AllWheelDriveReachesAllWheelLimitAndBeatsRearDrive) {
  const double tanAwd = gradeability(true, 14, 40, 5) / 100;
  const double tanRef = kMu - kRR;
  std::printf("AWD gradeability: measured tan a = %.4f, all-wheel limit mu - c = %.4f (mu = %.2f)\n", tanAwd,
              tanRef, kMu);
  EXPECT_NEAR(tanAwd, tanRef, 0.15 * tanRef);
  // Exceeds rear drive: the rear-drive limit is below 23 % here (closed form 21.9 %, checked
  // above); AWD must climb a grade 3 points steeper than the closed-form RWD limit.
  EXPECT_GT(tanAwd, rearDriveClosedForm() + 0.03);
  EXPECT_FALSE(climbs(100 * rearDriveClosedForm() + 3, false)) << "RWD must fail where AWD is checked to climb";
  EXPECT_TRUE(climbs(100 * rearDriveClosedForm() + 3, true));
}
