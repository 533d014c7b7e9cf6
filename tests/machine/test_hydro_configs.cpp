// Hydrostatic front drive: configurations, state per mjData, long-run stability.
#include <cmath>
#include <cstring>
#include <string>

#include "../common/harness.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/binding/ecu_link.h"
#include "hydrostatic/circuit.h"

using namespace gs;
using namespace gs::test;

namespace {

std::string rigXml(const std::string& config, const std::string& control, double dt, const std::string& sched) {
  return "<scenario name=\"rig\" duration=\"1000\" timestep=\"" + std::to_string(dt) +
         "\"><terrain type=\"platform\"/><hydraulics config=\"" + config + "\" control=\"" + control +
         "\"/><schedule>" + sched + "</schedule></scenario>";
}

}  // namespace

TEST(HydroConfigs, NoneHasNoFrontDrive) {
  Simulation sim(scenario("none", rigXml("none", "manual", 0.002, "<at t=\"0\" throttle=\"100\" pump_cmd_pct=\"100\" awd=\"1\"/>")),
                 GRADER_SIM_MODELS_DIR);
  EXPECT_FALSE(sim.hasFrontDrive());
  EXPECT_EQ(frontDriveStateSize(HydraulicsConfig::None), 0);
  EXPECT_GE(frontDriveStateSize(HydraulicsConfig::SinglePumpDivider), hyd::kStateDoubles);  // + the ECU link (ecu_link.h)
}

// ECU control before the controller exists: zero stroke, clutches open, the wheels freewheel.
TEST(HydroConfigs, EcuControlHoldsPumpAtZeroWithClutchesOpen) {
  Simulation sim(scenario("ecu", rigXml("single_pump_divider", "ecu", 0.002, "<at t=\"0\" throttle=\"100\" pump_cmd_pct=\"100\" awd=\"1\"/>")),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 3) sim.step();
  EXPECT_EQ(sim.signals().hyd.pump_displacement_cc, 0.0);
  EXPECT_FALSE(sim.signals().hyd.awd_active);
  EXPECT_EQ(sim.signals().hyd.front_torque_actual_Nm, 0.0);
}

// Dual pumps on a PTO: each loop drives its own wheel; with equal loads the wheels match (1 %),
// and the engine carries both pumps (load torque = pump shaft torque x PTO ratio).
TEST(HydroConfigs, DualPumpDrivesBothWheels) {
  Simulation sim(scenario("dual", rigXml("dual_pump_pto", "manual", 0.002,
                                         "<at t=\"0\" throttle=\"100\" awd=\"1\" pump_cmd_pct=\"0\"/><at t=\"1\" pump_cmd_pct=\"0\"/>"
                                         "<at t=\"3\" pump_cmd_pct=\"40\" front_load_Nm=\"1500\"/>")),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 8) sim.step();
  const Signals& s = sim.signals();
  EXPECT_GT(s.wheel_speed_rpm[FL], 5);
  EXPECT_NEAR(s.wheel_speed_rpm[FL] / s.wheel_speed_rpm[FR], 1.0, 0.01);
  EXPECT_TRUE(s.hyd.awd_active);
  EXPECT_GT(hydraulicSignals(s).pump_torque_Nm, 20);
  EXPECT_EQ(s.pump_load_torque_Nm, hydraulicSignals(s).pump_torque_Nm);
}

// The state lives in mjData: a copy made mid-run continues exactly like the original.
TEST(HydroConfigs, StateIsPerMjData) {
  const std::string xml = rigXml("single_pump_divider", "manual", 0.002,
                                 "<at t=\"0\" throttle=\"100\" awd=\"1\" pump_cmd_pct=\"50\" front_load_Nm=\"1000\"/>");
  Simulation a(scenario("a", xml), GRADER_SIM_MODELS_DIR);
  a.settle();
  while (a.time() < 2) a.step();
  mjData* copy = mj_copyData(nullptr, a.model(), a.data());
  ASSERT_EQ(std::memcmp(copy->userdata, a.data()->userdata, sizeof(hyd::CircuitState)), 0);
  hyd::CircuitState s;
  ASSERT_TRUE(readCircuitState(a.model(), copy, &s));
  EXPECT_EQ(s.initialized, 1.0);
  EXPECT_GT(s.p[0], 30e5);
  mj_resetData(a.model(), copy);
  readCircuitState(a.model(), copy, &s);
  EXPECT_EQ(s.initialized, 0.0);  // cleared: the next compute starts afresh
  mj_deleteData(copy);
}

// Stability: 1 and 2 ms steps, 600 s with load steps and direction changes (every 60 s): no NaN,
// pressures between the cavitation floor and the relief setting + its override (10 %).
class HydroStability : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(HydroStability, SixHundredSecondsBounded) {
  const auto [config, dt] = GetParam();
  std::string sched = "<at t=\"0\" throttle=\"100\" awd=\"1\" pump_cmd_pct=\"0\"/>";
  for (int c = 0; c < 10; ++c) {
    const double t = 60.0 * c;
    auto at = [&](double dtc, const std::string& a) { sched += "<at t=\"" + std::to_string(t + dtc) + "\" " + a + "/>"; };
    at(1, "pump_cmd_pct=\"0\" front_load_Nm=\"0\" motor_cmd_pct=\"100\"");
    at(5, "pump_cmd_pct=\"80\"");
    at(15, "front_load_Nm=\"3000\"");
    at(16, "front_load_Nm=\"8000\"");
    at(25, "front_load_Nm=\"8000\" motor_cmd_pct=\"30\"");
    at(30, "front_load_Nm=\"0\" pump_cmd_pct=\"80\"");
    at(34, "pump_cmd_pct=\"-80\"");   // direction change at speed
    at(42, "front_load_Nm=\"20000\" pump_cmd_pct=\"-60\"");  // stalled, over relief (2 x 52 kW in dual)
    at(48, "front_load_Nm=\"0\" awd=\"0\"");  // clutch off, motors stop
    at(52, "awd=\"1\" pump_cmd_pct=\"30\"");  // re-engage at speed
    at(59, "pump_cmd_pct=\"0\"");
  }
  Simulation sim(scenario("stab", rigXml(config, "manual", dt, sched)), GRADER_SIM_MODELS_DIR);
  sim.settle();
  const ParamSet& p = sim.scenario().params;
  const double hi = 1.1 * p.get("relief.pressure_bar"), lo = p.get("fluid.cavitation_floor_bar");
  double pmax = -1e9, pmin = 1e9;
  while (sim.time() < 600) {
    sim.step();
    const HydraulicSignals h = hydraulicSignals(sim.signals());
    for (double v : {h.pressure_high_bar, h.pressure_low_bar, h.pressure_motor_left_bar, h.pressure_motor_right_bar,
                     h.pressure_charge_bar}) {
      ASSERT_TRUE(std::isfinite(v)) << sim.time();
      pmax = std::max(pmax, v);
      pmin = std::min(pmin, v);
    }
  }
  EXPECT_LE(pmax, hi);
  EXPECT_GE(pmin, lo);
  std::printf("[stability] %s dt=%g: pressures %.2f .. %.1f bar over 600 s\n", config.c_str(), dt, pmin, pmax);
}

INSTANTIATE_TEST_SUITE_P(Steps, HydroStability,
                         ::testing::Values(std::make_tuple(std::string("single_pump_divider"), 0.002),
                                           std::make_tuple(std::string("single_pump_divider"), 0.001),
                                           std::make_tuple(std::string("dual_pump_pto"), 0.002)));
