#include "render/plots.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/files.h"
#include "sim/event_log.h"

namespace gs::render {

namespace {

// The run's CSV, columns by name. Values are evaluated here, not in gnuplot, so a curve with
// nothing to show is known before gnuplot is asked to draw it (gnuplot stops the whole script
// at "all points y value undefined").
struct Table {
  std::map<std::string, int> index;
  std::vector<std::vector<double>> rows;
  double at(std::size_t r, const std::string& name) const { return rows[r][index.at(name)]; }
};

using Row = std::function<double(const Table&, std::size_t)>;

Row col(const std::string& name) {
  return [name](const Table& t, std::size_t r) { return t.at(r, name); };
}

struct Curve {
  Row y;
  std::vector<std::string> uses;  // columns read by y (checked before anything is drawn)
  std::string title;
  std::string style;  // colour, width, dash: lines that may overlap get different ones
  bool y2 = false;    // on the right axis
};

Curve curve(const std::string& column, const std::string& title, const std::string& style, bool y2 = false) {
  return {col(column), {column}, title, style, y2};
}

struct Panel {
  std::string ylabel, y2label;  // y2label set when some curve uses the right axis
  std::vector<Curve> curves;
  bool whole_y = false, whole_y2 = false;  // whole-number ticks (a gear, a 0/1 state)
  double quiet = 0;  // values within +-quiet count as zero (a straight run's articulation ripple)
};

struct Figure {
  std::string file, heading;
  std::vector<Panel> panels;  // stacked, sharing the time axis
};

// Line styles: colour-blind-safe colours; the second of two lines that may lie on top of each
// other is thinner and dashed, so both stay visible.
const char* kA = "lw 2.5 lc rgb '#0072b2'";
const char* kB = "lw 1.5 dt (6,4) lc rgb '#d55e00'";
const char* kC = "lw 1.5 lc rgb '#009e73'";
const char* kD = "lw 1.5 dt (2,3) lc rgb '#cc79a7'";

std::vector<Figure> figures() {
  // The rear torque is the sum of the two tandem drive torques (at the wheels); the ratio is left
  // out where the rear torque is under 200 N m (a ratio to nearly nothing means nothing).
  const Row rear = [](const Table& t, std::size_t r) {
    return t.at(r, "sprocket_torque_left_Nm") + t.at(r, "sprocket_torque_right_Nm");
  };
  const std::vector<std::string> rearCols = {"sprocket_torque_left_Nm", "sprocket_torque_right_Nm"};
  auto ratio = [rear, rearCols](const std::string& front, const std::string& title, const char* style) {
    std::vector<std::string> uses = rearCols;
    uses.push_back(front);
    return Curve{[rear, front](const Table& t, std::size_t r) {
                   const double d = rear(t, r);
                   return std::fabs(d) > 200 ? t.at(r, front) / d : NAN;
                 },
                 uses, title, style};
  };
  return {
      {"front_torque", "Front wheel torque: desired and actual (cf. thesis Fig. 4.10)",
       {{"torque [N m]", "",
         {curve("front_torque_desired_Nm", "desired", kA), curve("front_torque_actual_Nm", "actual", kB)}}}},
      {"pressures", "Hydrostatic circuit pressures (cf. thesis Fig. 4.11)",
       {{"pressure [bar]", "",
         {curve("pressure_high_bar", "high side", kA), curve("pressure_low_bar", "low side", kB)}}}},
      {"speeds", "Engine and wheel speeds (cf. thesis Fig. 4.12)",
       {{"engine speed [rpm]", "",
         {curve("engine_speed_rpm", "engine", kA), curve("engine_desired_rpm", "governor set point", kB)}},
        {"wheel speed [rpm]", "",
         {curve("wheel_speed_fl_rpm", "front left", kA), curve("wheel_speed_fr_rpm", "front right", kB),
          curve("wheel_speed_rear_rpm", "rear (mean of 4)", kC)}}}},
      {"displacements", "Pump and wheel-motor displacements (cf. thesis Fig. 4.13)",
       {{"displacement [cm^3/rev]", "",
         {curve("pump_displacement_cc", "pump", kC), curve("motor_displacement_left_cc", "motor left", kA),
          curve("motor_displacement_right_cc", "motor right", kB)}}}},
      {"vehicle_speed", "Vehicle speed and gear (cf. thesis Fig. 4.14)",
       {{"vehicle speed [km/h]", "gear [-] (F+, R-, 0 = N)",
         {curve("vehicle_speed_kmh", "vehicle speed", kA),
          curve("gear_engaged", "gear engaged (right)", kB, true)}, false, true}}},
      {"torque_ratio", "Front/rear torque split (cf. thesis Fig. 4.15)",
       {{"torque ratio front/rear [-]", "",
         {ratio("front_torque_desired_Nm", "desired front / rear", kA),
          ratio("front_torque_actual_Nm", "actual front / rear", kB)}},
        {"torque [N m]", "",
         {curve("front_torque_actual_Nm", "front (hydrostatic)", kA),
          Curve{rear, rearCols, "rear (tandems)", kC}}}}},
      {"operator", "Operator inputs, gear and AWD state",
       {{"throttle, brake, inching [%]", "",
         {curve("throttle_pct", "throttle", kA), curve("brake_pct", "brake", kC),
          curve("inching_pct", "inching", kB)}},
        {"gear [-]", "AWD [0/1]",
         {curve("gear", "gear selected", kA), curve("gear_engaged", "gear engaged", kB),
          curve("awd_button", "AWD button (right)", kC, true),
          curve("awd_active", "AWD active (right)", kD, true)}, true, true},
        {"articulation [deg]", "",
         {curve("steer_cmd_deg", "command", kA), curve("articulation_deg", "actual", kB)}, false, false, 0.05},
        {"draft [N]", "load car speed [km/h]",
         {curve("draft_demand_N", "draft demand", kA), curve("draft_force_N", "draft acting", kB),
          curve("load_speed_kmh", "load car set speed (right)", kC, true)}}}},
  };
}

Table readTable(const std::string& csvPath) {
  std::ifstream f(csvPath);
  std::string line;
  if (!f || !std::getline(f, line)) throw std::runtime_error("plots: cannot read " + csvPath);
  Table t;
  {
    std::stringstream ss(line);
    int i = 0;
    for (std::string c; std::getline(ss, c, ',');) t.index.emplace(c, i++);
  }
  while (std::getline(f, line)) {
    std::vector<double> row;
    row.reserve(t.index.size());
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      row.push_back(end == p ? NAN : v);
      p = end == p ? p + std::strcspn(p, ",") : end;
      if (*p == ',') ++p;
    }
    if (row.size() < t.index.size()) row.resize(t.index.size(), NAN);
    t.rows.push_back(std::move(row));
  }
  return t;
}

// gnuplot single-quoted strings: a quote is written twice.
std::string quoted(const std::string& t) {
  std::string q;
  for (char c : t) q += (c == '\'' ? std::string("''") : std::string(1, c));
  return q;
}

// An axis range around [lo, hi] with 6 % room each side, so a line at the top or bottom of its
// range (throttle 100 %, gear 3, AWD 1) is drawn inside the frame, not on it.
std::string paddedRange(double lo, double hi, double room = 0.06) {
  double pad = room * (hi - lo);
  if (!(pad > 0)) pad = std::max(1.0, 0.06 * std::fabs(hi));  // a constant: a band around it
  char b[96];
  std::snprintf(b, sizeof b, "[%.6g:%.6g]", lo - pad, hi + pad);
  return b;
}

// One panel after the curves with nothing to show were dropped.
struct Drawn {
  const Panel* panel;
  std::vector<std::size_t> curves;  // indices into panel->curves
  std::vector<int> dataCol;         // column of each in the figure's data file (1 = time)
};

// The figures a script draws, staged: gnuplot writes each to its temporary name and they are moved
// to their final names only when all were drawn. `what` names the command in messages and the
// script's file (.what.gp). On any failure, and when there is nothing to draw, every temporary
// (data files, script, log, figures) is removed, and `dir` too if it is left empty.
void drawStaged(const std::string& what, const std::string& dir, const std::string& script_text,
                const std::vector<std::string>& tmps, const std::vector<std::string>& finals,
                const std::vector<std::string>& dataFiles, PlotResult& res) {
  auto cleanUp = [&](bool all) {
    for (const std::string& d : dataFiles) std::remove(d.c_str());
    if (!all) return;
    for (const std::string& t : tmps) std::remove(t.c_str());
    for (const std::string& o : res.files) std::remove(o.c_str());
    rmdir(dir.c_str());  // only if empty: never removes someone's files
  };
  if (finals.empty()) {
    cleanUp(true);
    return;
  }
  const std::string script = dir + "/." + what + ".gp", log = dir + "/." + what + ".log";
  {
    std::ofstream f(script);
    f << script_text;
    if (!f) {
      cleanUp(true);
      throw std::runtime_error(what + ": cannot write " + script);
    }
  }
  const std::string err = runGnuplot(script, log);
  std::remove(script.c_str());
  std::remove(log.c_str());
  for (std::size_t i = 0; i < finals.size(); ++i)
    if (err.empty() && std::rename(tmps[i].c_str(), finals[i].c_str()) == 0) res.files.push_back(finals[i]);
  if (!err.empty() || res.files.size() != finals.size()) {
    cleanUp(true);
    throw std::runtime_error(what + ": " + (err.empty() ? std::string("cannot move the figures into place") : err));
  }
  cleanUp(false);
}

// The run's events (events.csv beside the CSV, docs/events.md) behind every panel: defects
// shaded red, the rest grey, an instant as a dashed line; the controller's state changes left
// out (the operator figure shows the AWD state). Nothing when the run has no events.csv.
std::string eventMarkers(const std::string& csvPath) {
  const std::string path = dirOf(csvPath) + "/events.csv";
  if (!std::ifstream(path)) return "";
  std::ostringstream s;
  int n = 0;
  for (const Event& e : readEventsCsv(path)) {
    if (e.kind == EventKind::AwdState || n >= 400) continue;
    const char* colour = e.defect ? "'#e41a1c'" : "'#999999'";
    ++n;
    if (e.end_s - e.start_s < 0.02)
      s << "set arrow " << n << " from " << e.start_s << ", graph 0 to " << e.start_s << ", graph 1 nohead lc rgb "
        << colour << " dt 2 lw 1 back\n";
    else
      s << "set object " << n << " rect from " << e.start_s << ", graph 0 to " << e.end_s << ", graph 1 fc rgb "
        << colour << " fs transparent solid " << (e.defect ? 0.25 : 0.12) << " noborder behind\n";
  }
  if (n > 0) s << "set label 999 'shaded: run events (red: defects; grader-sim events DIR)' at screen 0.01, screen 0.99 font 'sans,9'\n";
  return s.str();
}

}  // namespace

PlotFormat plotFormat(const std::string& name) {
  if (name == "png") return {"png", "pngcairo noenhanced size %W,%H font 'sans,11'"};
  if (name == "svg") return {"svg", "svg noenhanced size %W,%H dynamic font 'sans,11'"};
  if (name == "pdf") return {"pdf", "pdfcairo noenhanced size %Wi,%Hi font 'sans,9'"};  // inches: W/100
  throw std::invalid_argument("unknown plot format (got \"" + name + "\", expected png, svg or pdf)");
}

std::string PlotFormat::terminal(int w, int h) const {
  std::string t = term;
  const bool inches = t.find("%Wi") != std::string::npos;
  auto put = [&](const std::string& key, int v) {
    const std::size_t at = t.find(key);
    if (at == std::string::npos) return;
    char b[32];
    if (inches) std::snprintf(b, sizeof b, "%.2f", v / 100.0);
    else std::snprintf(b, sizeof b, "%d", v);
    t.replace(at, key.size() + (inches ? 1 : 0), b);
  };
  put("%W", w);
  put("%H", h);
  return t;
}

PlotResult writePlots(const std::string& csvPath, const std::string& outDir, const std::string& title,
                      const PlotFormat& fmt) {
  const std::vector<Figure> figs = figures();
  const Table table = readTable(csvPath);
  for (const Figure& f : figs)
    for (const Panel& p : f.panels)
      for (const Curve& c : p.curves)
        for (const std::string& u : c.uses)
          if (!table.index.count(u)) throw std::runtime_error("plots: " + csvPath + " has no column " + u);
  if (!table.index.count("t_s")) throw std::runtime_error("plots: " + csvPath + " has no column t_s");
  if (table.rows.size() < 2) throw std::runtime_error("plots: " + csvPath + " has fewer than two rows");

  PlotResult res;
  const std::string dir = outDir + "/plots";
  if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error("plots: cannot create " + dir + " (" + std::strerror(errno) + ")");
  std::vector<std::string> tmps, finals, dataFiles;
  const double t0 = table.at(0, "t_s"), t1 = table.at(table.rows.size() - 1, "t_s");
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile missing 'NaN'\nset grid\nset xlabel 'time [s]'\n"
    << "set xrange " << paddedRange(t0, t1) << "\n"
    // Fixed margins keep the panels' time axes aligned; the legends sit in the right margin, off
    // the data.
    << "set lmargin at screen 0.08\nset rmargin at screen 0.77\n"
    << "set key at screen 0.79, graph 1 left top Left reverse samplen 2 box opaque\n";
  s << eventMarkers(csvPath);
  for (const Figure& f : figs) {
    std::vector<Drawn> drawn;
    std::vector<std::vector<double>> series;  // the figure's data file columns after time
    for (const Panel& p : f.panels) {
      Drawn d{&p, {}, {}};
      for (std::size_t i = 0; i < p.curves.size(); ++i) {
        std::vector<double> v(table.rows.size());
        bool any = false;
        for (std::size_t r = 0; r < v.size(); ++r) any |= std::isfinite(v[r] = p.curves[i].y(table, r));
        if (!any) continue;
        series.push_back(std::move(v));
        d.curves.push_back(i);
        d.dataCol.push_back(int(series.size()) + 1);
      }
      // A panel whose every curve is zero throughout shows nothing either (hydraulics none: no
      // front drive; a run without draft).
      bool allZero = !d.curves.empty();
      for (std::size_t k = 0; k < d.curves.size() && allZero; ++k)
        for (double v : series[d.dataCol[k] - 2])
          if (std::isfinite(v) && std::fabs(v) > p.quiet) {
            allZero = false;
            break;
          }
      if (d.curves.empty())
        res.warnings.push_back("plots: " + f.file + ": \"" + p.ylabel + "\" left out (nothing to show: no finite value)");
      else if (allZero)
        ;  // said once per figure below when no panel is left, else silently: a zero panel is no news
      else
        drawn.push_back(std::move(d));
    }
    if (drawn.empty()) {
      res.warnings.push_back("plots: " + f.file + "." + fmt.ext + " left out (nothing to show: every curve zero or undefined)");
      std::remove((dir + "/" + f.file + "." + fmt.ext).c_str());  // an earlier run's figure is not this run's
      continue;
    }
    const std::string data = dir + "/." + f.file + ".dat", tmp = dir + "/." + f.file + ".tmp." + fmt.ext;
    {
      std::ofstream o(data);
      char b[64];
      for (std::size_t r = 0; r < table.rows.size(); ++r) {
        std::snprintf(b, sizeof b, "%.9g", table.at(r, "t_s"));
        o << b;
        for (const auto& v : series) {
          if (std::isfinite(v[r])) std::snprintf(b, sizeof b, ",%.9g", v[r]);
          else std::snprintf(b, sizeof b, ",NaN");
          o << b;
        }
        o << '\n';
      }
      if (!o) throw std::runtime_error("plots: cannot write " + data);
    }
    dataFiles.push_back(data);
    tmps.push_back(tmp);
    finals.push_back(dir + "/" + f.file + "." + fmt.ext);
    const int n = int(drawn.size());
    s << "set terminal " << fmt.terminal(1200, n == 1 ? 600 : 380 * n) << "\n"
      << "set output '" << quoted(tmp) << "'\n"
      << "set multiplot layout " << n << ",1 title '" << quoted(f.heading + "  -  " + title) << "'\n";
    for (const Drawn& d : drawn) {
      const Panel& p = *d.panel;
      double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
      bool usesY2 = false;
      for (std::size_t k = 0; k < d.curves.size(); ++k) {
        const int ax = p.curves[d.curves[k]].y2 ? 1 : 0;
        usesY2 |= ax == 1;
        for (double v : series[d.dataCol[k] - 2])
          if (std::isfinite(v)) lo[ax] = std::min(lo[ax], v), hi[ax] = std::max(hi[ax], v);
      }
      const int yAxis = std::isfinite(lo[0]) ? 0 : 1;  // only right-axis curves left: share its range
      s << "set ylabel '" << quoted(p.ylabel) << "'\nset yrange " << paddedRange(lo[yAxis], hi[yAxis]) << "\n";
      if (usesY2)
        s << "set y2label '" << quoted(p.y2label) << "'\nset y2tics\nset ytics nomirror\nset y2range "
          << paddedRange(lo[1], hi[1], 0.25) << "\n";  // more room than the left axis: a right-axis
                                                    // line at its top does not hide one at the left's
      else
        s << "unset y2label\nunset y2tics\nset ytics mirror\n";
      s << (p.whole_y ? "set ytics 1\n" : "set ytics autofreq\n");
      if (usesY2) s << (p.whole_y2 ? "set y2tics 1\n" : "set y2tics autofreq\n");
      s << "plot ";
      for (std::size_t k = 0; k < d.curves.size(); ++k) {
        const Curve& c = p.curves[d.curves[k]];
        s << (k ? ", " : "") << "'" << quoted(data) << "' using 1:" << d.dataCol[k] << " with lines "
          << (c.y2 ? "axes x1y2 " : "") << c.style << " title '" << quoted(c.title) << "'";
      }
      s << "\n";
    }
    s << "unset multiplot\nset output\n";
  }
  drawStaged("plots", dir, s.str(), tmps, finals, dataFiles, res);
  return res;
}

PlotResult writeComparePlots(const std::vector<std::string>& csvPaths, const std::vector<std::string>& labels,
                             const std::vector<std::string>& columns, const std::string& dir) {
  static const char* styles[] = {kA, kB, kC, kD};
  std::vector<Table> tables;
  for (const std::string& p : csvPaths) tables.push_back(readTable(p));
  for (std::size_t i = 0; i < tables.size(); ++i) {
    for (const std::string& c : columns)
      if (!tables[i].index.count(c)) throw std::runtime_error("compare: " + csvPaths[i] + " has no column " + c);
    if (!tables[i].index.count("t_s")) throw std::runtime_error("compare: " + csvPaths[i] + " has no column t_s");
  }
  PlotResult res;
  if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error("compare: cannot create " + dir + " (" + std::strerror(errno) + ")");
  std::ostringstream s;
  std::vector<std::string> tmps, finals, dataFiles;
  for (const std::string& c : columns) {
    double lo = INFINITY, hi = -INFINITY, t0 = INFINITY, t1 = -INFINITY;
    const std::string data = dir + "/." + c + ".dat";
    {
      std::ofstream o(data);
      char b[64];
      for (std::size_t i = 0; i < tables.size(); ++i) {
        const Table& t = tables[i];
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
          const double x = t.at(r, "t_s"), y = t.at(r, c);
          if (!std::isfinite(x)) continue;
          t0 = std::min(t0, x), t1 = std::max(t1, x);
          if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
          std::snprintf(b, sizeof b, "%.9g,", x);
          o << b;
          if (std::isfinite(y)) std::snprintf(b, sizeof b, "%.9g\n", y);
          else std::snprintf(b, sizeof b, "NaN\n");
          o << b;
        }
        o << "\n\n";  // gnuplot data block per run: `index i`
      }
    }
    dataFiles.push_back(data);
    if (!std::isfinite(lo)) {
      res.warnings.push_back("compare: " + c + ".png left out (nothing to show: no finite value)");
      continue;
    }
    const std::string tmp = dir + "/." + c + ".tmp.png";
    tmps.push_back(tmp);
    finals.push_back(dir + "/" + c + ".png");
    s << "set terminal pngcairo noenhanced size 1200,600 font 'sans,11'\nset output '" << quoted(tmp) << "'\n"
      << "set title '" << quoted(c + ": " + [&] {
           std::string l;
           for (const std::string& x : labels) l += (l.empty() ? "" : " vs ") + x;
           return l;
         }()) << "'\n"
      << "set ylabel '" << quoted(c) << "'\nset xrange " << paddedRange(t0, t1) << "\nset yrange " << paddedRange(lo, hi)
      << "\nplot ";
    for (std::size_t i = 0; i < tables.size(); ++i)
      s << (i ? ", " : "") << "'" << quoted(data) << "' index " << i << " using 1:2 with lines " << styles[i % 4]
        << (i >= 4 ? " lw 1" : "") << " title '" << quoted(labels[i]) << "'";
    s << "\nset output\n";
  }
  drawStaged("compare", dir,
             "set datafile separator ','\nset datafile missing 'NaN'\nset grid\nset xlabel 'time [s]'\n"
             "set lmargin at screen 0.08\nset rmargin at screen 0.72\n"
             "set key at screen 0.75, graph 1 left top Left reverse samplen 3 box opaque\n" + s.str(),
             tmps, finals, dataFiles, res);
  return res;
}

}  // namespace gs::render
