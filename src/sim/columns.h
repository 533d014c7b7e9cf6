#pragma once
// What each timeseries.csv column means, for people: docs/columns.md is generated from this and
// the writer's own column list (TimeseriesWriter::header()), and a test keeps it current.
#include <string>
#include <vector>

namespace gs {

struct ColumnDoc {
  std::string name, unit, meaning;
};

// One entry per column of TimeseriesWriter::header(), in its order. Throws std::logic_error
// naming a column that has no meaning here (a column added without documentation).
std::vector<ColumnDoc> timeseriesColumnDocs();

// The unit a column name ends in ("_Nm" -> "N m", "_pct" -> "%", none -> "-").
std::string unitOfColumn(const std::string& name);

// docs/columns.md.
std::string columnsMarkdown();

}  // namespace gs
