#pragma once
// A bad command-line value: one line "--flag: what (got VALUE, expected ...)", exit 2. It is an
// InputError (main() catches those), with the flag in place of "FILE:LINE".
#include <string>

#include "core/input_error.h"

namespace gs::render {

class FlagError : public InputError {
 public:
  FlagError(const std::string& flag, const std::string& what)
      : InputError(flag, 0, what), msg_(flag + ": " + what) {}
  const char* what() const noexcept override { return msg_.c_str(); }

 private:
  std::string msg_;
};

}  // namespace gs::render
