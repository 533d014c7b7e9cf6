// Sweep throughput: the same 8-run gradeability grid (20 s climbs from rest) with 1, 2, 4 threads.
// items_per_second x 60 = runs per minute; the 2-thread / 1-thread ratio is the scaling (issue:
// >= 1.8x on 2 cores). Wall time (UseRealTime), one iteration each.
//   build/benchmarks --benchmark_filter=Sweep
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "sweep/sweep.h"

namespace {

std::string sweepFile() {
  const std::string base = "/tmp/grader_sim_bench_sweep_base.xml";
  std::ofstream(base) << R"(<scenario name="b" duration="20" output_dt="0.05">
    <terrain type="slope" grade_percent="10" surface="dry_clay_loam"/>
    <hydraulics config="none"/>
    <schedule><at t="0" gear="1" throttle="100" awd="1"/></schedule></scenario>)";
  const std::string p = "/tmp/grader_sim_bench_sweep.xml";
  std::ofstream(p) << "<sweep name=\"bench\" base=\"" << base << R"(">
    <vary name="hydraulics.config" values="none single_pump_divider"/>
    <vary name="terrain.grade_percent" values="5 10 15 20"/>
    <output column="climbed"/><output column="final_speed_kmh"/></sweep>)";
  return p;
}

void BM_Sweep(benchmark::State& state) {
  const gs::SweepSpec spec = gs::loadSweep(sweepFile(), GRADER_SIM_MODELS_DIR);
  const auto runs = gs::expandSweep(spec);
  gs::SweepOptions o;
  o.jobs = static_cast<int>(state.range(0));
  o.quiet = true;
  o.out_dir = "/tmp/grader_sim_bench_sweep_out_j" + std::to_string(o.jobs);
  for (auto _ : state) gs::runSweep(spec, runs, o);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(runs.size()));
  state.counters["runs_per_min"] = benchmark::Counter(60.0 * state.iterations() * runs.size(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->Arg(4)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
