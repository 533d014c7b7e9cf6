// Step cost: the bare MuJoCo step of the physics model the host builds (the scene without the
// machine's drawn-only geoms, src/sim/machine_mjcf.h), the same step on the full visual model
// (what every run stepped before the two were split), and one whole host step (mj_step1 +
// powertrain + brakes + tyre model + mj_step2 + signals). (HostStep - MjStepScene) / MjStepScene
// is the host's share (docs/performance.md). The machine drives in F3 at 40 % throttle on flat
// ground, so contacts, tyres and the driveline are all in play.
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

// Steps `m` from the warm state in `from` (a model with the same bodies and joints). The host's
// last forces and controls stay applied; without the host the machine would drift off the
// driving state, so it goes back to the warm snapshot every 0.2 s of simulated time.
void stepBare(benchmark::State& state, const mjModel* m, const mjModel* fromModel, const mjData* from) {
  mjData* warm = mj_makeData(m);
  warm->time = from->time;
  mju_copy(warm->qpos, from->qpos, fromModel->nq);
  mju_copy(warm->qvel, from->qvel, fromModel->nv);
  mju_copy(warm->qacc_warmstart, from->qacc_warmstart, fromModel->nv);
  mju_copy(warm->qfrc_applied, from->qfrc_applied, fromModel->nv);
  mju_copy(warm->ctrl, from->ctrl, fromModel->nu);
  mju_copy(warm->userdata, from->userdata, fromModel->nuserdata);
  mjData* d = mj_copyData(nullptr, m, warm);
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
  mj_deleteData(d);
  mj_deleteData(warm);
  state.SetItemsProcessed(state.iterations());
}

void BM_MjStepScene(benchmark::State& state) {
  gs::Simulation sim(benchScenario(), GRADER_SIM_MODELS_DIR);
  warmUp(sim);
  stepBare(state, sim.model(), sim.model(), sim.data());
}
BENCHMARK(BM_MjStepScene)->MinTime(2.0);

void BM_MjStepVisualModel(benchmark::State& state) {
  gs::Simulation sim(benchScenario(), GRADER_SIM_MODELS_DIR);
  warmUp(sim);
  mjModel* visual = sim.compileVisualModel();  // with the physics model's parameters applied
  stepBare(state, visual, sim.model(), sim.data());
  mj_deleteModel(visual);
}
BENCHMARK(BM_MjStepVisualModel)->MinTime(2.0);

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
