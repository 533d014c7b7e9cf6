#pragma once
// Named parameters with units in their names, loaded from XML files under models/params/.
//
//   <params>
//     <param name="vehicle.mass_kg" value="16000" min="1000" max="80000"
//            source="HMK 600 MG class 16-20 t; Cat 140H 14 724 kg"/>
//     <param name="transmission.ratio_forward" value="121.6 73.0 47.6 31.3 21.1 13.7" source="..."/>
//   </params>
//
// Every parameter is declared once, with a source; scenarios may only override declared names.
// A declaration may say from="other.name": its value then follows that parameter's (declared or
// overridden) until the parameter itself is overridden; `value` is the declared default's copy.
#include <map>
#include <string>
#include <vector>

namespace gs {

struct Param {
  std::vector<double> value;  // scalar parameters have one element
  double min = -1e300, max = 1e300;
  std::string source;         // one-line provenance
  std::string file;           // where it was last set
  int line = 0;
  // Declared `from="other.name"`: a copy of another parameter (one source: a controller's copy of
  // the plant data follows the plant), until it is itself overridden.
  std::string from;
  bool overridden = false;    // set by set() / overrideFromFile() after its declaration
};

class ParamSet {
 public:
  // Loads declarations from a params XML file. Redeclaring a name is an InputError.
  void loadFile(const std::string& path);
  // Loads every *.xml in a directory, in sorted order.
  void loadDir(const std::string& dir);
  // Overrides a declared parameter from text (space-separated numbers); range-checked.
  void set(const std::string& name, const std::string& text, const std::string& file, int line);
  // Applies a params file of overrides (same format, no new names, source optional).
  void overrideFromFile(const std::string& path);

  bool has(const std::string& name) const { return params_.count(name) != 0; }
  double get(const std::string& name) const;                      // scalar; throws if absent
  const std::vector<double>& vec(const std::string& name) const;  // vector; throws if absent
  const std::map<std::string, Param>& all() const { return params_; }

 private:
  // Copies every from= parameter not overridden from its source (range-checked).
  void follow();
  std::map<std::string, Param> params_;
};

class ParamSet;
// A check across parameters failed: InputError("WHAT", naming them all) at the line a user
// wrote, that of the first of `names` a scenario or params file overrode (else where the first
// is declared: a models file that contradicts itself).
[[noreturn]] void crossParamError(const ParamSet& ps, const std::vector<std::string>& names, const std::string& what);

// Whether `text` is a plain decimal number: [+-]digits[.digits][e[+-]digits] (no hex, inf, nan).
bool isDecimal(const std::string& text);
// Parses a finite decimal number; throws InputError naming file/line/what on NaN, Inf, hex or junk.
double parseNumber(const std::string& text, const std::string& file, int line,
                   const std::string& what);
std::vector<double> parseNumbers(const std::string& text, const std::string& file, int line,
                                 const std::string& what);

}  // namespace gs
