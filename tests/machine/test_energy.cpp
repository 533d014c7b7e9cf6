// The run's energy ledger in summary.json (src/sim/energy_ledger.h), AWD on the level, F2 at 70 %
// throttle, a 30 kN draft demand at the blade, 10 s:
//   - fuel_l is the integral of the fuel_rate_lph column (sampled every step here): 0.1 %;
//   - the front drive's circuit losses (heat_kJ less the hub gear's) close its ledger: pump shaft
//     energy = motor shaft energy + losses + stored (conservation, as the plugin's rig tests and tools/soak check): 2 %
//     of the pump shaft energy;
//   - the engine cannot beat its best BSFC: brake work / fuel energy <= 3.6 MJ/kWh / (208 g/kWh x
//     42.8 MJ/kg) = 0.404;
//   - the drawbar work is 30 kN x the distance, the draft being the full demand once the machine
//     moves faster than 1 km/h (tanh(2.8) = 0.993): 2 %;
//   - the per-km and per-kN-km figures are the ratios they say.
// Cost in Release: about 2 s.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/harness.h"
#include "sim/energy_ledger.h"
#include "sim/runner.h"

using namespace gs;
using namespace gs::test;

TEST(EnergyLedger, FuelHeatAndDrawbarWorkAddUp) {
  const Scenario sc = scenario("ledger",
                               "<scenario name=\"ledger\" duration=\"10\" timestep=\"0.002\" output_dt=\"0.002\">"
                               "<terrain type=\"flat\" surface=\"dry_clay_loam\"/><hydraulics config=\"single_pump_divider\"/>"
                               "<schedule><at t=\"0\" gear=\"2\" throttle=\"70\" awd=\"1\" mode=\"work\" blade_force_N=\"30000\"/>"
                               "</schedule></scenario>");
  RunOptions o;
  o.out_dir = ::testing::TempDir() + testTag() + "_out";
  const nlohmann::json j = runScenario(sc, GRADER_SIM_MODELS_DIR, o);

  std::ifstream f(o.out_dir + "/timeseries.csv");
  std::string line;
  std::getline(f, line);
  std::size_t col = 0;
  {
    std::stringstream hs(line);
    std::size_t k = 0;
    for (std::string x; std::getline(hs, x, ','); ++k)
      if (x == "fuel_rate_lph") col = k;
  }
  ASSERT_GT(col, 0u);
  double fuel = 0;
  bool first = true;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string x;
    for (std::size_t k = 0; k <= col; ++k) std::getline(ss, x, ',');
    if (!first) fuel += std::stod(x) * 0.002 / 3600;  // the t = 0 row is before the first step
    first = false;
  }
  const double fuelL = j["fuel_l"];
  EXPECT_NEAR(fuelL, fuel, 1e-3 * fuel);
  EXPECT_GT(fuelL, 0.01);

  const double pump = j["pump_shaft_energy_kJ"], motor = j["motor_shaft_energy_kJ"], stored = j["hydraulic_stored_kJ"];
  EXPECT_GT(pump, 10.0);
  // heat_kJ also holds the hub gear's loss, which lies after the motor shaft.
  EXPECT_NEAR(j["heat_kJ"].get<double>() - j["loss_hub_kJ"].get<double>(), pump - motor - stored, 0.02 * pump);

  EXPECT_LE(j["engine_work_kJ"].get<double>() / j["fuel_energy_kJ"].get<double>(), 3.6 / (0.208 * 42.8));
  EXPECT_GT(j["engine_heat_kJ"].get<double>(), 0.0);

  const double dist = j["distance_m"];
  EXPECT_NEAR(j["drawbar_work_kJ"].get<double>(), 30.0 * dist, 0.02 * 30.0 * dist);
  EXPECT_NEAR(j["fuel_per_km_l"].get<double>(), fuelL / (dist / 1000), 1e-9);
  EXPECT_NEAR(j["fuel_per_drawbar_work_l_per_kNkm"].get<double>(), fuelL / (j["drawbar_work_kJ"].get<double>() / 1000), 1e-9);
  EXPECT_NEAR(j["fuel_rate_mean_lph"].get<double>(), fuelL / (10.0 / 3600), 1e-9);
}

// hydraulic_efficiency whichever way the power flows (issue 25, minor): delivered over supplied
// hydraulic energy. Fed by hand (closed form): 2 s of the pump driving (in 10 kW, out 8 kW), then
// 1 s of the wheels driving back (the motors supply 6 kW, the pump takes 4.5 kW back to the
// engine: in -4.5, out -6). Net out / in would be (16 - 6) / (20 - 4.5) = 0.645, a figure of
// nothing; delivered / supplied = (16 + 4.5) / (20 + 6) = 0.788. Only back-flow: 4.5 / 6 = 0.75
// (net out / in read 0 there before).
TEST(EnergyLedger, HydraulicEfficiencyWhicheverWayThePowerFlows) {
  const double dt = 0.002;
  auto feed = [&](gs::EnergyLedger& l, double in_kW, double out_kW, double seconds) {
    gs::Signals s;
    s.hyd.hydraulic_power_in_kW = in_kW;
    s.hyd.hydraulic_power_out_kW = out_kW;
    for (int i = 0; i < static_cast<int>(seconds / dt + 0.5); ++i) l.add(s, dt);
  };
  gs::EnergyLedger both(0.835, 42.8e6);
  feed(both, 10, 8, 2);
  feed(both, -4.5, -6, 1);
  const nlohmann::json j = both.json(0, 3);
  // Rectangle sums of constants: exact but for the double sums' rounding (1e-12 relative).
  EXPECT_NEAR(j["hydraulic_energy_supplied_kJ"].get<double>(), 26.0, 1e-9);
  EXPECT_NEAR(j["hydraulic_energy_delivered_kJ"].get<double>(), 20.5, 1e-9);
  EXPECT_NEAR(j["hydraulic_efficiency"].get<double>(), 20.5 / 26.0, 1e-12);
  EXPECT_NEAR(j["hydraulic_energy_in_kJ"].get<double>(), 15.5, 1e-9);  // the net figures stay as they were
  gs::EnergyLedger back(0.835, 42.8e6);
  feed(back, -4.5, -6, 1);
  EXPECT_NEAR(back.json(0, 1)["hydraulic_efficiency"].get<double>(), 0.75, 1e-12);
}
