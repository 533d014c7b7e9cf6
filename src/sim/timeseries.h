#pragma once
// timeseries.csv (docs/design.md section 4): one header row, one row per output sample; every column
// name carries its unit. Fixed printf formats keep reruns byte-identical.
#include <cstdio>
#include <string>

#include "sim/signals.h"

namespace gs {

class TimeseriesWriter {
 public:
  explicit TimeseriesWriter(const std::string& path);  // throws InputError if it cannot open
  ~TimeseriesWriter();
  void write(const Signals& s);
  void close();
  static std::string header();

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

}  // namespace gs
