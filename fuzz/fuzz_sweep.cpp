// Sweep files (src/sweep/sweep.h): loadSweep (with its base scenario) and, for grids small enough
// to expand per input, every run's substituted and validated scenario.
//
// The input is written into a copy of the scenarios/ layout (links to the real files), so the
// seeds' relative base="..." paths resolve as they do for users.
#include <sys/stat.h>

#include <dirent.h>

#include "fuzz/fuzz_common.h"
#include "sweep/sweep.h"

namespace {

void linkAll(const std::string& from, const std::string& to) {
  ::mkdir(to.c_str(), 0700);
  DIR* d = ::opendir(from.c_str());
  if (!d) std::abort();
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".xml") == 0)
      if (::symlink((from + "/" + n).c_str(), (to + "/" + n).c_str()) != 0) std::abort();
  }
  ::closedir(d);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = [] {
    const std::string root = gs::fuzz::workDir() + "/scenarios";
    linkAll(GRADER_SIM_SCENARIOS_DIR, root);
    linkAll(std::string(GRADER_SIM_SCENARIOS_DIR) + "/experiments", root + "/experiments");
    return root + "/experiments/fuzz_sweep.xml";
  }();
  gs::fuzz::writeFile(path, data, size);
  return gs::fuzz::run([&] {
    const gs::SweepSpec sp = gs::loadSweep(path, GRADER_SIM_MODELS_DIR);
    std::size_t total = 1;
    for (const gs::SweepVary& v : sp.vary) total *= v.values.size();
    // Bigger grids are validated the same way, only slower than a fuzz input should take.
    if (total <= 64) gs::expandSweep(sp);
  });
}
