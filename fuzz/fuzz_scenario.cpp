// Scenario files (docs/design.md section 4): loadScenario, then the schedule queried across the run.
#include "fuzz/fuzz_common.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gs::ParamSet defaults = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
  static const std::string path = gs::fuzz::workDir() + "/scenario.xml";
  gs::fuzz::writeFile(path, data, size);
  return gs::fuzz::run([&] {
    const gs::Scenario sc = gs::loadScenario(path, defaults);
    std::size_t hint = 0;
    for (int k = 0; k <= 100; ++k) sc.schedule.at(sc.duration_s * k / 100.0, &hint);
  });
}
