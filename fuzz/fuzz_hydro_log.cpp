// hydro-replay logs (engine speed + pump command, cli/cmd_replay.cpp): parsed into the rig's
// manual-control schedule, which is then queried across the log.
#include "fuzz/fuzz_common.h"
#include "hydrostatic/replay/replay_log.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gs::ParamSet defaults = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
  static const std::string path = gs::fuzz::workDir() + "/hydro_log.csv";
  gs::fuzz::writeFile(path, data, size);
  return gs::fuzz::run([&] {
    const gs::HydroLog log = gs::loadHydroLog(path, defaults);
    std::size_t hint = 0;
    const double span = log.t_s.back() - log.t_s.front();
    for (int k = 0; k <= 100; ++k) log.schedule.at(span * k / 100.0, &hint);
  });
}
