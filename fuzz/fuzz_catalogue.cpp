// Component catalogues (models/catalogue/pumps.xml, motors.xml), read as either kind.
#include "fuzz/fuzz_common.h"
#include "sizing/sizing.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = gs::fuzz::workDir() + "/catalogue.xml";
  gs::fuzz::writeFile(path, data, size);
  gs::fuzz::run([&] { gs::sizing::loadCatalogue(path, "pumps"); });
  return gs::fuzz::run([&] { gs::sizing::loadCatalogue(path, "motors"); });
}
