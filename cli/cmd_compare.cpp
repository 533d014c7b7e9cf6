// grader-sim compare RUN_A RUN_B [RUN ...] [--columns A,B,...] [--plots DIR]: two or more run
// directories (what `run -o` writes) side by side. Prints every number of their summary.json
// with each run's value and its difference from the first run; --plots overlays the chosen
// timeseries.csv columns of all runs on shared axes, one PNG per column (DIR/<column>.png).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "core/input_error.h"
#include "core/suggest.h"
#include "render/plots.h"

namespace gs::cli {

namespace {

struct CompareArgs {
  std::vector<std::string> runs;
  std::string columns = "vehicle_speed_kmh,engine_speed_rpm,front_torque_actual_Nm,pressure_high_bar";
  std::string plots;
};

std::string baseName(std::string d) {
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  const auto p = d.find_last_of('/');
  return p == std::string::npos ? d : d.substr(p + 1);
}

nlohmann::json readSummary(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  requireRegularFile(path);
  std::ifstream f(path);
  try {
    return nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("malformed summary.json (") + e.what() + ")");
  }
}

std::vector<std::string> csvHeader(const std::string& path) {
  requireRegularFile(path);
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> h;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) h.push_back(c);
  return h;
}

std::string cell(const nlohmann::json& v) {
  if (v.is_number()) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v.get<double>() + 0.0);
    return b;
  }
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.is_null() ? "-" : v.dump();
}

int compare(const CompareArgs& a) {
  if (a.runs.size() < 2) throw InputError("compare", 0, "needs two or more run directories (got " + std::to_string(a.runs.size()) + ")");
  std::vector<nlohmann::json> sums;
  std::vector<std::string> labels;
  for (const std::string& r : a.runs) {
    sums.push_back(readSummary(r));
    labels.push_back(baseName(r));
  }
  // A run that is not complete (in progress, killed, stopped, failed, an output lost) is still
  // compared, but says so: its figures cover only what it ran.
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const nlohmann::json& j = sums[i];
    if (j.value("complete", false) == true) continue;
    std::string why = j.contains("terminated") && j["terminated"].is_string() ? "stopped by " + j["terminated"].get<std::string>()
                      : j.contains("output_failure")                        ? std::string("an output could not be written")
                      : j.contains("failure")                               ? std::string("the simulation failed")
                      : j.value("in_progress", false) == true               ? std::string("in progress, or killed")
                                                                            : std::string("not marked complete");
    std::fprintf(stderr, "warning: %s is not a complete run (%s): its figures cover only what it ran\n", a.runs[i].c_str(), why.c_str());
  }
  // Same directory names (out/a/sim1, out/b/sim1): the full paths tell them apart.
  if (std::set<std::string>(labels.begin(), labels.end()).size() != labels.size()) labels = a.runs;
  // Keys in the first run's order (nlohmann sorts them), then any only the others have.
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const auto& s : sums)
    for (const auto& [k, v] : s.items())
      if (!v.is_object() && !v.is_array() && k != "file" && seen.insert(k).second) keys.push_back(k);
  std::size_t kw = 3;
  for (const auto& k : keys) kw = std::max(kw, k.size());
  std::printf("%-*s", int(kw), "key");
  for (const auto& l : labels) std::printf("  %14s", l.size() > 14 ? l.substr(l.size() - 14).c_str() : l.c_str());
  for (std::size_t i = 1; i < labels.size(); ++i) std::printf("  %14s", ("diff " + std::to_string(i + 1) + "-1").c_str());
  std::printf("\n");
  for (const auto& k : keys) {
    std::printf("%-*s", int(kw), k.c_str());
    for (const auto& s : sums) std::printf("  %14s", s.contains(k) ? cell(s[k]).c_str() : "-");
    for (std::size_t i = 1; i < sums.size(); ++i) {
      const bool both = sums[0].contains(k) && sums[i].contains(k) && sums[0][k].is_number() && sums[i][k].is_number();
      std::printf("  %14s", both ? cell(sums[i][k].get<double>() - sums[0][k].get<double>()).c_str()
                                 : (sums[0].value(k, nlohmann::json()) == sums[i].value(k, nlohmann::json()) ? "=" : "differs"));
    }
    std::printf("\n");
  }
  if (a.plots.empty()) return 0;
  if (!render::haveGnuplot())
    throw InputError("--plots", 0, "gnuplot not found on PATH (install it with scripts/setup.sh)");
  std::vector<std::string> cols, csvs;
  std::stringstream ss(a.columns);
  for (std::string c; std::getline(ss, c, ',');)
    if (!c.empty()) cols.push_back(c);
  if (cols.empty()) throw InputError("--columns", 0, "no column given (expected NAME[,NAME...])");
  for (const std::string& r : a.runs) {
    csvs.push_back(r + "/timeseries.csv");
    const auto h = csvHeader(csvs.back());
    for (const std::string& c : cols)
      if (std::find(h.begin(), h.end(), c) == h.end())
        throw InputError(csvs.back(), 1, "no such column (got \"" + c + "\", expected a name of the header; " +
                                             "`grader-sim columns` lists them" + didYouMean(c, h) + ")");
  }
  const render::PlotResult res = render::writeComparePlots(csvs, labels, cols, a.plots);
  std::fflush(stdout);
  for (const std::string& w : res.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("wrote %zu plots in %s/\n", res.files.size(), a.plots.c_str());
  return 0;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand("compare", "compare two or more run directories: summary differences, overlaid plots");
  sub->add_option("runs", a->runs, "run output directories (each with summary.json and timeseries.csv)")->required();
  sub->add_option("--columns", a->columns, "timeseries columns to overlay, comma-separated (default " + a->columns + ")");
  sub->add_option("--plots", a->plots, "write one PNG per column into this directory (gnuplot)");
  return {sub, [a] { return compare(*a); }};
}

}  // namespace gs::cli
