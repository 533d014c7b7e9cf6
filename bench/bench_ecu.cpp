// Cost of one AWD controller step (plugins/hydrostatic/ecu): decoding four J1939 frames, the
// state machine and the control law. Target: < 1 % of a ~25 us simulation step (< 250 ns).
// Two cases: active AWD in F3 (the full control law) and creep. The inputs change a little every
// iteration (the CCVS1 speed and the pressure) so nothing is constant-folded.
#include <benchmark/benchmark.h>

#include <string>

#include "core/params.h"
#include "hydrostatic/ecu/ecu.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "hydrostatic/ecu/j1939.h"

namespace {

using namespace gs::ecu;
namespace j = gs::j1939;

EcuParams benchParams() {
  gs::ParamSet ps;
  ps.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/ecu.xml");
  return loadEcuParams(ps);
}

EcuInput benchInput(Mode mode, int gear) {
  EcuInput in;
  in.eec1 = j::encode(j::Eec1{j::valid(50), j::valid(45), j::valid(1800)});
  in.eec2 = j::encode(j::Eec2{j::valid(40)});
  in.etc2 = j::encode(j::Etc2{j::gear(gear), j::gear(gear)});
  j::Ccvs1 c;
  c.wheel_speed_kmh = j::valid(8);
  c.brake = j::Switch::Off;
  in.ccvs1 = j::encode(c);
  in.awd_button = true;
  in.mode = mode;
  in.direction = 1;
  in.motor_speed_left_rpm = 1000;
  in.motor_speed_right_rpm = 1010;
  in.pump_pressure_high_bar = 150;
  in.pump_pressure_low_bar = 22;
  return in;
}

void runBench(benchmark::State& state, Mode mode, int gear) {
  const EcuParams p = benchParams();
  EcuState s{};
  EcuInput in = benchInput(mode, gear);
  unsigned k = 0;
  for (auto _ : state) {
    ++k;
    in.ccvs1.data[1] = static_cast<std::uint8_t>(k);  // speed LSB: 8 km/h + 0..1 km/h
    in.pump_pressure_high_bar = 150 + (k & 15);
    EcuOutput o = ecuStep(p, s, in, 0.002);
    benchmark::DoNotOptimize(o);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EcuStepActive(benchmark::State& state) { runBench(state, Mode::WorkTravel, 3); }
BENCHMARK(BM_EcuStepActive);

void BM_EcuStepCreep(benchmark::State& state) { runBench(state, Mode::Creep, 0); }
BENCHMARK(BM_EcuStepCreep);

}  // namespace
