// Sizing SPEC files (src/sizing/README.md): loadSpec, the catalogues it names, size() or (with
// <components>) check(), the characteristic and every text output `grader-sim size` writes.
#include "fuzz/fuzz_common.h"
#include "sizing/report.h"
#include "sizing/sizing.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = gs::fuzz::workDir() + "/spec.xml";
  gs::fuzz::writeFile(path, data, size);
  return gs::fuzz::run([&] {
    const gs::sizing::Spec s = gs::sizing::loadSpec(path, GRADER_SIM_MODELS_DIR);
    // A SPEC with <components> is a --check SPEC; the other a sizing SPEC (as `grader-sim size`).
    const gs::sizing::Result r =
        s.components_given ? gs::sizing::check(s)
                           : gs::sizing::size(s, gs::sizing::loadCatalogue(s.pumps_file, "pumps"),
                                              gs::sizing::loadCatalogue(s.motors_file, "motors"));
    for (int k = 0; k <= 20; ++k) gs::sizing::tractionAt(s, r, 1.2 * r.v_max_kmh * k / 20.0);
    gs::sizing::textReport(s, r);
    if (!r.check_mode) gs::sizing::paramsXml(s, r);
    gs::sizing::characteristicCsv(r);
    gs::sizing::gnuplotScript(s, r, "c.csv", "c.png");
  });
}
