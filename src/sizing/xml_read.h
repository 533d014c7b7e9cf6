#pragma once
// Attribute readers shared by the SPEC and the catalogue files (internal to src/sizing).
#include <tinyxml2.h>

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/xml_util.h"

namespace gs::sizing {

// A numeric attribute that must be present, in [lo, hi].
inline double requiredNumber(const tinyxml2::XMLElement* e, const char* attr, const std::string& file,
                             double lo, double hi) {
  xml::required(e, attr, file);
  return xml::number(e, attr, file, lo, hi, 0);
}

inline int integerAttr(const tinyxml2::XMLElement* e, const char* attr, const std::string& file, int lo,
                       int hi, int def) {
  if (!xml::hasAttr(e, attr)) return def;
  const double x = xml::number(e, attr, file, lo, hi, def);
  if (x != std::floor(x))
    throw InputError(file, e->GetLineNum(),
                     std::string(attr) + " must be a whole number (got " + e->Attribute(attr) +
                         ", expected an integer " + std::to_string(lo) + " .. " +
                         std::to_string(hi) + ")");
  return static_cast<int>(x);
}

}  // namespace gs::sizing
