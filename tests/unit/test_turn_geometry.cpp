// Steady-turn wheel-speed ratios of the articulated machine (plugins/hydrostatic/ecu/turn_geometry.h),
// against the textbook closed forms of articulated steering and an independent construction of
// the instantaneous centre of rotation (ICR) from the wheels' no-side-slip conditions.
#include <gtest/gtest.h>

#include <cmath>

#include "ecu_test_util.h"
#include "hydrostatic/ecu/turn_geometry.h"

namespace gs::ecu {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
// The ratios are a few floating-point operations on metres: round-off only.
constexpr double kTol = 1e-12;

struct V2 {
  double x, y;
};
V2 sub(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double cross(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
double norm(V2 a) { return std::hypot(a.x, a.y); }

// In a steady turn both frames rotate at the same rate w about one ICR c, so every point moves at
// v(P) = w z x (P - c) = w (-(P_y - c_y), P_x - c_x). c follows from the two no-side-slip
// conditions, written as velocity constraints (not as the intersection of axle lines):
//  - rear axle centre O = (0, 0), unsteered: v(O) has no component along its axle (0, 1), so
//    c_x = 0;
//  - front axle centre F, wheels rolling along theta = g + d: v(F) . (-sin theta, cos theta) = 0,
//    i.e. (F_y - c_y) sin theta + (F_x - c_x) cos theta = 0, so c_y = F_y + F_x cot theta.
struct Construction {
  V2 c, F, L, R;
};
Construction construct(const TurnGeometry& g, double gam, double del) {
  Construction k;
  const double ar = g.articulation_to_rear_axle_m, af = g.articulation_to_front_axle_m, h = 0.5 * g.front_track_m;
  k.F = {ar + af * std::cos(gam), af * std::sin(gam)};
  const V2 axle{-std::sin(gam), std::cos(gam)};  // the front axle, perpendicular to the front frame
  k.L = {k.F.x + h * axle.x, k.F.y + h * axle.y};
  k.R = {k.F.x - h * axle.x, k.F.y - h * axle.y};
  const double th = gam + del;
  k.c = {0.0, k.F.y + k.F.x * std::cos(th) / std::sin(th)};
  return k;
}
V2 velocity(V2 P, V2 c) { return {-(P.y - c.y), P.x - c.x}; }  // w = 1

const TurnGeometry& machine() { return test::defaultParams().geometry; }
TurnGeometry other() {  // a second geometry, so no coincidence of the machine's numbers can pass
  TurnGeometry g;
  g.articulation_to_rear_axle_m = 2.2;
  g.articulation_to_front_axle_m = 3.1;
  g.front_track_m = 1.9;
  return g;
}

TEST(TurnGeometry, StraightAheadAndCrabGiveRatiosOfOne) {
  for (const TurnGeometry& g : {machine(), other()}) {
    // Straight, and crab steering (wheels steered back parallel to the rear frame: a pure
    // translation, every point at the same velocity).
    for (double gam : {0.0, 20 * kDeg, -35 * kDeg}) {
      const TurnRatios r = turnRatios(g, gam, -gam);
      EXPECT_DOUBLE_EQ(r.front_centre, 1.0) << gam;
      EXPECT_DOUBLE_EQ(r.front_left, 1.0) << gam;
      EXPECT_DOUBLE_EQ(r.front_right, 1.0) << gam;
      EXPECT_DOUBLE_EQ(r.front_difference, 0.0) << gam;
    }
  }
}

TEST(TurnGeometry, ArticulationOnlyMatchesTheClosedForms) {
  // Wheels straight on the front frame (d = 0): R_r = (a_f + a_r cos g) / sin g,
  // R_f = (a_r + a_f cos g) / sin g; the ICR lies on the front axle's line, so the front wheels
  // run on R_f -+ t/2 (left inner in a left turn, g > 0).
  for (const TurnGeometry& g : {machine(), other()}) {
    const double ar = g.articulation_to_rear_axle_m, af = g.articulation_to_front_axle_m, t = g.front_track_m;
    for (double deg : {2.0, 10.0, 25.0, 40.0}) {
      const double gam = deg * kDeg;
      const double Rr = (af + ar * std::cos(gam)) / std::sin(gam);
      const double Rf = (ar + af * std::cos(gam)) / std::sin(gam);
      const TurnRatios r = turnRatios(g, gam, 0);
      EXPECT_NEAR(r.front_centre, Rf / Rr, kTol) << deg;
      EXPECT_NEAR(r.front_left, (Rf - t / 2) / Rr, kTol) << deg;
      EXPECT_NEAR(r.front_right, (Rf + t / 2) / Rr, kTol) << deg;
      EXPECT_NEAR(r.front_difference, -t / Rf, kTol) << deg;  // (L - R) / mean = -t / R_f
      // Rigid-body rotation about the ICR: each wheel's velocity is perpendicular to its axle.
      const Construction k = construct(g, gam, 0);
      EXPECT_NEAR(std::fabs(k.c.y), Rr, kTol * Rr) << deg;
      const V2 front_axle{-std::sin(gam), std::cos(gam)}, rear_axle{0, 1};
      for (V2 P : {k.F, k.L, k.R}) EXPECT_NEAR(dot(velocity(P, k.c), front_axle), 0.0, kTol * Rr) << deg;
      EXPECT_NEAR(dot(velocity({0, 0}, k.c), rear_axle), 0.0, kTol * Rr) << deg;
    }
  }
}

TEST(TurnGeometry, SteeredWheelsMatchTheIcrConstruction) {
  // Articulation and wheel steer together: each ratio is that wheel's distance from the ICR over
  // the rear axle centre's, i.e. the ratio of the rigid-body speeds |w x (P - c)|.
  for (const TurnGeometry& g : {machine(), other()}) {
    for (double gd : {-30.0, -5.0, 0.0, 15.0, 35.0}) {
      for (double dd : {-20.0, 0.0, 10.0, 25.0}) {
        const double gam = gd * kDeg, del = dd * kDeg;
        if (std::fabs(std::sin(gam + del)) < 1e-3) continue;  // straight / crab: previous test
        const Construction k = construct(g, gam, del);
        const double vO = norm(velocity({0, 0}, k.c));
        const TurnRatios r = turnRatios(g, gam, del);
        EXPECT_NEAR(r.front_centre, norm(velocity(k.F, k.c)) / vO, kTol) << gd << " " << dd;
        EXPECT_NEAR(r.front_left, norm(velocity(k.L, k.c)) / vO, kTol) << gd << " " << dd;
        EXPECT_NEAR(r.front_right, norm(velocity(k.R, k.c)) / vO, kTol) << gd << " " << dd;
        EXPECT_NEAR(r.front_difference, (r.front_left - r.front_right) / (0.5 * (r.front_left + r.front_right)), kTol);
        // The construction itself: the front axle centre moves along the wheels' heading.
        EXPECT_NEAR(cross(velocity(k.F, k.c), {std::cos(gam + del), std::sin(gam + del)}), 0.0, kTol * vO);
        // Turning left (g + d > 0) puts the left wheel inside.
        if (gam + del > 0) EXPECT_LT(r.front_left, r.front_right);
        if (gam + del < 0) EXPECT_GT(r.front_left, r.front_right);
      }
    }
  }
}

TEST(TurnGeometry, MirrorTurnSwapsLeftAndRight) {
  for (const TurnGeometry& g : {machine(), other()}) {
    for (double gd : {5.0, 20.0, 40.0}) {
      for (double dd : {0.0, 8.0, -12.0}) {
        const TurnRatios a = turnRatios(g, gd * kDeg, dd * kDeg), b = turnRatios(g, -gd * kDeg, -dd * kDeg);
        EXPECT_NEAR(a.front_centre, b.front_centre, kTol);
        EXPECT_NEAR(a.front_left, b.front_right, kTol);
        EXPECT_NEAR(a.front_right, b.front_left, kTol);
        EXPECT_NEAR(a.front_difference, -b.front_difference, kTol);
      }
    }
  }
}

// The articulation rate's part of the front wheels' speed difference (issue 25, a slow turn-in),
// against rigid-body velocities built directly: the rear frame turns at w_r about the rear axle
// centre O (moving at v along x, no side slip there), the front frame at w_r + g' about the pin;
// w_r is whatever makes the front axle centre's velocity lie along its wheels (the constraint is
// linear in w_r: solved from two evaluations). The difference of the wheels' speeds along their
// heading with g' less the one with g' = 0 is the function's.
double wheelDifference(const TurnGeometry& g, double gam, double del, double v, double gam_rate) {
  const double ar = g.articulation_to_rear_axle_m, af = g.articulation_to_front_axle_m, h = 0.5 * g.front_track_m;
  const V2 pin{ar, 0}, F{ar + af * std::cos(gam), af * std::sin(gam)};
  const V2 axle{-std::sin(gam), std::cos(gam)};
  const double th = gam + del;
  const V2 n{-std::sin(th), std::cos(th)}, e{std::cos(th), std::sin(th)};
  auto vel = [&](V2 P, double wr) {  // velocity of a front-frame point P
    const double wf = wr + gam_rate;
    return V2{v - wr * pin.y - wf * (P.y - pin.y), wr * pin.x + wf * (P.x - pin.x)};
  };
  const double f0 = dot(vel(F, 0), n), f1 = dot(vel(F, 1), n) - f0;
  const double wr = -f0 / f1;
  const V2 L{F.x + h * axle.x, F.y + h * axle.y}, R{F.x - h * axle.x, F.y - h * axle.y};
  return dot(vel(L, wr), e) - dot(vel(R, wr), e);
}

TEST(TurnGeometry, ArticulationRateAddsTheFrontFramesYaw) {
  for (const TurnGeometry& g : {machine(), other()}) {
    for (double gd : {0.0, 10.0, 25.0}) {
      for (double dd : {0.0, 8.0}) {
        for (double rate : {0.2, -0.1}) {
          for (double v : {0.0, 0.5, 3.0}) {
            const double want = wheelDifference(g, gd * kDeg, dd * kDeg, v, rate) - wheelDifference(g, gd * kDeg, dd * kDeg, v, 0);
            EXPECT_NEAR(turnInDifference_mps(g, gd * kDeg, dd * kDeg, rate), want, 1e-12) << gd << " " << dd << " " << rate << " " << v;
          }
        }
      }
    }
  }
  // Straight, machine at rest, pin 1.0 m ahead of the rear axle of a 6.1 m base: the front frame
  // yaws at g' a_r / (a_r + a_f) = g' / 6.1; the wheels 2.5 m apart differ by 2.5 x that.
  EXPECT_NEAR(turnInDifference_mps(machine(), 0, 0, 0.2), -2.5 * 0.2 / 6.1, 1e-12);
}

}  // namespace
}  // namespace gs::ecu
