#include "sim/event_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/input_error.h"

namespace gs {

namespace {

const char* kHeader = "start_s,end_s,duration_s,kind,where,tag,peak,peak_unit,defect,explanation";

std::string num(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

// Kinds whose extreme is a minimum (a speed, a braked slip).
bool lowIsWorse(EventKind k) {
  return k == EventKind::EngineLug || k == EventKind::EngineStall || k == EventKind::WheelLock;
}

// The kind's name with the tag where the tag decides (an unwarranted lock, an opposite clutch).
std::string label(const Event& e) {
  if ((e.kind == EventKind::DividerLock || e.kind == EventKind::DividerUnlock) && !e.tag.empty())
    return e.tag + " " + toString(e.kind);
  if (e.kind == EventKind::ClutchClose && e.tag == "opposite") return std::string(toString(e.kind)) + " against the rotation";
  if (e.kind == EventKind::ReliefFlow && !e.tag.empty()) return std::string(toString(e.kind)) + " (" + e.tag + ")";
  return toString(e.kind);
}

std::vector<std::string> splitCsv(const std::string& line, bool* ok) {
  std::vector<std::string> f;
  std::string cur;
  bool inQ = false;
  *ok = true;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (inQ) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') inQ = false;
      else cur += c;
    } else if (c == '"') {
      inQ = true;
    } else if (c == ',') {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (inQ) *ok = false;
  f.push_back(cur);
  return f;
}

}  // namespace

std::string eventsCsv(const std::vector<Event>& events) {
  std::string o = std::string(kHeader) + "\n";
  for (const Event& e : events) {
    o += num("%.4f", e.start_s) + "," + num("%.4f", e.end_s) + "," + num("%.4f", e.end_s - e.start_s) + "," +
         toString(e.kind) + "," + e.where + "," + e.tag + "," + num("%.6g", e.peak) + "," + e.unit + "," +
         (e.defect ? "1" : "0") + "," + quoted(e.text) + "\n";
  }
  return o;
}

std::vector<Event> readEventsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read the events file (a run writes events.csv beside timeseries.csv)");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path, 1, "not an events.csv (expected the header \"" + std::string(kHeader) + "\")");
  std::vector<Event> out;
  for (int n = 2; std::getline(in, line); ++n) {
    bool ok = false;
    const std::vector<std::string> f = splitCsv(line, &ok);
    if (!ok || f.size() != 10) throw InputError(path, n, "malformed row (got " + std::to_string(f.size()) + " fields, expected 10)");
    Event e;
    try {
      e.start_s = std::stod(f[0]);
      e.end_s = std::stod(f[1]);
      e.peak = std::stod(f[6]);
    } catch (const std::exception&) {
      throw InputError(path, n, "malformed number in \"" + line + "\"");
    }
    int k = 0;
    while (k < kEventKinds && f[3] != toString(static_cast<EventKind>(k))) ++k;
    if (k == kEventKinds) throw InputError(path, n, "unknown event kind (got \"" + f[3] + "\")");
    e.kind = static_cast<EventKind>(k);
    e.where = f[4];
    e.tag = f[5];
    e.unit = f[7];
    e.defect = f[8] == "1";
    e.text = f[9];
    out.push_back(std::move(e));
  }
  return out;
}

nlohmann::json eventsJson(const std::vector<Event>& events) {
  nlohmann::json counts = nlohmann::json::object();
  const auto c = eventCounts(events);
  for (int k = 0; k < kEventKinds; ++k) counts[toString(static_cast<EventKind>(k))] = c[k];
  return {{"defects", defectCount(events)}, {"counts", counts}};
}

std::vector<std::string> eventColumns() {
  std::vector<std::string> cols = {"events_defects"};
  for (int k = 0; k < kEventKinds; ++k) cols.push_back(std::string("events_") + toString(static_cast<EventKind>(k)));
  return cols;
}

std::string eventCells(const nlohmann::json& j) {
  std::string row;
  const bool has = j.contains("events") && j["events"].is_object();
  row += "," + (has ? std::to_string(j["events"].value("defects", 0)) : std::string());
  for (int k = 0; k < kEventKinds; ++k) {
    const char* name = toString(static_cast<EventKind>(k));
    row += "," + (has && j["events"]["counts"].contains(name) ? std::to_string(j["events"]["counts"][name].get<int>())
                                                              : std::string());
  }
  return row;
}

std::string eventsLine(const std::vector<Event>& events) {
  if (events.empty()) return "events: none";
  // Groups in order of first appearance, defects first; the controller's state changes last.
  struct Group {
    std::string label;
    int n = 0;
    double peak = 0;
    std::string unit;
    bool low = false;
  };
  std::vector<Group> bad, info;
  int states = 0;
  for (const Event& e : events) {
    if (e.kind == EventKind::AwdState) {
      ++states;
      continue;
    }
    std::vector<Group>& gs = e.defect ? bad : info;
    const std::string l = label(e);
    auto g = std::find_if(gs.begin(), gs.end(), [&](const Group& x) { return x.label == l; });
    if (g == gs.end()) {
      gs.push_back({l, 0, e.peak, e.unit, lowIsWorse(e.kind)});
      g = gs.end() - 1;
    }
    ++g->n;
    g->peak = g->low ? std::min(g->peak, e.peak) : std::max(g->peak, e.peak);
  }
  auto list = [](const std::vector<Group>& gs) {
    std::string s;
    for (const Group& g : gs) {
      char b[64];
      std::snprintf(b, sizeof b, "%.3g", g.peak);
      s += (s.empty() ? "" : ", ") + std::to_string(g.n) + " " + g.label + " (" + (g.low ? "lowest " : "peak ") + b +
           (g.unit.empty() ? std::string() : " " + g.unit) + ")";
    }
    return s;
  };
  int nbad = 0;
  for (const Group& g : bad) nbad += g.n;
  std::string line = "events: ";
  if (nbad > 0) line += std::to_string(nbad) + (nbad == 1 ? " defect: " : " defects: ") + list(bad);
  else line += "no defects";
  if (!info.empty()) line += "; also " + list(info);
  if (states > 0) line += "; " + std::to_string(states) + " awd_state change" + (states == 1 ? "" : "s");
  return line;
}

std::string eventsTable(const std::vector<Event>& events) {
  std::ostringstream o;
  char b[512];
  std::snprintf(b, sizeof b, "%9s %9s  %-22s %-24s %-12s %12s  %s\n", "start [s]", "end [s]", "kind", "where", "tag",
                "peak", "explanation");
  o << b;
  for (const Event& e : events) {
    char peak[48];
    std::snprintf(peak, sizeof peak, "%.4g %s", e.peak, e.unit.c_str());
    std::snprintf(b, sizeof b, "%9.3f %9.3f %s%-22s %-24s %-12s %12s  ", e.start_s, e.end_s, e.defect ? "!" : " ",
                  toString(e.kind), e.where.c_str(), e.tag.c_str(), peak);
    o << b << e.text << "\n";
  }
  o << events.size() << " events, " << defectCount(events) << " defects (marked !)\n";
  return o.str();
}

}  // namespace gs
