// Parameter files (models/params/*.xml): as declarations (loadFile) and as a scenario's
// <params file="..."/> overrides of the defaults (overrideFromFile).
#include "fuzz/fuzz_common.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gs::ParamSet defaults = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
  static const std::string path = gs::fuzz::workDir() + "/params.xml";
  gs::fuzz::writeFile(path, data, size);
  gs::fuzz::run([&] {
    gs::ParamSet p;
    p.loadFile(path);
  });
  return gs::fuzz::run([&] {
    gs::ParamSet d = defaults;
    d.overrideFromFile(path);
  });
}
