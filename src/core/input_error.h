#pragma once
// Bad user input: always reported as one line "FILE:LINE: what (got VALUE, expected ...)", exit 2.
#include <stdexcept>
#include <string>

namespace gs {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + what) {}
};

// A simulation that failed (divergence, NaN): exit 3, with the simulated time and the cause.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(double t_s, const std::string& cause)
      : std::runtime_error("simulation failed at t=" + std::to_string(t_s) + " s: " + cause),
        t_s(t_s) {}
  double t_s;
};

}  // namespace gs
