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

using gs::test::readAll;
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
  // eq. 2.5 with the thesis' 2.65 is 0.098 % low; the exact constant is 60 / (2 pi 3.6).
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
  // The motor displacement of eq. 2.4 gives back the traction through eq. 2.27 and the hub:
  // F = V dp eta_hm / (20 pi) * i eta_g / r.
  const double i = 30, r = 0.66, n = motorSpeedRpm(27, i, r);
  const double Vm = motorDisplacementCc(27, 25000, 400, n, 0.92, 0.97);
  EXPECT_NEAR(motorTorqueNm(Vm, 400) * 0.92 * i * 0.97 / r, 25000, 1e-6);
}

TEST(SizingFormula, Thesis263PressureCase) {
  // Thesis 2.6.3: 150 Nm in total on two 75 cc motors at full displacement -> 62.83 bar (eq. 2.27).
  const double dp = dpForTorqueBar(150.0 / 2, 75);
  EXPECT_NEAR(dp, 62.83, 0.005);
  EXPECT_NEAR(2 * motorTorqueNm(75, 62.83), 150.0, 0.01);
}

// ---- the thesis design spec (scenarios/sizing/hmk600.xml)

TEST(SizingSpec, ThesisDesignNumbers) {
  const Sized d = sizeFile(kSpecs + "hmk600.xml");
  const Result& r = d.result;
  // eq. 2.6 on a 20 % grade: rolling 0.03 x m g cos + m g sin + m a.
  const double g = 9.81, m = 16000, a = std::atan(0.2);
  EXPECT_NEAR(r.F_required_N, 0.03 * m * g * std::cos(a) + m * g * std::sin(a) + m * 0.3, 1e-6);
  // mu x front axle load binds: 0.55 x 0.30 x m g cos(a) = 25 395 N.
  EXPECT_TRUE(r.adhesion_binding);
  EXPECT_NEAR(r.F_design_N, 0.55 * 0.30 * m * g * std::cos(a), 1e-6);
  EXPECT_NEAR(r.F_design_N, 25395.5, 0.5);
  // eq. 2.5: 3255 rpm at 27 km/h (thesis constant 2.65: 3252 rpm).
  EXPECT_NEAR(r.n_motor_max_rpm, 3255.4, 0.1);
  EXPECT_NEAR(r.n_motor_max_rpm_thesis, 3252.3, 0.1);
  // eq. 2.1 / Table 2.1: R = 10.07 > 3, variable pump and motor, sqrt(R) = 3.17 each.
  EXPECT_NEAR(r.R, 10.069, 1e-3);
  EXPECT_TRUE(r.variable_motor);
  EXPECT_NEAR(r.R_pump, std::sqrt(r.R), 1e-12);
  // eq. 2.3: 54.1 cc -> A4VG 56 (the thesis' pump); eq. 2.4: 49.2 cc each -> A6VM 55.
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
  // Nothing to size: no resistance and no traction given.
  std::string e = errorOf(replaced(replaced(kGood, R"(grade_percent="20")", R"(grade_percent="0")"),
                                   R"(rolling_resistance="0.03")", R"(rolling_resistance="0")"));
  EXPECT_NE(e.find(":3: required traction is zero"), std::string::npos) << e;
  // traction_share makes no sense with a given traction.
  e = errorOf(replaced(replaced(kGood, R"(motors="2")", R"(motors="2" traction_share="0.5")"),
                       R"(mu="0.55")", R"(mu="0.55" traction_N="20000")"));
  EXPECT_NE(e.find(":4: traction_share applies to the eq. 2.6 traction only"), std::string::npos) << e;
}

// ---- the catalogue falls short: theoretical sizes, the shortfall named (issue 19, item 3)

namespace {

Sized sizeText(const std::string& text) { return sizeFile(writeTemp("spec.xml", text)); }

bool mentions(const std::vector<std::string>& v, const std::string& what) {
  for (const auto& x : v)
    if (x.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(SizingShortfall, TheoreticalUnitUsedAndNamed) {
  // 40 km/h through hub ratio 100 on a 0.66 m wheel: 16 076 rpm (eq. 2.5), above every motor's limit.
  Sized d = sizeText(replaced(replaced(kGood, R"(hub_ratio="30")", R"(hub_ratio="100")"), R"(max_speed_kmh="27")",
                              R"(max_speed_kmh="40")"));
  EXPECT_FALSE(d.result.motor_from_catalogue);
  EXPECT_TRUE(mentions(d.result.shortfalls, "motor speed 16076 rpm is above the limit of every motor large enough"));
  EXPECT_EQ(d.result.motor.series, "theoretical");
  EXPECT_NEAR(d.result.motor.size_cc, d.result.V_motor_req_cc, 1e-12);
  EXPECT_NE(textReport(d.spec, d.result).find("CATALOGUE SHORTFALL"), std::string::npos);
  // Pump speed above every adequate pump's limit.
  d = sizeText(replaced(kGood, R"(pump_speed_rpm="2200")", R"(pump_speed_rpm="5000")"));
  EXPECT_TRUE(mentions(d.result.shortfalls, "pump speed 5000 rpm is above the limit of every pump large enough"));
  EXPECT_TRUE(d.result.motor_from_catalogue);
  // Pressure above the catalogue's peak pressure (450 bar).
  d = sizeText(replaced(kGood, R"(max_dp_bar="400")", R"(max_dp_bar="500")"));
  EXPECT_TRUE(mentions(d.result.shortfalls, "max_dp_bar 500 bar is above the peak pressure of every motor"));
  // A 200 t machine, 100 kW regulation, hub ratio 5: no unit large enough. The theoretical sizes
  // are eq. 2.4 by hand: V = (1000/6) v F / (dp n eta_hm eta_g), F = front share x eq. 2.6.
  d = sizeText(replaced(replaced(replaced(kGood, R"(mass_kg="16000")", R"(mass_kg="200000")"), R"(hub_ratio="30")",
                                 R"(hub_ratio="5")"), R"(power_regulation_kW="25")", R"(power_regulation_kW="100")"));
  const Result& r = d.result;
  EXPECT_TRUE(mentions(r.shortfalls, "no motor in"));
  EXPECT_TRUE(mentions(r.shortfalls, "no pump in"));
  EXPECT_FALSE(r.pump_from_catalogue);
  const double F = 0.30 * 200000 * 9.81 * (0.03 * std::cos(std::atan(0.2)) + std::sin(std::atan(0.2)));
  EXPECT_NEAR(r.F_design_N, F, 1e-6);
  const double n = 60 / (2 * M_PI * 3.6) * 27 * 5 / 0.66;
  // (no <efficiencies>: the simulator's motor eta_hm and hub efficiency, models/params)
  EXPECT_NEAR(r.V_motor_req_cc, 1000.0 / 6 * 27 * F / (400 * n * d.spec.eta_motor_hm * d.spec.eta_hub) / 2,
              1e-9 * r.V_motor_req_cc);
  EXPECT_NEAR(r.pump.size_cc, r.V_pump_req_cc, 1e-12);
  EXPECT_NEAR(r.F_max_N, r.F_design_N, 1e-6 * r.F_design_N);  // theoretical motors give exactly F_design
}

// ---- any vehicle: ranges, axles, grades in degrees, weight transfer, dual pumps, leakage

namespace {

const char* kAxles = R"(<sizing name="t">
  <vehicle mass_kg="12000" wheel_radius_m="0.70" cg_height_m="1.2"/>
  <axle name="front" load_share="0.45" motors="2" mu="0.5" x_m="1.65"/>
  <axle name="rear" load_share="0.55" motors="2" mu="0.7" x_m="-1.35"/>
  <requirements max_speed_kmh="40" grade_deg="15" rolling_resistance="0.03"/>
  <drive power_regulation_kW="90" pump_speed_rpm="2300" max_dp_bar="400" hub_ratio="25" pumps="2"/>
</sizing>)";

}  // namespace

TEST(SizingAnyVehicle, RangesFrom100kgTo200tAnd200kmh) {
  for (const char* m : {"100", "200000"}) {
    SCOPED_TRACE(m);
    EXPECT_EQ(errorOf(replaced(kGood, R"(mass_kg="16000")", std::string("mass_kg=\"") + m + "\"")), "");
  }
  EXPECT_EQ(errorOf(replaced(kGood, R"(max_speed_kmh="27")", R"(max_speed_kmh="200")")), "");
  std::string e = errorOf(replaced(kGood, R"(max_speed_kmh="27")", R"(max_speed_kmh="250")"));
  EXPECT_NE(e.find(":3: max_speed_kmh out of range (got 250, expected 0.5 .. 200)"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(mass_kg="16000")", R"(mass_kg="50")"));
  EXPECT_NE(e.find(":2: mass_kg out of range (got 50, expected 100 .. 200000)"), std::string::npos) << e;
}

TEST(SizingAnyVehicle, GradeInDegreesEqualsPercent) {
  // 15 deg = 100 tan(15 deg) = 26.795 %.
  const Sized deg = sizeText(kAxles);
  const Sized pct = sizeText(replaced(kAxles, R"(grade_deg="15")", R"(grade_percent="26.794919243")"));
  EXPECT_NEAR(deg.spec.grade_percent, 26.794919243, 1e-8);
  EXPECT_NEAR(deg.result.F_required_N, pct.result.F_required_N, 1e-6);
}

TEST(SizingAnyVehicle, WeightTransferTwoAxlesTextbook) {
  // Textbook two-axle loads on a grade a while accelerating: N_front = m g (c cos a - h sin a)/L -
  // m acc h / L with c / L the static front share (c: CG to rear axle). L = 3 m, h = 1.2 m.
  const Sized d = sizeText(kAxles);
  const double m = 12000, g = 9.81, L = 3.0, h = 1.2, a = 15 * M_PI / 180, acc = 0.4;
  const std::vector<double> N = axleLoadsN(d.spec, a, acc);
  EXPECT_NEAR(N[0], m * g * (0.45 * L * std::cos(a) - h * std::sin(a)) / L - m * acc * h / L, 1e-6);
  EXPECT_NEAR(N[0] + N[1], m * g * std::cos(a), 1e-6);  // transfer moves load, it adds none
  // The legacy form (front_axle_share + wheelbase_m) places the axles the same way.
  const Sized legacy = sizeText(replaced(replaced(kGood, R"(wheel_radius_m="0.66")", R"(wheel_radius_m="0.66" cg_height_m="1.2" wheelbase_m="3")"),
                                         R"(mass_kg="16000")", R"(mass_kg="12000")"));
  EXPECT_NEAR(axleLoadsN(legacy.spec, a, 0)[0], m * g * (0.30 * L * std::cos(a) - h * std::sin(a)) / L, 1e-6);
}

TEST(SizingAnyVehicle, AdhesionOverEveryDrivenAxle) {
  // Adhesion limit = sum over the driven axles of mu_j x N_j on the design grade (weight transfer).
  const Sized d = sizeText(kAxles);
  const double a = 15 * M_PI / 180;
  const std::vector<double> N = axleLoadsN(d.spec, a, 0);
  EXPECT_NEAR(d.result.F_adhesion_N, 0.5 * N[0] + 0.7 * N[1], 1e-6);
  EXPECT_EQ(d.spec.motors, 4);
  ASSERT_EQ(d.result.axles.size(), 2u);
  // Each axle's pressure limit is its share of the motors: 2 of 4.
  EXPECT_NEAR(d.result.axles[0].pressure_limit_N, d.result.F_max_N / 2, 1e-9);
  // Without the transfer the front would carry more on the grade.
  const Sized noTransfer = sizeText(replaced(kAxles, R"( cg_height_m="1.2")", ""));
  EXPECT_GT(axleLoadsN(noTransfer.spec, a, 0)[0], N[0]);
}

TEST(SizingAnyVehicle, DualPumpSizesEachPump) {
  // pumps="2": eq. 2.3 is the total displacement; each pump is half of it; the flow (eq. 2.8) and the
  // corner power (eq. 2.7) are the sum over both.
  const Sized two = sizeText(kAxles);
  const Sized one = sizeText(replaced(kAxles, R"( pumps="2")", ""));
  EXPECT_NEAR(two.result.V_pump_req_cc, one.result.V_pump_req_cc / 2, 1e-9);
  EXPECT_NEAR(two.result.Q_pump_max_lpm, 2 * flowLpm(two.result.pump.size_cc * two.result.pump_stroke_limit, 2300, two.spec.eta_pump_vol), 1e-9);
  EXPECT_NEAR(two.result.pump_corner_power_kW, 400 * two.result.Q_pump_max_lpm / 600, 1e-9);
  EXPECT_EQ(errorOf(replaced(replaced(kAxles, R"(pumps="2")", R"(pumps="3")"), "", "")).find(":6: motors do not divide among the pumps") != std::string::npos, true);
}

TEST(SizingSpecErrors, NewFieldsOneLineWithFileAndLine) {
  std::string e = errorOf(replaced(kGood, R"(grade_percent="20")", R"(grade_percent="20" grade_deg="11")"));
  EXPECT_NE(e.find(":3: grade given twice (got grade_percent and grade_deg"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(grade_percent="20")", R"(grade_deg="50")"));
  EXPECT_NE(e.find(":3: grade_deg out of range (got 50, expected 0 .. 45)"), std::string::npos) << e;
  e = errorOf(replaced(kAxles, R"(load_share="0.55")", R"(load_share="0.6")"));
  EXPECT_NE(e.find(":4: axle load shares do not add up to 1 (got 1.05"), std::string::npos) << e;
  e = errorOf(replaced(kAxles, R"(hub_ratio="25")", R"(hub_ratio="25" motors="4")"));
  EXPECT_NE(e.find(":6: motors is given per <axle>"), std::string::npos) << e;
  e = errorOf(replaced(kAxles, R"( x_m="-1.35")", ""));
  EXPECT_NE(e.find(":4: missing attribute x_m of <axle>"), std::string::npos) << e;
  e = errorOf(replaced(kAxles, R"(name="rear")", R"(name="front")"));
  EXPECT_NE(e.find(":4: axle \"front\" given twice (first at line 3)"), std::string::npos) << e;
  e = errorOf(replaced(replaced(kAxles, R"(motors="2" mu="0.5")", R"(motors="0" mu="0.5")"), R"(motors="2" mu="0.7")", R"(motors="0" mu="0.7")"));
  EXPECT_NE(e.find(":3: no driven axle"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(wheel_radius_m="0.66")", R"(wheel_radius_m="0.66" cg_height_m="1")"));
  EXPECT_NE(e.find(":2: cg_height_m needs wheelbase_m"), std::string::npos) << e;
  e = errorOf(replaced(kGood, "</sizing>", "<efficiencies leakage=\"turbulent\"/></sizing>"));
  EXPECT_NE(e.find(":5: bad leakage (got \"turbulent\", expected constant or laminar)"), std::string::npos) << e;
  e = errorOf(replaced(kGood, R"(mu="0.55")", R"(mu="0.55" grade_deg="nan")"));
  EXPECT_NE(e.find("grade given twice"), std::string::npos) << e;
}

// ---- reverse mode (size --check)

namespace {

Result checkFile(const std::string& path, Spec* out = nullptr) {
  Spec s = loadSpec(path, kModels);
  if (out) *out = s;
  return check(s);
}

std::string checkErrorOf(const std::string& text) {
  try {
    checkFile(writeTemp("check.xml", text));
  } catch (const gs::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SizingCheck, WebtecPublishedGradeabilityExample) {
  // Webtec, "Gradeability": 117 Nm motor torque, 12:1, 400 mm rolling radius, 4500 kg on good
  // concrete (RR 1.5 %) -> G = 6.5 % grade, by G = 10200 T R / (r[mm] GVW[kg]) - RR.
  Spec s;
  const Result r = checkFile(kSpecs + "webtec_gradeability.xml", &s);
  const double webtec = 10200 * 117 * 12 / (400.0 * 4500) - 1.5;
  // Shop form with g = 9.81 (10200 is 100 x 1000 / 9.81 = 10194, rounded: 0.06 %).
  EXPECT_NEAR(r.gradeability_textbook_percent, webtec, 0.01);
  EXPECT_NEAR(r.gradeability_textbook_percent, 100 * 117 * 12 / 0.4 / (4500 * 9.81) - 1.5, 1e-9);
  // The exact angle (sin a + f cos a = F / W) against the published 6.5 %: within its rounding
  // (0.05 percentage points); the small-angle form differs from it by < 0.03 points here.
  EXPECT_NEAR(100 * std::tan(r.gradeability_rad), 6.5, 0.05);
  const double k = 117 * 12 / 0.4 / (4500 * 9.81), f = 0.015;
  EXPECT_NEAR(r.gradeability_rad, std::asin(k / std::sqrt(1 + f * f)) - std::atan(f), 1e-9);
  EXPECT_STREQ(r.axles.at(0).limit, "pressure");
}

TEST(SizingCheck, ThesisDriveHandCalculation) {
  // The thesis drive (docs/design.md 6): A4VG 56 at 2200 rpm, 2 x A6VM 55, Vg min 18 cc, i 30, r 0.66,
  // 400 bar, 25 kW, eta 0.96/0.92 pump and motor, 0.97 hub; 16 t with 30 % on the front, mu 0.55.
  Spec s;
  const Result r = checkFile(kSpecs + "hmk600_check.xml", &s);
  const double W = 16000 * 9.81;
  // Tractive effort: pressure limit (eq. 2.27 x eta_hm x i eta_g / r) vs adhesion mu x 0.3 W.
  const double Fp = 2 * 55 * 400 / (20 * M_PI) * 0.92 * 30 * 0.97 / 0.66;
  ASSERT_EQ(r.axles.size(), 1u);
  EXPECT_NEAR(r.axles[0].pressure_limit_N, Fp, 1e-6);
  EXPECT_NEAR(r.axles[0].adhesion_limit_N, 0.55 * 0.3 * W, 1e-6);
  EXPECT_NEAR(r.traction_N, 0.55 * 0.3 * W, 1e-6);
  EXPECT_STREQ(r.axles[0].limit, "adhesion");
  // Gradeability on the front drive alone, adhesion-limited, static loads: tan a = mu s - f.
  EXPECT_NEAR(std::tan(r.gradeability_rad), 0.55 * 0.3 - 0.03, 1e-9);
  // Speed per displacement: Q = 56 x 2200 x 0.96 / 1000 (eq. 2.8), n = Q 0.96 1000 / (2 V),
  // v = 0.377 r n / i (shop constant 0.377: 0.01 %).
  const double Q = 56 * 2200 * 0.96 / 1000;
  for (const SettingResult& x : r.settings) {
    SCOPED_TRACE(x.motor_cc);
    const double v = 0.377 * 0.66 * (Q * 0.96 * 1000 / (2 * x.motor_cc)) / 30;
    EXPECT_NEAR(x.max_speed_kmh, v, 2e-4 * v);
  }
  ASSERT_EQ(r.settings.size(), 4u);  // 55, 40, 30, 18
  EXPECT_NEAR(r.v_max_kmh, 26.16, 0.01);  // docs/design.md 6: "~27 km/h" with 18 cc
  // Power corner: v_c = 3600 eta_t eta_g P / F_max; conversion range = v_max / v_c (eq. 2.1).
  const double etaT = 0.96 * 0.92 * 0.96 * 0.92;
  EXPECT_NEAR(r.v_corner_kmh, 3600 * etaT * 0.97 * 25 / Fp, 1e-9);
  EXPECT_NEAR(r.R_design, r.v_max_kmh / r.v_corner_kmh, 1e-9);
  EXPECT_NEAR(r.R_motor_design, 55.0 / 18, 1e-12);
  EXPECT_NEAR(r.pump_corner_power_kW, 400 * Q / 600, 1e-9);
  EXPECT_NEAR(r.speed_vs_required, r.v_max_kmh / 27 - 1, 1e-12);
}

TEST(SizingCheck, LaminarLeakageHandCalculation) {
  // Eq. 2.11 / 2.14: q_leak = C dp with C = (1 - eta_v) x (ideal flow) / dp_nom at max_dp.
  Spec s;
  const Result r = checkFile(kSpecs + "hmk600_check.xml", &s);
  const double ideal = 56 * 2200 / 1000.0, Cp = 0.04 * ideal / 400;
  EXPECT_NEAR(r.pump_leakage_lpm_per_bar, Cp, 1e-12);
  const double Qin = ideal * 0.96 / 2, Cm = 0.04 * Qin / 400;
  EXPECT_NEAR(r.motor_leakage_lpm_per_bar, Cm, 1e-12);
  // Running light on level ground: the front drive's share of f W at Vg min 18 cc.
  const double F = 0.3 * 0.03 * 16000 * 9.81;
  const double dp = F * 0.66 / (2 * 30 * 0.97 * 0.92) * 20 * M_PI / 18;
  EXPECT_NEAR(r.dp_light_bar, dp, 1e-9);
  const double n = ((ideal - Cp * dp) / 2 - Cm * dp) * 1000 / 18;
  EXPECT_NEAR(r.v_light_kmh, vehicleSpeedKmh(n, 30, 0.66), 1e-9);
  EXPECT_GT(r.v_light_kmh, r.v_max_kmh);
  // At max_dp the laminar model is the constant one: same top speed as without leakage="laminar".
  const std::string text = replaced(readAll(kSpecs + "hmk600_check.xml"), R"( leakage="laminar")", "");
  const Result c = checkFile(writeTemp("c.xml", text));
  EXPECT_NEAR(c.v_max_kmh, r.v_max_kmh, 1e-9);
  EXPECT_NEAR(c.v_light_kmh, c.v_max_kmh, 1e-9);
  // Given coefficients set the efficiencies at max_dp: Cp, Cm back give 0.96 / 0.96.
  char coeffs[128];
  std::snprintf(coeffs, sizeof coeffs, "pump_leakage_lpm_per_bar=\"%.15g\" motor_leakage_lpm_per_bar=\"%.15g\"", Cp, Cm);
  const std::string given = replaced(text, R"(motor_settings_cc="40 30")", coeffs);
  Spec g;
  const Result gr = checkFile(writeTemp("g.xml", given), &g);
  EXPECT_NEAR(g.eta_pump_vol, 0.96, 1e-6);
  EXPECT_NEAR(g.eta_motor_vol, 0.96, 1e-6);
  EXPECT_NEAR(gr.v_light_kmh, r.v_light_kmh, 1e-4);
}

TEST(SizingCheck, GradeabilityWithWeightTransferClosedForm) {
  // Front-driven on adhesion, two axles: mu (s W cos a - W h sin a / L) = W (sin a + f cos a), so
  // tan a = (mu s - f) / (1 + mu h / L). Rear-driven: (mu s_r - f) / (1 - mu h / L).
  const std::string base = R"(<sizing name="t">
  <vehicle mass_kg="8000" wheel_radius_m="0.6" cg_height_m="1.0"/>
  <axle name="front" load_share="0.4" motors="FM" mu="0.6" x_m="1.8"/>
  <axle name="rear" load_share="0.6" motors="RM" mu="0.6" x_m="-1.2"/>
  <requirements rolling_resistance="0.02"/>
  <drive power_regulation_kW="50" pump_speed_rpm="2200" max_dp_bar="400" hub_ratio="40"/>
  <components pump_cc="90" motor_cc="160"/>
</sizing>)";
  const double L = 3, h = 1, mu = 0.6, f = 0.02;
  const Result front = checkFile(writeTemp("f.xml", replaced(replaced(base, "FM", "2"), "RM", "0")));
  EXPECT_NEAR(std::tan(front.gradeability_rad), (mu * 0.4 - f) / (1 + mu * h / L), 1e-9);
  const Result rear = checkFile(writeTemp("r.xml", replaced(replaced(base, "FM", "0"), "RM", "2")));
  EXPECT_NEAR(std::tan(rear.gradeability_rad), (mu * 0.6 - f) / (1 - mu * h / L), 1e-9);
  // Both driven: the transfer moves load between driven axles only: tan a = mu - f.
  const Result both = checkFile(writeTemp("b.xml", replaced(replaced(base, "FM", "2"), "RM", "2")));
  EXPECT_NEAR(std::tan(both.gradeability_rad), mu - f, 1e-9);
  ASSERT_EQ(both.axles.size(), 2u);
  EXPECT_NEAR(std::tan(both.axles[1].gradeability_rad), (mu * 0.6 - f) / (1 - mu * h / L), 1e-9);
}

TEST(SizingCheck, MotorFromTorqueAndErrors) {
  // motor_torque_Nm is the output torque at max_dp: V = 20 pi T / (dp eta_hm) (eq. 2.27).
  Spec s;
  checkFile(kSpecs + "webtec_gradeability.xml", &s);
  EXPECT_NEAR(s.motor_cc, 20 * M_PI * 117 / 250, 1e-9);
  const std::string spec = readAll(kSpecs + "webtec_gradeability.xml");
  std::string e = checkErrorOf(replaced(spec, R"(motor_torque_Nm="117")", R"(motor_torque_Nm="117" motor_cc="30")"));
  EXPECT_NE(e.find("give the motor as motor_cc or motor_torque_Nm (got both"), std::string::npos) << e;
  e = checkErrorOf(replaced(spec, R"(motor_torque_Nm="117")", R"(motor_cc="30" motor_min_cc="40")"));
  EXPECT_NE(e.find("motor_min_cc out of range (got 40, expected 0.01 .. 30)"), std::string::npos) << e;
  e = checkErrorOf(replaced(spec, R"(motor_torque_Nm="117")", R"(motor_cc="30" motor_settings_cc="20 x")"));
  EXPECT_NE(e.find("bad motor_settings_cc entry (got \"x\""), std::string::npos) << e;
  e = checkErrorOf(replaced(spec, R"( rolling_resistance="0.015")", ""));
  EXPECT_NE(e.find("missing attribute rolling_resistance of <requirements> (needed for the gradeability)"), std::string::npos) << e;
  e = checkErrorOf(replaced(spec, R"(pump_cc="28")", R"(pump_cc="28" pump_leakage_lpm_per_bar="50")"));
  EXPECT_NE(e.find("leakage too large for the flow"), std::string::npos) << e;
}

// ---- round trip: the reverse check of each shipped forward design returns its requirements

TEST(SizingRoundTrip, CheckOfEveryShippedDesignReturnsItsRequirements) {
  // Issue 19: within 2 %. With the catalogue units the drive is at least as strong as required and
  // reaches the required speed (Vg min, or the pump stroke cap, is set for it); with the exact
  // theoretical sizes the traction comes back too (eq. 2.4 <-> eq. 2.27), and where the hydrostatic
  // drive is the whole drive at steady speed, so does the grade.
  constexpr double kTol = 0.02;
  for (const char* f : {"hmk600.xml", "heavy_pto.xml", "creep_pump_only.xml", "awd_four_motors.xml", "buggy_112kmh.xml"}) {
    SCOPED_TRACE(f);
    const Sized d = sizeFile(kSpecs + f);
    ASSERT_TRUE(d.result.shortfalls.empty());
    for (bool theoretical : {false, true}) {
      SCOPED_TRACE(theoretical ? "theoretical sizes" : "catalogue units");
      Spec c = d.spec;
      c.components_given = true;
      c.pump_cc = theoretical ? (d.result.variable_motor ? d.result.V_pump_req_cc
                                                         : std::max(d.result.V_pump_req_cc, d.result.V_pump_flow_cc))
                              : d.result.pump.size_cc;
      c.motor_cc = theoretical ? d.result.V_motor_req_cc : d.result.motor.size_cc;
      // Vg min and the stroke cap as the forward sizing sets them: full flow -> max_speed_kmh.
      const double flow = c.pumps * flowLpm(c.pump_cc, c.pump_speed_rpm, c.eta_pump_vol) * c.eta_motor_vol * 1000 / c.motors;
      const double nNeed = motorSpeedRpm(c.max_speed_kmh, c.hub_ratio, c.wheel_radius_m);
      c.motor_min_cc = d.result.variable_motor ? std::min(c.motor_cc, flow / nNeed) : c.motor_cc;
      c.pump_stroke_limit = std::min(1.0, c.motor_min_cc * nNeed / flow);
      const Result r = check(c);
      EXPECT_NEAR(r.v_max_kmh, d.spec.max_speed_kmh, kTol * d.spec.max_speed_kmh);
      if (theoretical)
        EXPECT_NEAR(r.F_max_N, d.result.F_design_N, kTol * d.result.F_design_N);
      else
        EXPECT_GE(r.F_max_N, d.result.F_design_N * (1 - kTol));
      if (d.spec.traction_share == 1 && !d.spec.traction_given && !d.result.adhesion_binding) {
        const double got = std::tan(r.gradeability_rad) * 100;
        if (theoretical && d.spec.acceleration_mps2 == 0 && d.spec.cg_height_m == 0)
          EXPECT_NEAR(got, d.spec.grade_percent, kTol * d.spec.grade_percent);
        else
          EXPECT_GE(got, d.spec.grade_percent * (1 - kTol));
      }
    }
  }
}

// ---- displacements with their catalogue precision

TEST(SizingSheet, CatalogueDisplacementShownAsWritten) {
  const std::string cat = writeTemp("motors.xml", R"(<motors>
  <series name="Test motors" source="test catalogue">
    <unit size_cc="35.5" max_speed_rpm="5000" max_speed_reduced_rpm="8000" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="test"/>
    <unit size_cc="90" max_speed_rpm="4000" max_speed_reduced_rpm="6000" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="test"/>
  </series>
</motors>)");
  const std::string spec = replaced(kGood, "</sizing>", "<catalogue motors=\"" + cat + "\"/></sizing>");
  const Sized d = sizeText(spec);
  ASSERT_EQ(d.result.motor.size_cc, 35.5);
  const std::string sheet = textReport(d.spec, d.result);
  EXPECT_NE(sheet.find("motor Test motors                                   35.5 cc"), std::string::npos) << sheet;
  EXPECT_EQ(sheet.find(" 36 cc"), std::string::npos);
  EXPECT_NE(paramsXml(d.spec, d.result).find("name=\"motor.max_displacement_cc\" value=\"35.5\""), std::string::npos);
}
