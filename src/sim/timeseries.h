#pragma once
// timeseries.csv (docs/design.md section 4): one header row, one row per output sample; every column
// name carries its unit. Fixed printf formats keep reruns byte-identical.
#include <memory>
#include <string>
#include <vector>

#include "sim/signals.h"

namespace gs {

// One column: its name (with unit), its printf format and how to read it from the signals: a
// host column by `get`, a drive plugin's column (drive_registry.h) from Signals::drive_detail.
struct TimeseriesColumn {
  const char* name;
  const char* fmt;  // "%.Ng" (N significant digits), "%.Nf" (N decimals) or "%.0f" (integer)
  double (*get)(const Signals&);
  int detail = -1;  // index into Signals::drive_detail when get is null
  double value(const Signals& s) const { return get ? get(s) : s.drive_detail[detail]; }
};
// Every column of timeseries.csv, in file order (the Python module reads the same table).
const std::vector<TimeseriesColumn>& timeseriesColumns();

class OutputFile;

// Every write is checked (core/files.h): a row that cannot be written throws OutputError and
// the file ends on the last whole row; close() flushes and syncs, checked too.
class TimeseriesWriter {
 public:
  explicit TimeseriesWriter(const std::string& path);  // OutputError if it cannot be created
  // Goes on with a file it wrote (run --resume): cut to its first `keep` bytes, no new header.
  TimeseriesWriter(const std::string& path, long long keep);
  ~TimeseriesWriter();
  void write(const Signals& s);
  void close();
  // Every row so far on disk (flushed, fsynced); bytes() is then the file's length.
  void sync();
  long long bytes() const;
  static std::string header();

 private:
  std::unique_ptr<OutputFile> f_;
};

}  // namespace gs
