// grader-sim: command-line entry point (DESIGN.md section 4).
// Exit codes: 0 success, 2 bad input, 3 simulation failed.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "core/input_error.h"
#include "scenario/scenario.h"
#include "sim/runner.h"
#include "sim/scene_builder.h"

namespace {

std::string modelsDir() {
  const char* env = std::getenv("GRADER_SIM_MODELS");
  return env && *env ? env : GRADER_SIM_MODELS_DIR;
}

nlohmann::json paramsJson(const gs::ParamSet& p, bool sources) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, par] : p.all()) {
    nlohmann::json v = par.value.size() == 1 ? nlohmann::json(par.value[0]) : nlohmann::json(par.value);
    if (sources)
      j[name] = {{"value", v}, {"source", par.source}, {"set_in", par.file + ":" + std::to_string(par.line)}};
    else
      j[name] = v;
  }
  return j;
}

int cmdRun(const std::string& file, std::string out, bool quiet) {
  const gs::Scenario sc = gs::loadScenario(file, modelsDir());
  if (out.empty()) out = "out/" + sc.name;
  gs::RunOptions opt;
  opt.out_dir = out;
  opt.progress = !quiet;
  const nlohmann::json s = gs::runScenario(sc, modelsDir(), opt);
  if (!quiet) {
    std::printf("%s: %.1f s simulated in %.2f s wall (%.1fx real time), %ld steps\n",
                sc.name.c_str(), s["duration_s"].get<double>(), s["wall_time_s"].get<double>(),
                s["real_time_factor"].get<double>(), s["steps"].get<long>());
    std::printf("  distance %.1f m, max speed %.2f km/h, final speed %.2f km/h, engine %.0f rpm\n",
                s["distance_m"].get<double>(), s["max_speed_kmh"].get<double>(),
                s["final_speed_kmh"].get<double>(), s["final_engine_speed_rpm"].get<double>());
    if (s.contains("front_drive_note"))
      std::printf("  note: %s\n", s["front_drive_note"].get<std::string>().c_str());
    std::printf("  wrote %s/timeseries.csv and %s/summary.json\n", out.c_str(), out.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grader-sim: hydrostatic AWD motor grader simulator (MuJoCo)"};
  app.require_subcommand(1);

  std::string runFile, runOut;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run", "simulate a scenario; writes DIR/timeseries.csv and DIR/summary.json");
  run->add_option("scenario", runFile, "scenario XML file")->required();
  run->add_option("-o,--out", runOut, "output directory (default out/<scenario name>)");
  run->add_flag("-q,--quiet", quiet, "no progress bar or summary");

  std::string paramsFile;
  bool sources = false;
  CLI::App* params = app.add_subcommand("params", "print every resolved parameter (after overrides) as JSON, SI units");
  params->add_option("scenario", paramsFile, "scenario XML file (defaults only when omitted)");
  params->add_flag("--sources", sources, "also print each parameter's source and where it was set");

  std::string sceneFile;
  CLI::App* scene = app.add_subcommand("scene", "print the MJCF scene a scenario builds (open it in mujoco-simulate)");
  scene->add_option("scenario", sceneFile, "scenario XML file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (*run) return cmdRun(runFile, runOut, quiet);
    if (*params) {
      const gs::ParamSet p = paramsFile.empty() ? gs::loadDefaultParams(modelsDir())
                                                : gs::loadScenario(paramsFile, modelsDir()).params;
      std::cout << paramsJson(p, sources).dump(2) << "\n";
      return 0;
    }
    if (*scene) {
      std::cout << gs::buildSceneXml(gs::loadScenario(sceneFile, modelsDir()), modelsDir());
      return 0;
    }
  } catch (const gs::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const gs::SimulationError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
