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
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  // The host's last forces and controls stay applied; without the host the machine would drift
  // off the driving state, so it goes back to the warm snapshot every 0.2 s of simulated time.
  mjData* warm = mj_copyData(nullptr, m, d);
  long k = 0;
  for (auto _ : state) {
    mj_step(m, d);
    benchmark::DoNotOptimize(d->qacc);
    if (++k % 100 == 0) {
      state.PauseTiming();
      mj_copyData(d, m, warm);
      state.ResumeTiming();
    }
  }
  mj_deleteData(warm);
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
