// Step cost: the bare MuJoCo step of the scene the host builds, and one whole host step
// (mj_step1 + powertrain + brakes + tyre model + mj_step2 + signals). Their ratio is the host
// overhead. The machine drives in F3 at 40 % throttle on flat ground, so contacts, tyres and the
// driveline are all in play.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

gs::Scenario benchScenario() {
  const std::string path = "/tmp/grader_sim_bench_scenario.xml";
  std::ofstream(path) << R"(<scenario name="bench" duration="1000">
    <terrain type="flat" surface="dry_clay_loam"/>
    <schedule><at t="0" gear="3" throttle="40"/></schedule></scenario>)";
  return gs::loadScenario(path, GRADER_SIM_MODELS_DIR);
}

// Warm the machine up to a steady drive so both benchmarks step the same state.
void warmUp(gs::Simulation& sim) {
  sim.settle();
  while (sim.time() < 5.0) sim.step();
}

void BM_MjStepScene(benchmark::State& state) {
  gs::Simulation sim(benchScenario(), GRADER_SIM_MODELS_DIR);
  warmUp(sim);
  mjData* d = sim.data();
  for (auto _ : state) {
    mj_step(sim.model(), d);  // the host's last forces and controls stay applied
    benchmark::DoNotOptimize(d->qacc);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MjStepScene)->MinTime(2.0);

void BM_HostStep(benchmark::State& state) {
  gs::Simulation sim(benchScenario(), GRADER_SIM_MODELS_DIR);
  warmUp(sim);
  for (auto _ : state) {
    sim.step();
    benchmark::DoNotOptimize(sim.signals());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HostStep)->MinTime(2.0);

}  // namespace
