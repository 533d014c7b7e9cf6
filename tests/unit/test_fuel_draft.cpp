// Fuel map (src/powertrain/fuel_map.h) and the draft law / load car (src/implement/draft.h).
#include <gtest/gtest.h>

#include <cmath>

#include "implement/draft.h"
#include "powertrain/fuel_map.h"
#include "scenario/scenario.h"

using namespace gs;

namespace {
FuelMap defaultMap() { return FuelMap(FuelMapParams::from(loadDefaultParams(GRADER_SIM_MODELS_DIR))); }
double frictionNm(double n) { return ((n - 800) / 350 + 7) * 12; }  // thesis eq. 3.3
constexpr double kBi = 3600 / (0.47 * 42.8);                         // g/kWh, fuel.xml's Willans slope
}  // namespace

// The tabulated map against its documented construction (models/params/fuel.xml): the Willans line
// a(n) + b(n) P with a(n) = eq. 3.3 friction power x 179 g/kWh. Table values are rounded to 1 g/kWh
// (no-load rates to 0.01 l/h), hence the tolerances.
TEST(FuelMap, TableIsTheDocumentedWillansLine) {
  const FuelMap f = defaultMap();
  const auto& p = f.params();
  for (std::size_t i = 0; i < p.speed_rpm.size(); ++i) {
    const double n = p.speed_rpm[i], w = n * 2 * M_PI / 60;
    const double a = frictionNm(n) * w / 1000 * kBi;  // g/h
    EXPECT_NEAR(p.no_load_rate_lph[i], a / 1000 / 0.835, 0.006) << n;
    for (double T : {200.0, 400.0}) {
      const double P = T * w / 1000, b = kBi * (1 + 0.04 * std::pow((n - 1500) / 700, 2));
      // full-load factor (1 + 0.02 (T/Tmax)^4) is below 1.3 % at these torques: allow 1.5 % + rounding
      EXPECT_NEAR(f.bsfc(n, T), (a + b * P) / P, 0.015 * (a + b * P) / P + 0.5) << n << " rpm " << T << " Nm";
    }
  }
  // Published Tier 3 figures the map must sit on: minimum about 205-210, rated 220-235 g/kWh.
  EXPECT_NEAR(f.bsfc(1300, 700), 208, 3);
  EXPECT_NEAR(f.bsfc(2200, 564), 232, 5);
}

// Rate = BSFC x brake power / density at a table node; continuous across the low-load blend and the
// motoring branch; increasing in torque at every speed; zero when the governor cuts the fuel.
TEST(FuelMap, RateIsContinuousMonotoneAndZeroOnOverrun) {
  const FuelMap f = defaultMap();
  const double n = 1400, Tf = frictionNm(n);
  const double P = 300 * n * 2 * M_PI / 60 / 1000;
  EXPECT_NEAR(f.rateLph(n, 300 + Tf, Tf), f.bsfc(n, 300) * P / 1000 / 0.835, 1e-9);
  EXPECT_NEAR(f.rateLph(n, 50 + Tf - 1e-7, Tf), f.rateLph(n, 50 + Tf + 1e-7, Tf), 1e-4);
  EXPECT_NEAR(f.rateLph(n, Tf - 1e-7, Tf), f.rateLph(n, Tf + 1e-7, Tf), 1e-4);
  EXPECT_EQ(f.rateLph(n, 0, Tf), 0.0);
  EXPECT_EQ(f.rateLph(0, 100, 0), 0.0);
  for (double s = 800; s <= 2200; s += 50) {
    double prev = -1;
    for (double Ti = 0; Ti <= 850; Ti += 5) {
      const double r = f.rateLph(s, Ti, frictionNm(s));
      EXPECT_GT(r, prev) << s << " rpm, indicated " << Ti << " Nm";
      prev = r;
    }
  }
  // Rated 130 kW at 232 g/kWh: 36 l/h.
  EXPECT_NEAR(f.rateLph(2200, 564 + frictionNm(2200), frictionNm(2200)), 130 * 232 / 1000.0 / 0.835, 1.0);
}

TEST(Draft, TanhLawOpposesMotionBoundedZeroAtRest) {
  EXPECT_EQ(draftForce(1e5, 0, 0.1), 0.0);
  EXPECT_NEAR(draftForce(1e5, 0.1, 0.1), 1e5 * std::tanh(1.0), 1e-6);
  EXPECT_LT(draftForce(1e5, -0.5, 0.1), 0);  // against motion backwards too
  for (double v = -3; v <= 3; v += 0.01) {
    EXPECT_LE(std::fabs(draftForce(5e4, v, 0.1)), 5e4);
    EXPECT_GE(draftForce(5e4, v, 0.1) * v, 0);  // F v >= 0: never feeds power in
  }
  EXPECT_EQ(draftForce(-1e4, 1, 0.1), 0.0);  // no negative demand
}

// PI with anti-windup on a rigid 16 t machine pushed by a constant 60 kN: the load car settles at
// the set speed with draft = 60 kN (the steady state of m dv/dt = T - F), and after a long stretch
// where the machine is too slow (the car pulls nothing), it does not overshoot from a wound-up
// integral.
TEST(LoadCar, HoldsSpeedOnARigidMachineWithoutWindup) {
  LoadCar car(LoadCarParams{4.5e4, 6.4e4, 4e5});
  const double m = 16000, T = 6e4, dt = 0.002, vSet = 1.0;
  double v = 0, F = 0;
  for (double t = 0; t < 20; t += dt) {
    F = car.step(vSet, v, dt);
    v += (T - F) / m * dt;
  }
  EXPECT_NEAR(v, vSet, 1e-4);
  EXPECT_NEAR(F, T, 1.0);
  car.reset();
  for (double t = 0; t < 10; t += dt) EXPECT_EQ(car.step(5.0, 1.0, dt), 0.0);  // too slow: no pull
  EXPECT_NEAR(car.step(5.0, 5.5, dt), 4.5e4 * 0.5 + 6.4e4 * 0.5 * dt, 1e-6);  // no stored windup
}
