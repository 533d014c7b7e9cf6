#pragma once
// Bad user input: always reported as one line "FILE:LINE: what (got VALUE, expected ...)", exit 2.
// Line 0 means the fault is the file (or flag) as a whole (missing, unreadable): "FILE: what".
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gs {

// A time [s] with the digits that matter: at most 4 decimals (0.1 ms, finer than any timestep
// a scenario allows), trailing zeros dropped ("2", "0.25", "12.3456").
inline std::string formatTime(double t_s) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4f", t_s);
  std::string s = b;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(oneLine(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what)) {}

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

// A simulation that failed (divergence, NaN): exit 3, with the simulated time and the cause.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(double t_s, const std::string& cause)
      : std::runtime_error("simulation failed at t=" + formatTime(t_s) + " s: " + cause),
        t_s(t_s), cause(cause) {}
  double t_s;
  std::string cause;
};

// An output that could not be written whole (disk full, I/O error, a failed rename): exit 5.
// One line naming the file and the system's reason; the rows written before it are whole, and
// summary.json says "complete": false with "output_failure" where it can still be written.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what, int err)
      : std::runtime_error(path + ": " + what + " (" + std::strerror(err) + ")"), path(path), err(err) {}
  std::string path;
  int err;
};

// The run was stopped by SIGINT or SIGTERM at the end of a step (core/stop_signal.h): exit
// 128 + signal. The files hold whole rows; summary.json says "complete": false, "terminated".
class Terminated : public std::runtime_error {
 public:
  Terminated(int sig, const std::string& what) : std::runtime_error(what), sig(sig) {}
  int sig;
};

}  // namespace gs
