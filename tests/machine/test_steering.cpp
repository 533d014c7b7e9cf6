// Front-wheel steering (issue 28 item 2): turning circles against the closed-form radius, crab
// steering, and the AWD in turns by wheel steer alone. Names of the AWD runs start with
// AwdAcceptance: .ci/run leaves them out of the sanitizer stage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/input_error.h"
#include "sim/steering.h"
#include "turn_stats.h"

namespace gs::test {
namespace {

// Kasa's algebraic circle fit (I. Kasa, IEEE Trans. Instrum. Meas. 25(1), 1976): least squares
// of x^2 + y^2 + D x + E y + F = 0, a 3x3 linear system; R = sqrt(D^2/4 + E^2/4 - F). Unbiased
// enough here: the points cover > 60 deg of arc with millimetre noise.
double fitRadius(const std::vector<double>& x, const std::vector<double>& y) {
  double A[3][4] = {};
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double row[3] = {x[i], y[i], 1.0}, rhs = -(x[i] * x[i] + y[i] * y[i]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) A[r][c] += row[r] * row[c];
      A[r][3] += row[r] * rhs;
    }
  }
  for (int p = 0; p < 3; ++p)  // Gauss-Jordan; the normal matrix is positive definite
    for (int r = 0; r < 3; ++r) {
      if (r == p) continue;
      const double f = A[r][p] / A[p][p];
      for (int c = 0; c < 4; ++c) A[r][c] -= f * A[p][c];
    }
  const double D = A[0][3] / A[0][0], E = A[1][3] / A[1][1], F = A[2][3] / A[2][2];
  return std::sqrt(0.25 * (D * D + E * E) - F);
}

std::string steerRows(double wheel_steer, double articulation, int awd, double draft) {
  char b[512];
  // Steering ramped in over 1 s from 1 s; draft (if any) over 1 s from 2 s, as test_awd_turns.cpp.
  std::snprintf(b, sizeof b,
                "    <at t=\"0\" gear=\"1\" throttle=\"100\" awd=\"%d\" mode=\"work\"/>\n"
                "    <at t=\"1\" wheel_steer_deg=\"0\" steer_deg=\"0\"/>\n"
                "    <at t=\"2\" wheel_steer_deg=\"%g\" steer_deg=\"%g\" blade_force_N=\"0\"/>\n"
                "    <at t=\"3\" blade_force_N=\"%g\"/>\n",
                awd, wheel_steer, articulation, draft);
  return b;
}

struct Trace {
  std::vector<double> x, y;
  double heading0 = 0, heading1 = 0, t0 = 0, t1 = 0, speed_sum = 0;
  int n = 0;
};

// A RWD run (no front drive: the front wheels roll free) on dry clay loam in F1, full throttle.
Trace runSteer(const std::string& name, double wheel_steer, double articulation, double duration, double t_steady,
               const std::function<void(Simulation&)>& each = nullptr) {
  Simulation sim(scenario(name, awdScenario(name, duration, kFlat, "none", steerRows(wheel_steer, articulation, 0, 0))),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  Trace tr;
  while (sim.time() < duration - 1e-9) {
    sim.step();
    const Signals& s = sim.signals();
    if (s.t_s < t_steady) continue;
    if (tr.n++ == 0) {
      tr.heading0 = s.heading_deg;
      tr.t0 = s.t_s;
    }
    tr.heading1 = s.heading_deg;
    tr.t1 = s.t_s;
    tr.x.push_back(s.x_m);
    tr.y.push_back(s.y_m);
    tr.speed_sum += s.vehicle_speed_kmh;
    if (each) each(sim);
  }
  expectNoDefects(sim.events(), name, duration);
  return tr;
}

SteerGeometry geometry() {
  Simulation sim(scenario("geom", awdScenario("geom", 0.01, kFlat, "none", "    <at t=\"0\"/>\n")), GRADER_SIM_MODELS_DIR);
  return SteerGeometry::fromModel(sim.model(), "grader.xml");
}

TEST(Steering, GeometryFromTheModelAndAckermannLaw) {
  const SteerGeometry g = geometry();
  EXPECT_NEAR(g.articulation_to_rear_axle_m, 1.0, 1e-9);   // models/grader.xml: pin at x = 1.0
  EXPECT_NEAR(g.articulation_to_front_axle_m, 5.1, 1e-9);  // front axle 6.1 m ahead of the tandems
  EXPECT_NEAR(g.kingpin_half_track_m, 1.25, 1e-9);
  const double d = 30 * kPi / 180;
  // g = 0: cot d_o - cot d_i = 2h / L, and the mean is recovered.
  const WheelAngles w = ackermannAngles(g, 0, d);
  EXPECT_NEAR(1 / std::tan(w.right_rad) - 1 / std::tan(w.left_rad), 2 * 1.25 / 6.1, 1e-12);
  EXPECT_NEAR(meanSteerRad(w.left_rad, w.right_rad), d, 1e-12);
  // Articulated: both wheel axes through the ICR on the rear axle line (x = 0, rear-frame axes).
  for (double gam : {-0.4, 0.2, 0.4}) {
    const WheelAngles a = ackermannAngles(g, gam, d);
    EXPECT_NEAR(meanSteerRad(a.left_rad, a.right_rad), d, 1e-12);
    const double fx = 1.0 + 5.1 * std::cos(gam), fy = 5.1 * std::sin(gam);
    for (int side : {1, -1}) {
      const double px = fx - side * 1.25 * std::sin(gam), py = fy + side * 1.25 * std::cos(gam);
      const double th = gam + (side > 0 ? a.left_rad : a.right_rad);  // wheel heading, rear frame
      // The wheel's axis (normal to its heading) meets x = 0 at y = py + px cot th.
      EXPECT_NEAR(py + px / std::tan(th), rearAxleTurnRadius_m(g, gam, d), 1e-9) << gam << " " << side;
    }
  }
  // Crab: g + d = 0, both wheels parallel.
  const WheelAngles c = ackermannAngles(g, 0.25, -0.25);
  EXPECT_NEAR(c.left_rad, -0.25, 1e-12);
  EXPECT_NEAR(c.right_rad, -0.25, 1e-12);
  // The channel's range keeps the inner wheel within its joint (+-45 deg) at full articulation.
  const WheelAngles full = ackermannAngles(g, kArticulationMaxDeg * kPi / 180, kWheelSteerMaxDeg * kPi / 180);
  EXPECT_LT(full.left_rad * 180 / kPi, 45.0);
}

// The channels' ranges are the joints' (models/grader.xml), and a value past them is bad input
// naming the file and line (exit 2 on the command line, as every schedule channel).
TEST(Steering, ChannelRangesAreTheJointsAndCheckedWithFileLine) {
  Simulation sim(scenario("ranges", awdScenario("ranges", 0.01, kFlat, "none", "    <at t=\"0\"/>\n")), GRADER_SIM_MODELS_DIR);
  const mjModel* m = sim.model();
  auto rangeDeg = [&](const char* j) { return m->jnt_range[2 * mj_name2id(m, mjOBJ_JOINT, j) + 1] * 180 / kPi; };
  EXPECT_NEAR(rangeDeg("articulation"), kArticulationMaxDeg, 0.01);
  EXPECT_NEAR(rangeDeg("lean_fl"), kLeanMaxDeg, 0.01);
  EXPECT_NEAR(rangeDeg("lean_fr"), kLeanMaxDeg, 0.01);
  EXPECT_GT(rangeDeg("steer_fl"), 42.5);  // the inner wheel at full articulation (test above)
  for (const char* bad : {"wheel_steer_deg=\"40\"", "lean_deg=\"-18.5\"", "wheel_steer_deg=\"nan\""}) {
    const std::string xml = awdScenario("bad", 1, kFlat, "none", std::string("    <at t=\"0\"/>\n    <at t=\"0.5\" ") + bad + "/>\n");
    try {
      scenario("bad", xml);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find(".xml:6: "), std::string::npos) << w;  // line 6: the second <at>
      EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    }
  }
}

// Steady circles in F1 at full throttle (~4.4 km/h), radius of the tandem centre's path fitted
// from 6 s on (the steering is in at 2 s; 4 s to settle the yaw). Reference: the closed form
// rearAxleTurnRadius_m (no slip). Tolerance 5 %: at 0.3 m/s^2 of lateral acceleration the tyres
// run slip angles of ~0.5-1 deg (lateral stiffness, models/params/tyre.xml), and the tandem's two
// axles 1.52 m apart scrub about its centre; both push the circle out by a few per cent.
TEST(Steering, TurningCircleMatchesTheClosedForm) {
  const SteerGeometry g = geometry();
  struct Case {
    double steer, art;
  };
  for (const Case c : {Case{30, 0}, Case{25, 20}, Case{-30, 0}}) {
    const Trace tr = runSteer("circle", c.steer, c.art, 16, 6);
    const double R = fitRadius(tr.x, tr.y);
    const double R0 = std::fabs(rearAxleTurnRadius_m(g, c.art * kPi / 180, c.steer * kPi / 180));
    std::printf("wheel steer %g deg, articulation %g deg: R measured %.3f m, closed form %.3f m (%+.1f %%), "
                "%.0f deg of arc, %.2f km/h\n",
                c.steer, c.art, R, R0, 100 * (R / R0 - 1), tr.heading1 - tr.heading0, tr.speed_sum / tr.n);
    ASSERT_GT(std::fabs(tr.heading1 - tr.heading0), 45.0) << "the fit needs a long enough arc";
    EXPECT_GT((tr.heading1 - tr.heading0) * c.steer, 0) << "+ wheel steer turns left";
    EXPECT_NEAR(R, R0, 0.05 * R0) << c.steer << " / " << c.art;
  }
}

// Crab steering: articulated 15 deg left, wheels 15 deg right of the front frame, so the front
// wheels point along the rear frame: the machine runs straight (heading rate ~0) with the front
// axle offset sideways by a_f sin g = 1.32 m from the tandems' track.
TEST(Steering, CrabSteeringRunsStraightWithTheFramesOffset) {
  const SteerGeometry g = geometry();
  double offset_sum = 0;
  int k = 0;
  const Trace tr = runSteer("crab", -15, 15, 12, 5, [&](Simulation& sim) {
    const mjData* d = sim.data();
    const int fa = mj_name2id(sim.model(), mjOBJ_BODY, "front_axle");
    const int rf = mj_name2id(sim.model(), mjOBJ_BODY, "rear_frame");
    const int site = mj_name2id(sim.model(), mjOBJ_SITE, "tandem_centre");
    const mjtNum* R = d->xmat + 9 * rf;  // column 1 = the rear frame's left axis
    const mjtNum* p = d->xpos + 3 * fa;
    const mjtNum* o = d->site_xpos + 3 * site;
    offset_sum += (p[0] - o[0]) * R[1] + (p[1] - o[1]) * R[4] + (p[2] - o[2]) * R[7];
    ++k;
  });
  const double rate = (tr.heading1 - tr.heading0) / (tr.t1 - tr.t0);
  const double dist = std::hypot(tr.x.back() - tr.x.front(), tr.y.back() - tr.y.front());
  const double offset = offset_sum / k, offset0 = g.articulation_to_front_axle_m * std::sin(15 * kPi / 180);
  std::printf("crab: heading rate %.3f deg/s over %.1f m, front axle offset %.3f m (a_f sin g %.3f m)\n", rate, dist,
              offset, offset0);
  ASSERT_GT(dist, 5.0);
  // Straight: under 0.2 deg/s (a 30 deg wheel steer alone turns at ~7 deg/s at this speed).
  EXPECT_LT(std::fabs(rate), 0.2);
  EXPECT_NEAR(offset, offset0, 0.05);  // the articulation servo holds 15 deg within ~0.5 deg
}

// The AWD in turns by wheel steer alone (issue 28): 30 deg of wheel steer, no articulation, both
// configurations, without and with a 60 kN draft; the bounds of test_awd_turns.cpp
// (expectTurnBounds there): no unwarranted divider lock, no cavitation, eta_hyd >= 0.70 with
// draft (0.45 without: the circuit's fixed losses at ~50 bar), the whole run free of defects.
TEST(AwdAcceptance, TurnsByWheelSteerDoNotLockTheDivider) {
  for (const char* config : {"single_pump_divider", "dual_pump_pto"}) {
    for (double draft : {0.0, 60000.0}) {
      const std::string at = std::string(config) + " wheel steer 30 deg draft " + std::to_string(int(draft / 1e3)) + " kN";
      const RunStats r = runStats("steer_turn", awdScenario("steer_turn", 14, kFlat, config, steerRows(30, 0, 1, draft)));
      std::printf("%s: locked %.3f (%d onsets, %d unwarranted)  eta %.3f  cavitation %.2f L/min  v %.2f km/h  "
                  "heading %.0f deg\n",
                  at.c_str(), r.lockedFraction(), r.lock_onsets, r.unwarranted_locks, r.eta(), r.max_cavitation_lpm,
                  r.meanSpeed(), r.heading1 - r.heading0);
      ASSERT_GT(r.heading1 - r.heading0, 20.0) << at << ": the machine must really turn";
      EXPECT_EQ(r.unwarranted_locks, 0) << at;
      EXPECT_LE(r.lockedFraction(), 0.05) << at;
      EXPECT_EQ(r.max_cavitation_lpm, 0.0) << at;
      EXPECT_GE(r.eta(), draft > 0 ? 0.70 : 0.45) << at;
    }
  }
}

}  // namespace
}  // namespace gs::test
