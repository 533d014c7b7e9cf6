// Scenario parsing and schedule semantics (docs/design.md section 4).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "../common/temp_files.h"
#include "core/input_error.h"
#include "scenario/scenario.h"

namespace {

using gs::test::writeTemp;

gs::Scenario load(const std::string& body) {
  return gs::loadScenario(writeTemp("scenario_test.xml", body), GRADER_SIM_MODELS_DIR);
}

}  // namespace

TEST(Schedule, HeldAndLinearChannels) {
  const gs::Scenario sc = load(R"(<scenario name="s" duration="25">
    <schedule>
      <at t="0" gear="3" throttle="30"/>
      <at t="5" awd="1"/>
      <at t="10" throttle="40" gear="4"/>
    </schedule></scenario>)");
  // A row that leaves throttle out keeps its value at that time: 30 % held until 5 s.
  EXPECT_DOUBLE_EQ(sc.schedule.at(2.5).throttle_pct, 30.0);
  EXPECT_DOUBLE_EQ(sc.schedule.at(7.5).throttle_pct, 35.0);  // linear 30 -> 40 over 5..10 s
  EXPECT_DOUBLE_EQ(sc.schedule.at(20).throttle_pct, 40.0);
  EXPECT_EQ(sc.schedule.at(9.99).gear, 3);  // gear is held, not interpolated
  EXPECT_EQ(sc.schedule.at(10).gear, 4);
  EXPECT_FALSE(sc.schedule.at(4.9).awd);
  EXPECT_TRUE(sc.schedule.at(5).awd);
}

TEST(Schedule, DefaultsBeforeFirstRowAndSteps) {
  const gs::Scenario sc = load(R"(<scenario name="s" duration="10">
    <schedule><at t="2" throttle="0"/><at t="2" throttle="50" brake="10"/></schedule></scenario>)");
  EXPECT_EQ(sc.schedule.at(1).gear, 0);
  EXPECT_DOUBLE_EQ(sc.schedule.at(1).throttle_pct, 0.0);
  EXPECT_DOUBLE_EQ(sc.schedule.at(2).throttle_pct, 50.0);  // equal times make a step
  EXPECT_EQ(sc.schedule.at(1).mode, gs::Mode::Work);
}

TEST(Scenario, TerrainSurfacesAndOverrides) {
  const gs::Scenario sc = load(R"(<scenario name="s" duration="1">
    <terrain type="ramp" grade_percent="12" flat_m="5" surface="wet_clay_loam" surface_right="ice"/>
    <hydraulics config="dual_pump_pto"/>
    <param name="vehicle.mass_kg" value="18000"/></scenario>)");
  EXPECT_EQ(sc.terrain.type, gs::TerrainType::Ramp);
  EXPECT_DOUBLE_EQ(sc.terrain.grade_percent, 12);
  EXPECT_TRUE(sc.terrain.split);
  EXPECT_DOUBLE_EQ(sc.terrain.left.mu, 0.45);   // docs/design.md 6: wet clay loam
  EXPECT_DOUBLE_EQ(sc.terrain.right.mu, 0.12);  // ice
  EXPECT_EQ(sc.hydraulics, gs::HydraulicsConfig::DualPumpPto);
  EXPECT_DOUBLE_EQ(sc.params.get("vehicle.mass_kg"), 18000);
}

TEST(Scenario, OverrideBeforeSurfaceResolution) {
  const gs::Scenario sc = load(R"(<scenario name="s" duration="1">
    <terrain surface="concrete"/><param name="surface.concrete.mu" value="0.8"/></scenario>)");
  EXPECT_DOUBLE_EQ(sc.terrain.left.mu, 0.8);
}

// Each bad-input class is an InputError whose message starts with FILE:LINE.
struct BadCase {
  const char* what;
  const char* xml;
  int line;
};

class ScenarioBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioBadInput, OneLineWithFileAndLine) {
  const BadCase& c = GetParam();
  const std::string path = writeTemp("bad.xml", c.xml);
  try {
    gs::loadScenario(path, GRADER_SIM_MODELS_DIR);
    FAIL() << c.what << " was accepted";
  } catch (const gs::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ":" + std::to_string(c.line) + ":", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Classes, ScenarioBadInput,
    ::testing::Values(
        BadCase{"malformed", "<scenario name=\"s\" duration=\"1\">\n<terrain>\n</scenario>", 2},
        BadCase{"unknown element", "<scenario name=\"s\" duration=\"1\">\n<wind/>\n</scenario>", 2},
        BadCase{"unknown attribute", "<scenario name=\"s\" duration=\"1\" speed=\"3\"/>", 1},
        BadCase{"gear 9", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" gear=\"9\"/></schedule></scenario>", 2},
        BadCase{"throttle 150", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" throttle=\"150\"/></schedule></scenario>", 2},
        BadCase{"negative duration", "<scenario name=\"s\" duration=\"-5\"/>", 1},
        BadCase{"NaN", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" throttle=\"nan\"/></schedule></scenario>", 2},
        BadCase{"Inf", "<scenario name=\"s\" duration=\"inf\"/>", 1},
        BadCase{"wrong type", "<scenario name=\"s\" duration=\"ten\"/>", 1},
        BadCase{"unknown surface", "<scenario name=\"s\" duration=\"1\">\n<terrain surface=\"lava\"/></scenario>", 2},
        BadCase{"unknown param", "<scenario name=\"s\" duration=\"1\">\n<param name=\"x.y\" value=\"1\"/></scenario>", 2},
        BadCase{"param out of range", "<scenario name=\"s\" duration=\"1\">\n<param name=\"vehicle.mass_kg\" value=\"-1\"/></scenario>", 2},
        BadCase{"duplicate", "<scenario name=\"s\" duration=\"1\"><terrain/>\n<terrain/></scenario>", 2},
        BadCase{"missing required", "<scenario name=\"s\"/>", 1},
        BadCase{"time going back", "<scenario name=\"s\" duration=\"9\"><schedule><at t=\"5\"/>\n<at t=\"2\"/></schedule></scenario>", 2},
        BadCase{"missing params file", "<scenario name=\"s\" duration=\"1\">\n<params file=\"nope.xml\"/></scenario>", 2},
        BadCase{"load speed 50", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" load_speed_kmh=\"50\"/></schedule></scenario>", 2},
        BadCase{"hill start 2", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" hill_start=\"2\"/></schedule></scenario>", 2},
        // A fixed draft and a load car at once (the second row keeps the first's blade force).
        BadCase{"draft and load car", "<scenario name=\"s\" duration=\"9\"><schedule><at t=\"0\" blade_force_N=\"1000\"/>\n<at t=\"2\" load_speed_kmh=\"2\"/></schedule></scenario>", 2},
        BadCase{"empty", "", 1}),
    [](const auto& info) {
      std::string n = info.param.what;
      for (char& c : n)
        if (!isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });
