// Hydrostatic sizing (thesis 2.2, src/sizing/README.md): each formula against a hand calculation
// with the standard constants, the thesis' 2.6.3 pressure case, the thesis design spec, and the
// SPEC parser's errors.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <fstream>
#include <set>

#include "../common/temp_files.h"
#include "core/input_error.h"
#include "sizing/report.h"
#include "sizing/sizing.h"

namespace {

using namespace gs::sizing;

constexpr double kRel = 1e-9;          // formulas against their own hand expansion
constexpr double kHandRel = 1e-3;      // against the rounded shop constants (0.377, 20 pi ...)

const std::string kModels = GRADER_SIM_MODELS_DIR;
const std::string kSpecs = std::string(GRADER_SIM_MODELS_DIR) + "/../scenarios/sizing/";

using gs::test::writeTemp;

struct Sized {
  Spec spec;
  Result result;
};

Sized sizeFile(const std::string& path) {
  Spec s = loadSpec(path, kModels);
  Result r = size(s, loadCatalogue(s.pumps_file, "pumps"), loadCatalogue(s.motors_file, "motors"));
  return {s, r};
}

// A valid spec with one attribute string replaced (for the error tests).
const char* kGood = R"(<sizing name="t">
  <vehicle mass_kg="16000" front_axle_share="0.30" wheel_radius_m="0.66"/>
  <requirements max_speed_kmh="27" grade_percent="20" rolling_resistance="0.03" mu="0.55"/>
  <drive power_regulation_kW="25" pump_speed_rpm="2200" max_dp_bar="400" hub_ratio="30" motors="2"/>
</sizing>)";

std::string errorOf(const std::string& text) {
  const std::string path = writeTemp("spec.xml", text);
  try {
    sizeFile(path);
  } catch (const gs::InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

// ---- formulas against hand calculations with the standard constants

TEST(SizingFormula, FlowEq28) {
  // Q = V n eta / 1000 l/min: 56 cc at 2200 rpm, eta_vol 0.96 -> 118.272 l/min.
  EXPECT_NEAR(flowLpm(56, 2200, 0.96), 56 * 2200 * 0.96 / 1000.0, kRel);
  EXPECT_NEAR(flowLpm(56, 2200, 0.96), 118.272, 1e-9);
}

TEST(SizingFormula, TorqueEq227) {
  // T = V dp / (20 pi) Nm: 75 cc at 400 bar -> 477.46 Nm.
  EXPECT_NEAR(motorTorqueNm(75, 400), 75 * 400 / (20 * M_PI), kRel);
  EXPECT_NEAR(motorTorqueNm(75, 400), 477.4648, 1e-4);
  EXPECT_NEAR(dpForTorqueBar(motorTorqueNm(55, 123.4), 55), 123.4, 1e-9);
}

TEST(SizingFormula, PowerEq27) {
  // P = dp Q / 600 kW: 400 bar x 118.272 l/min -> 78.848 kW.
  EXPECT_NEAR(hydraulicPowerKw(400, 118.272), 400 * 118.272 / 600.0, kRel);
  EXPECT_NEAR(hydraulicPowerKw(400, 118.272), 78.848, 1e-9);
}

TEST(SizingFormula, SpeedEq25AgainstShopRule) {
  // v = 0.377 r n / i km/h (0.377 = 2 pi 60 / 1000, rounded): 3255 rpm, r 0.66, i 30 -> 27.0 km/h.
  const double hand = 0.377 * 0.66 * 3255 / 30;
  EXPECT_NEAR(vehicleSpeedKmh(3255, 30, 0.66), hand, kHandRel * hand);
  EXPECT_NEAR(motorSpeedRpm(vehicleSpeedKmh(3255, 30, 0.66), 30, 0.66), 3255, 1e-9);
  // eq 2.5 with the thesis' 2.65 is 0.098 % low; the exact constant is 60 / (2 pi 3.6).
  EXPECT_NEAR(kMotorSpeedConst, 2.65258238, 1e-8);
  EXPECT_NEAR(motorSpeedRpm(27, 30, 0.66), 2.65258238 * 27 * 30 / 0.66, 1e-4);
  EXPECT_NEAR(2.65 / kMotorSpeedConst - 1, -0.000973, 1e-5);
}

TEST(SizingFormula, ConversionRangeEq21) {
  // R = v F / (3600 eta_t eta_g P): 27 km/h x 25 kN over 0.78 x 0.97 x 25 kW.
  EXPECT_NEAR(conversionRange(27, 25000, 0.78, 0.97, 25), 27.0 * 25000 / (3600 * 0.78 * 0.97 * 25), kRel);
  EXPECT_NEAR(conversionRange(27, 25000, 0.78, 0.97, 25), 9.9128, 1e-4);
}

TEST(SizingFormula, DisplacementsEq23Eq24ExactConstant) {
  // 1000/6 = 166.67 where the thesis writes 170 (2.0 % larger).
  EXPECT_NEAR(kDisplacementConst * 6, 1000, 1e-12);
  EXPECT_NEAR(170 / kDisplacementConst - 1, 0.02, 1e-12);
  const double Vp = pumpDisplacementCc(27, 25000, 400, 2200, 0.78, 0.97, 3.0);
  EXPECT_NEAR(Vp, 1000.0 / 6 * 27 * 25000 / (400 * 2200 * 0.78 * 0.97 * 3.0), kRel);
  // The motor displacement of eq 2.4 gives back the traction through eq 2.27 and the hub:
  // F = V dp eta_hm / (20 pi) * i eta_g / r.
  const double i = 30, r = 0.66, n = motorSpeedRpm(27, i, r);
  const double Vm = motorDisplacementCc(27, 25000, 400, n, 0.92, 0.97);
  EXPECT_NEAR(motorTorqueNm(Vm, 400) * 0.92 * i * 0.97 / r, 25000, 1e-6);
}

TEST(SizingFormula, Thesis263PressureCase) {
  // Thesis 2.6.3: 150 Nm in total on two 75 cc motors at full displacement -> 62.83 bar (eq 2.27).
  const double dp = dpForTorqueBar(150.0 / 2, 75);
  EXPECT_NEAR(dp, 62.83, 0.005);
  EXPECT_NEAR(2 * motorTorqueNm(75, 62.83), 150.0, 0.01);
}

// ---- the thesis design spec (scenarios/sizing/hmk600.xml)

TEST(SizingSpec, ThesisDesignNumbers) {
  const Sized d = sizeFile(kSpecs + "hmk600.xml");
  const Result& r = d.result;
  // eq 2.6 on a 20 % grade: rolling 0.03 x m g cos + m g sin + m a.
  const double g = 9.81, m = 16000, a = std::atan(0.2);
  EXPECT_NEAR(r.F_required_N, 0.03 * m * g * std::cos(a) + m * g * std::sin(a) + m * 0.3, 1e-6);
  // mu x front axle load binds: 0.55 x 0.30 x m g cos(a) = 25 395 N.
  EXPECT_TRUE(r.adhesion_binding);
  EXPECT_NEAR(r.F_design_N, 0.55 * 0.30 * m * g * std::cos(a), 1e-6);
  EXPECT_NEAR(r.F_design_N, 25395.5, 0.5);
  // eq 2.5: 3255 rpm at 27 km/h (thesis constant 2.65: 3252 rpm).
  EXPECT_NEAR(r.n_motor_max_rpm, 3255.4, 0.1);
  EXPECT_NEAR(r.n_motor_max_rpm_thesis, 3252.3, 0.1);
  // eq 2.1 / Table 2.1: R = 10.07 > 3, variable pump and motor, sqrt(R) = 3.17 each.
  EXPECT_NEAR(r.R, 10.069, 1e-3);
  EXPECT_TRUE(r.variable_motor);
  EXPECT_NEAR(r.R_pump, std::sqrt(r.R), 1e-12);
  // eq 2.3: 54.1 cc -> A4VG 56 (the thesis' pump); eq 2.4: 49.2 cc each -> A6VM 55.
  EXPECT_NEAR(r.V_pump_req_cc, 54.09, 0.01);
  EXPECT_NEAR(r.V_pump_req_cc_thesis, r.V_pump_req_cc * 1.02, 1e-9);
  EXPECT_NEAR(r.V_motor_req_cc, 49.17, 0.01);
  EXPECT_EQ(r.pump.size_cc, 56);
  EXPECT_EQ(r.motor.size_cc, 55);
  // Full pump flow 118.27 l/min reaches 27 km/h at Vg min 17.4 cc (docs/design.md 6 chose 18 cc).
  EXPECT_NEAR(r.Q_pump_max_lpm, 118.272, 1e-9);
  EXPECT_NEAR(r.V_motor_min_cc, 118.272 * 0.96 * 1000 / 2 / 3255.4, 0.01);
  EXPECT_NEAR(r.V_motor_min_cc, 17.44, 0.01);
  EXPECT_NEAR(r.v_max_kmh, 27, 1e-9);
  // Traction of the chosen motors at 400 bar: 2 x 55 x 400 / (20 pi) x 0.92 x 30 x 0.97 / 0.66.
  EXPECT_NEAR(r.F_max_N, 2 * 55 * 400 / (20 * M_PI) * 0.92 * 30 * 0.97 / 0.66, 1e-6);
  EXPECT_GT(r.F_max_N, r.F_design_N);
  EXPECT_NEAR(r.pump_corner_power_kW, 400 * 118.272 / 600, 1e-9);
  EXPECT_GT(r.pump_speed_margin, 0);
  EXPECT_GT(r.motor_speed_margin, 0);
}

TEST(SizingSpec, CharacteristicFig23) {
  const Sized d = sizeFile(kSpecs + "hmk600.xml");
  const Result& r = d.result;
  ASSERT_GE(r.characteristic.size(), 10u);
  EXPECT_NEAR(r.characteristic.front().traction_N, r.F_max_N, 1e-9);
  EXPECT_STREQ(r.characteristic.front().limit, "pressure");
  // Above the corner point the power regulation holds F v / 3600 = eta_t eta_g P.
  bool sawCorner = false;
  for (const TractionPoint& p : r.characteristic) {
    if (std::fabs(p.speed_kmh - r.v_corner_kmh) < 1e-9) sawCorner = true;
    if (p.speed_kmh > r.v_corner_kmh * 1.001) {
      EXPECT_STREQ(p.limit, "power");
      EXPECT_NEAR(p.power_kW, r.output_power_kW, 1e-9);
    } else {
      EXPECT_NEAR(p.traction_N, r.F_max_N, 1e-6);
    }
    EXPECT_LE(p.traction_N, r.F_max_N + 1e-9);
  }
  EXPECT_TRUE(sawCorner);
  EXPECT_NEAR(r.characteristic.back().speed_kmh, r.v_max_kmh, 1e-9);
  EXPECT_EQ(tractionAt(d.spec, r, r.v_max_kmh * 1.01).traction_N, 0.0);
}

TEST(SizingSpec, AllExampleSpecsSize) {
  for (const char* f : {"hmk600.xml", "heavy_pto.xml", "creep_pump_only.xml"}) {
    SCOPED_TRACE(f);
    const Sized d = sizeFile(kSpecs + f);
    EXPECT_GT(d.result.F_max_N, 0);
    EXPECT_FALSE(textReport(d.spec, d.result).empty());
  }
  const Sized creep = sizeFile(kSpecs + "creep_pump_only.xml");
  EXPECT_LE(creep.result.R, 3);
  EXPECT_FALSE(creep.result.variable_motor);
  EXPECT_EQ(creep.result.V_motor_min_cc, creep.result.motor.size_cc);
  const Sized pto = sizeFile(kSpecs + "heavy_pto.xml");
  EXPECT_NEAR(pto.result.engine_speed_rpm, 2100, 1e-9);
  EXPECT_FALSE(pto.result.adhesion_binding);
  EXPECT_NEAR(pto.result.F_design_N, 30000, 1e-9);
}

TEST(SizingSpec, DesignParamsFileUsesTheContractNames) {
  const Sized d = sizeFile(kSpecs + "hmk600.xml");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(paramsXml(d.spec, d.result).c_str()), tinyxml2::XML_SUCCESS);
  std::set<std::string> names;
  for (auto* e = doc.RootElement()->FirstChildElement("param"); e; e = e->NextSiblingElement("param")) {
    names.insert(e->Attribute("name"));
    ASSERT_NE(e->Attribute("value"), nullptr);
    ASSERT_NE(e->Attribute("source"), nullptr);
  }
  const std::set<std::string> expected = {
      "pump.max_displacement_cc", "pump.max_speed_rpm", "pump.pto_ratio", "pump.volumetric_efficiency",
      "pump.hydromechanical_efficiency", "motor.max_displacement_cc", "motor.min_displacement_cc",
      "motor.max_speed_rpm", "motor.volumetric_efficiency", "motor.hydromechanical_efficiency",
      "hub.ratio", "hub.efficiency", "relief.pressure_bar", "vehicle.mass_kg",
      "vehicle.front_axle_share", "tyre.rolling_radius_m"};
  EXPECT_EQ(names, expected);
}

// ---- bad specs: one line FILE:LINE: what (got X, expected Y)

TEST(SizingSpecErrors, MissingUnknownNanRange) {
  EXPECT_EQ(errorOf(kGood), "");
  std::string e = errorOf(replaced(kGood, R"( mass_kg="16000")", ""));
  EXPECT_NE(e.find(":2: missing attribute mass_kg of <vehicle>"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(hub_ratio="30")", R"(hub_ratio="30" hub_ratoi="3")"));
  EXPECT_NE(e.find(":4: unknown attribute of <drive> (got \"hub_ratoi\""), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(max_dp_bar="400")", R"(max_dp_bar="nan")"));
  EXPECT_NE(e.find(":4: max_dp_bar must be finite (got nan)"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(front_axle_share="0.30")", R"(front_axle_share="1.5")"));
  EXPECT_NE(e.find(":2: front_axle_share out of range (got 1.5, expected 0.05 .. 0.95)"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(motors="2")", R"(motors="2.5")"));
  EXPECT_NE(e.find(":4: motors must be a whole number (got 2.5"), std::string::npos) << e;
  e = errorOf(replaced(kGood, "<drive", "<driv"));
  EXPECT_NE(e.find(":4: unknown element (got <driv>"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"( mu="0.55")", ""));
  EXPECT_NE(e.find(":3: missing attribute mu of <requirements>"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(mu="0.55")", R"(surface="moon_dust")"));
  EXPECT_NE(e.find("unknown surface (got \"moon_dust\""), std::string::npos) << e;
  e = errorOf(replaced(kGood, "</sizing>", "<drive power_regulation_kW=\"1\"/></sizing>"));
  EXPECT_NE(e.find(":5: <drive> given twice"), std::string::npos) << e;
  e = errorOf("<sizing name=\"t\"><vehicle mass_kg=\"1\"/>");
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(SizingSpecErrors, ImpossibleCombinations) {
  // 40 km/h through hub ratio 100 on a 0.66 m wheel: 16 076 rpm, above every motor's limit.
  std::string e = errorOf(replaced(replaced(kGood, R"(hub_ratio="30")", R"(hub_ratio="100")"),
                                   R"(max_speed_kmh="27")", R"(max_speed_kmh="40")"));
  EXPECT_NE(e.find("motor speed above the limit of every motor large enough (got 16076 rpm, expected <="),
            std::string::npos) << e;
  // Pump speed above every adequate pump's limit.
  e = errorOf(replaced(kGood, R"(pump_speed_rpm="2200")", R"(pump_speed_rpm="5000")"));
  EXPECT_NE(e.find("pump speed above the limit of every pump large enough (got 5000 rpm"), std::string::npos) << e;
  // Pressure above the catalogue's peak pressure.
  e = errorOf(replaced(kGood, R"(max_dp_bar="400")", R"(max_dp_bar="500")"));
  EXPECT_NE(e.find(":4: max_dp_bar above the motors' peak pressure (got 500, expected <= 450"), std::string::npos) << e;
  // Nothing to size: no resistance and no traction given.
  e = errorOf(replaced(replaced(kGood, R"(grade_percent="20")", R"(grade_percent="0")"),
                       R"(rolling_resistance="0.03")", R"(rolling_resistance="0")"));
  EXPECT_NE(e.find(":3: required traction is zero"), std::string::npos) << e;
  // Too large for the catalogue.
  e = errorOf(replaced(replaced(kGood, R"(mass_kg="16000")", R"(mass_kg="150000")"), R"(hub_ratio="30")",
                       R"(hub_ratio="5")"));
  EXPECT_NE(e.find("no motor in the catalogue is large enough"), std::string::npos) << e;
  // traction_share makes no sense with a given traction.
  e = errorOf(replaced(replaced(kGood, R"(motors="2")", R"(motors="2" traction_share="0.5")"),
                       R"(mu="0.55")", R"(mu="0.55" traction_N="20000")"));
  EXPECT_NE(e.find(":4: traction_share applies to the eq 2.6 traction only"), std::string::npos) << e;
}
