// grader-sim run SCENARIO.xml [-o DIR]: simulate; write DIR/timeseries.csv and DIR/summary.json.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "sim/runner.h"

namespace gs::cli {

namespace {

struct RunArgs {
  std::string file, out;
  bool quiet = false;
};

int run(const RunArgs& a) {
  const Scenario sc = loadScenario(a.file, modelsDir());
  RunOptions opt;
  opt.out_dir = a.out.empty() ? "out/" + sc.name : a.out;
  opt.progress = !a.quiet;
  const nlohmann::json s = runScenario(sc, modelsDir(), opt);
  if (!a.quiet) {
    std::printf("%s: %.1f s simulated in %.2f s wall (%.1fx real time), %ld steps\n",
                sc.name.c_str(), s["duration_s"].get<double>(), s["wall_time_s"].get<double>(),
                s["real_time_factor"].get<double>(), s["steps"].get<long>());
    std::printf("  distance %.1f m, max speed %.2f km/h, final speed %.2f km/h, engine %.0f rpm\n",
                s["distance_m"].get<double>(), s["max_speed_kmh"].get<double>(),
                s["final_speed_kmh"].get<double>(), s["final_engine_speed_rpm"].get<double>());
    if (s.contains("front_drive_note"))
      std::printf("  note: %s\n", s["front_drive_note"].get<std::string>().c_str());
    std::printf("  wrote %s/timeseries.csv and %s/summary.json\n", opt.out_dir.c_str(),
                opt.out_dir.c_str());
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "simulate a scenario; writes DIR/timeseries.csv and DIR/summary.json");
  sub->add_option("scenario", a->file, "scenario XML file")->required();
  sub->add_option("-o,--out", a->out, "output directory (default out/<scenario name>)");
  sub->add_flag("-q,--quiet", a->quiet, "no progress bar or summary");
  return {sub, [a] { return run(*a); }};
}

}  // namespace gs::cli
