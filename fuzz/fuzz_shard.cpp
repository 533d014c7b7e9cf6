// shard.json (src/sweep/sweep_merge.cpp): mergeSweeps on a shard folder whose shard.json is the
// input, beside a fixed sweep.csv. Types, ranges ("shards": 0 once divided by zero), torn JSON:
// every input either merges or is a one-line InputError (issue 26).
#include <sys/stat.h>

#include "fuzz/fuzz_common.h"
#include "sweep/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = [] {
    const std::string d = gs::fuzz::workDir() + "/shard-0-of-2";
    ::mkdir(d.c_str(), 0700);
    const std::string csv = "run,name,complete\n0,s_0,1\n2,s_2,1\n";
    gs::fuzz::writeFile(d + "/sweep.csv", reinterpret_cast<const uint8_t*>(csv.data()), csv.size());
    return d;
  }();
  gs::fuzz::writeFile(dir + "/shard.json", data, size);
  return gs::fuzz::run([&] { gs::mergeSweeps({dir}, gs::fuzz::workDir() + "/merged"); });
}
