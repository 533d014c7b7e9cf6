// Cost of one hydrostatic front-drive compute (circuit + Newton solve + binding) per
// configuration, next to the bare mj_step of the same scene. Target: compute <= 3 % of mj_step.
// The machine drives in F3 at 60 % throttle on flat ground with AWD engaged at 50 % pump stroke
// (manual control), so every valve, the divider and both motors are in play.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "scenario/scenario.h"
#include "sim/drive_registry.h"
#include "sim/simulation.h"

namespace {

gs::Scenario hydroScenario(const std::string& config) {
  const std::string path = "/tmp/grader_sim_bench_hydro_" + config + ".xml";
  std::ofstream(path) << "<scenario name=\"bench\" duration=\"1000\"><terrain type=\"flat\" surface=\"dry_clay_loam\"/>"
                         "<hydraulics config=\"" + config + "\" control=\"manual\"/>"
                         "<schedule><at t=\"0\" gear=\"3\" throttle=\"60\" awd=\"1\" pump_cmd_pct=\"50\" motor_cmd_pct=\"60\"/>"
                         "</schedule></scenario>";
  return gs::loadScenario(path, GRADER_SIM_MODELS_DIR);
}

void BM_HydroMjStepScene(benchmark::State& state) {
  gs::Simulation sim(hydroScenario("single_pump_divider"), GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 3.0) sim.step();
  for (auto _ : state) {
    mj_step(sim.model(), sim.data());
    benchmark::DoNotOptimize(sim.data()->qacc);
  }
}
BENCHMARK(BM_HydroMjStepScene)->MinTime(1.0);

void BM_HydroCompute(benchmark::State& state, const char* config, gs::HydraulicsConfig cfg) {
  gs::Simulation sim(hydroScenario(config), GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 3.0) sim.step();
  auto drive = gs::makeFrontDrive(cfg, sim.model(), sim.scenario().params, gs::HydraulicsControl::Manual);
  mjData* d = mj_copyData(nullptr, sim.model(), sim.data());  // continues from the running state
  const gs::OperatorInputs in = sim.scenario().schedule.at(3.0);
  gs::FrontDriveInput fi;
  fi.dt_s = sim.model()->opt.timestep;
  fi.in = &in;
  fi.prev = &sim.signals();
  fi.engine_speed_radps = sim.vehicle().engineSpeedRadps();
  gs::FrontDriveSignals out;
  double detail[gs::kMaxDriveColumns];
  for (auto _ : state) {
    benchmark::DoNotOptimize(drive->compute(sim.model(), d, fi, out, detail));
  }
  mj_deleteData(d);
}
BENCHMARK_CAPTURE(BM_HydroCompute, single_pump_divider, "single_pump_divider", gs::HydraulicsConfig::SinglePumpDivider)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_HydroCompute, dual_pump_pto, "dual_pump_pto", gs::HydraulicsConfig::DualPumpPto)->MinTime(1.0);

}  // namespace
