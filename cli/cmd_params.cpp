// grader-sim params [SCENARIO.xml]: every resolved parameter as JSON, each name ending in its unit
// (SI, or the unit the field uses for that quantity: rpm, cc, bar, L/min);
// grader-sim scene SCENARIO.xml: the MJCF scene the scenario builds.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/files.h"
#include "scenario/scenario.h"
#include "sim/scene_builder.h"

namespace gs::cli {

namespace {

nlohmann::json paramsJson(const ParamSet& p, bool sources) {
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

}  // namespace

Command addParamsCommand(CLI::App& app) {
  struct Args {
    std::string file;
    bool sources = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("params", "print every resolved parameter (after overrides) as JSON; each name ends in its unit (SI, or rpm, cc, bar, L/min as the field writes them)");
  sub->add_option("scenario", a->file, "scenario XML file (defaults only when omitted)");
  sub->add_flag("--sources", a->sources, "also print each parameter's source and where it was set");
  return {sub, [a] {
            const ParamSet p = a->file.empty() ? loadDefaultParams(modelsDir())
                                               : loadScenario(a->file, modelsDir()).params;
            std::cout << paramsJson(p, a->sources).dump(2) << "\n";
            return 0;
          }};
}

Command addSceneCommand(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("scene", "print the MJCF scene a scenario builds (open it in mujoco-simulate)");
  sub->add_option("scenario", *file, "scenario XML file")->required();
  sub->add_option("-o,--out", *out, "write DIR/scene.xml (and DIR/road.bin, a ramp's or profile's heights) instead of printing");
  return {sub, [file, out] {
            const Scenario sc = loadScenario(*file, modelsDir());
            if (out->empty()) {
              const std::string xml = buildSceneXml(sc, modelsDir());
              if (!roadHeightsBin(sc).empty())
                std::cerr << "warning: the printed scene's road is level (its heights need a file: grader-sim scene "
                          << *file << " -o DIR)\n";
              std::cout << xml;
              return 0;
            }
            const std::string road = roadHeightsBin(sc);
            const std::string xml = buildSceneXml(sc, modelsDir(), road.empty() ? "" : "road.bin");
            makeDirs(*out);
            if (!road.empty()) writeFileAtomic(*out + "/road.bin", road);
            writeFileAtomic(*out + "/scene.xml", xml);
            std::cout << "wrote " << *out << "/scene.xml" << (road.empty() ? "" : " and road.bin") << "\n";
            return 0;
          }};
}

}  // namespace gs::cli
