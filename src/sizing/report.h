#pragma once
// Text renderings of a sizing result: the terminal sizing sheet, the parameter file a scenario
// includes (<params file="design.xml"/>), the traction-speed table and its gnuplot script.
#include <string>
#include <vector>

#include "sizing/sizing.h"

namespace gs::sizing {

// The sizing sheet: inputs, results with units and equation numbers, chosen units, margins.
std::string textReport(const Spec& s, const Result& r);

// One parameter of the written design: name, value, source line.
struct DesignParam {
  std::string name;
  double value;
  std::string source;
};
// The parameters `grader-sim run` needs to simulate the design (README "Parameter file").
std::vector<DesignParam> designParams(const Spec& s, const Result& r);
std::string paramsXml(const Spec& s, const Result& r);

// Traction-speed table (Fig 2.3): speed_kmh,traction_N,power_kW,limit
std::string characteristicCsv(const Result& r);
// gnuplot script drawing `csvPath` into `pngPath`, the corner point marked.
std::string gnuplotScript(const Spec& s, const Result& r, const std::string& csvPath,
                          const std::string& pngPath);

}  // namespace gs::sizing
