#pragma once
// Bad user input: always reported as one line "FILE:LINE: what (got VALUE, expected ...)", exit 2.
#include <stdexcept>
#include <string>

namespace gs {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(oneLine(file + ":" + std::to_string(line) + ": " + what)) {}

 private:
  // Quoted user text may hold newlines or other control bytes: escaped, so the message stays
  // one line on any terminal.
  static std::string oneLine(const std::string& s) {
    static const char* hex = "0123456789abcdef";
    std::string o;
    o.reserve(s.size());
    for (unsigned char c : s) {
      if (c == '\n') o += "\\n";
      else if (c == '\t') o += "\\t";
      else if (c < 0x20 || c == 0x7f) o += std::string("\\x") + hex[c >> 4] + hex[c & 15];
      else o += static_cast<char>(c);
    }
    return o;
  }
};

// Throws InputError(path, 0, ...) unless `path` is a readable regular file (not a directory,
// FIFO or device: reading those can block or never end).
void requireRegularFile(const std::string& path);
bool isRegularFile(const std::string& path);

// A simulation that failed (divergence, NaN): exit 3, with the simulated time and the cause.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(double t_s, const std::string& cause)
      : std::runtime_error("simulation failed at t=" + std::to_string(t_s) + " s: " + cause),
        t_s(t_s), cause(cause) {}
  double t_s;
  std::string cause;
};

}  // namespace gs
