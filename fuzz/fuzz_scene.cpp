// Scenario -> MJCF scene -> MuJoCo model -> a short run: every scenario the parser accepts must
// build a scene MuJoCo accepts and a machine the simulator can bind (an InputError after the
// parser said yes is our bug, so it aborts here), then settle and step 0.1 s. A diverging run
// (SimulationError, exit 3) is a defined outcome for odd but valid inputs and is accepted.
// Slow (a model compile per input, ~20 inputs/s): the other targets cover the parser itself.
#include "fuzz/fuzz_common.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gs::ParamSet defaults = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
  static const std::string path = gs::fuzz::workDir() + "/scene.xml";
  gs::fuzz::writeFile(path, data, size);
  gs::Scenario sc;
  try {
    sc = gs::loadScenario(path, defaults);
  } catch (const gs::InputError& e) {
    gs::fuzz::checkMessage(e);
    return 0;
  }
  try {
    gs::Simulation sim(sc, GRADER_SIM_MODELS_DIR);
    sim.settle();
    while (sim.time() < 0.1) sim.step();
  } catch (const gs::SimulationError&) {
  } catch (const gs::InputError& e) {
    std::fprintf(stderr, "accepted scenario, rejected scene: %s\n", e.what());
    std::abort();
  }
  return 0;
}
