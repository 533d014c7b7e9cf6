#pragma once
// Small helpers for the powertrain's XParams::from(): read a parameter and report inconsistent
// tables as InputError at the file and line where the parameter was last set.
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/params.h"

namespace gs {
namespace pt_detail {

inline const Param& declared(const ParamSet& ps, const std::string& name) {
  auto it = ps.all().find(name);
  if (it == ps.all().end()) throw std::logic_error("parameter " + name + " is not declared");
  return it->second;
}

inline void requireSize(const ParamSet& ps, const std::string& name, size_t n) {
  const Param& p = declared(ps, name);
  if (p.value.size() != n)
    throw InputError(p.file, p.line,
                     "parameter " + name + " needs " + std::to_string(n) + " values (got " +
                         std::to_string(p.value.size()) + ")");
}

inline void requireIncreasing(const ParamSet& ps, const std::string& name) {
  const Param& p = declared(ps, name);
  for (size_t k = 1; k < p.value.size(); ++k)
    if (!(p.value[k] > p.value[k - 1]))
      throw InputError(p.file, p.line,
                       "parameter " + name + " must be strictly increasing (got " +
                           std::to_string(p.value[k - 1]) + " then " + std::to_string(p.value[k]) +
                           ")");
}

}  // namespace pt_detail
}  // namespace gs
