// ecu-replay logs (raw J1939 frames + sensors, cli/cmd_replay.cpp): parsed, then the AWD
// controller run over every row from power-on (the J1939 decoders see arbitrary bytes).
#include "fuzz/fuzz_common.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "hydrostatic/replay/replay_log.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gs::ecu::EcuParams p = gs::ecu::loadEcuParams(gs::loadDefaultParams(GRADER_SIM_MODELS_DIR));
  static const std::string path = gs::fuzz::workDir() + "/ecu_log.csv";
  gs::fuzz::writeFile(path, data, size);
  return gs::fuzz::run([&] {
    const gs::EcuLog log = gs::loadEcuLog(path);
    gs::runEcuReplay(log, p, 0);
    gs::runEcuReplay(log, p, 0.002);
  });
}
