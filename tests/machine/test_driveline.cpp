// Powertrain on the whole machine: governor, gear speed, coast-down.
#include <algorithm>
#include <cmath>

#include "../common/harness.h"

using namespace gs;
using namespace gs::test;

TEST(Driveline, NeutralSteadyEngineSpeedFollowsThrottleMap) {
  for (double throttle : {30.0, 70.0}) {
    Simulation sim(scenario("neutral", "<scenario name=\"neutral\" duration=\"10\"><schedule><at t=\"0\" gear=\"0\" throttle=\"" +
                                           std::to_string(throttle) + "\"/></schedule></scenario>"),
                   GRADER_SIM_MODELS_DIR);
    sim.settle();
    while (sim.time() < 10) sim.step();
    // eq. 3.1; 1 %: the issue's bound (the PI's integral action leaves no steady error).
    const double want = 800 + 14 * throttle;
    EXPECT_NEAR(sim.signals().engine_speed_rpm / want, 1.0, 0.01) << throttle;
  }
}

TEST(Driveline, FullThrottleF3ReachesGearSpeed) {
  Simulation sim(scenario("f3", R"(<scenario name="f3" duration="40">
      <terrain type="flat" surface="concrete"/>
      <schedule><at t="0" gear="3" throttle="100"/></schedule></scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 40) sim.step();
  const Signals& s = sim.signals();
  const double i3 = sim.scenario().params.vec("transmission.ratio_forward")[2];
  const double R = sim.vehicle().wheelRadius();
  const double kinematic_kmh = s.engine_speed_rpm * 2 * M_PI / 60 * R / i3 * 3.6;
  // 3 %: the issue's bound; the gap is the tyres' driving slip under rolling resistance + drag.
  EXPECT_NEAR(s.vehicle_speed_kmh / kinematic_kmh, 1.0, 0.03);
  EXPECT_GT(s.engine_speed_rpm, 2000);  // governed near 2200 rpm, not lugged down
}

TEST(Driveline, CoastDownDecelerationIsRollingResistance) {
  // Drive up in F3, shift to neutral at 10 s, coast on concrete with the air drag switched off.
  Simulation sim(scenario("coast", R"(<scenario name="coast" duration="20">
      <terrain type="flat" friction="0.9" rolling_resistance="0.05"/>
      <param name="vehicle.drag_coefficient" value="0"/>
      <schedule><at t="0" gear="3" throttle="100"/><at t="10" throttle="100"/><at t="10" gear="0" throttle="0"/></schedule></scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  double v1 = 0, v2 = 0;
  while (sim.time() < 14.0) {
    sim.step();
    if (std::fabs(sim.time() - 11.0) < 1e-9) v1 = sim.signals().vehicle_speed_kmh / 3.6;
  }
  v2 = sim.signals().vehicle_speed_kmh / 3.6;
  ASSERT_GT(v2, 0.5) << "stopped too early to measure";
  const double decel = (v1 - v2) / 3.0;
  // Reference: F = c_rr m g decelerates the machine and the spinning wheels together,
  // a = c_rr g m / (m + sum J_wheel / R^2) (the wheels' rotary inertia is 5 % of the mass).
  const mjModel* m = sim.model();
  const double R = sim.vehicle().wheelRadius();
  double Jsum = 0;
  for (int w = 0; w < kWheels; ++w) {  // the polar moment is a wheel's largest principal moment
    const mjtNum* I = m->body_inertia + 3 * sim.vehicle().ids().wheel_body[w];
    Jsum += std::max({I[0], I[1], I[2]});
  }
  const double mass = machineMass(m);
  const double want = 0.05 * kG * mass / (mass + Jsum / (R * R));
  // 5 %: the issue's bound (tyre relaxation and the rolling-moment smoothing act at low speed only).
  EXPECT_NEAR(decel / want, 1.0, 0.05) << "decel " << decel << " want " << want;
}
