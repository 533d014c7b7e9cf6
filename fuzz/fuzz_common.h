#pragma once
// Shared by the libFuzzer targets (fuzz/README.md). Each target writes the input bytes to a file
// and calls the same loader the CLI calls on a user's file, so what is fuzzed is what users hit.
//
// The contract checked on every input: the loader either returns, or throws gs::InputError whose
// message is one line "FILE:LINE: ..." (any other exception escapes and libFuzzer reports it as
// a crash: the CLI would turn it into "internal error", exit 3, for what is bad input). ASan and
// UBSan report memory and undefined-behaviour errors; libFuzzer reports hangs and memory blow-ups.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <string>

#include "core/input_error.h"

namespace gs::fuzz {

// A private directory for this process's input files (removed by the OS tmp cleaner, not us:
// libFuzzer may exit from any point).
inline const std::string& workDir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/gs_fuzz_XXXXXX";
    if (!::mkdtemp(tmpl.data())) std::abort();
    return tmpl;
  }();
  return dir;
}

inline void writeFile(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

// The message contract of InputError: one line, "FILE:LINE: text" ("FILE: text" for the file as
// a whole).
inline void checkMessage(const gs::InputError& e) {
  const std::string m = e.what();
  static const std::regex form(R"(^[^\n]+: [^\n]+$)");
  if (!std::regex_match(m, form)) {
    std::fprintf(stderr, "bad InputError message: [%s]\n", m.c_str());
    std::abort();
  }
}

// Runs `body`, accepting InputError (checked) as the normal answer to bad input.
template <class F>
int run(F&& body) {
  try {
    body();
  } catch (const gs::InputError& e) {
    checkMessage(e);
  }
  return 0;
}

}  // namespace gs::fuzz
