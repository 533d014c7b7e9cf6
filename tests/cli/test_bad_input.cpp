// Bad input, every class in every input format, through the command line a user runs
// (tests/README.md has the table): exit code 2, exactly one line on stderr that starts with
// "FILE:LINE: " naming the file and line at fault ("FILE: " for the file as a whole), and no output file or directory left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/harness.h"

namespace {

using gs::test::exists;
using gs::test::runCli;
using gs::test::testTag;
using gs::test::writeTemp;

std::string dir() { return ::testing::TempDir() + testTag(); }

struct Case {
  const char* name;     // <format>_<class>
  const char* command;  // run | sweep | size | ecu-replay | hydro-replay
  const char* input;    // the file the command is given; nullptr: it does not exist; "@dir": a directory
  const char* other;    // a second file the input refers to as "OTHER" (nullptr: none)
  bool faultInOther;    // the error names the second file
  int line;             // the line the message must name
};

// Placeholders: OTHER = path of the second file, OK = path of a valid scenario.
std::string fill(std::string s, const std::string& other, const std::string& ok) {
  for (auto [key, val] : {std::pair<std::string, std::string>{"OTHER", other}, {"OKSCENARIO", ok}})
    for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), val);
  return s;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitTwoOneLineFileLineNoOutput) {
  const Case& c = GetParam();
  const std::string ok = writeTemp("ok.xml", "<scenario name=\"ok\" duration=\"0.2\"/>\n");
  const std::string other = dir() + "_other.xml";
  if (c.other) std::ofstream(other, std::ios::binary) << fill(c.other, other, ok);
  std::string input = dir() + "_input";
  if (!c.input) {
    input += "_missing";
  } else if (std::string(c.input) == "@dir") {
    ::mkdir(input.c_str(), 0700);
  } else {
    std::ofstream(input, std::ios::binary) << fill(c.input, other, ok);
  }
  const std::string cmd = c.command;
  const std::string out = dir() + (cmd == "run" || cmd == "sweep" ? "_outdir" : "_out.file");
  std::system(("rm -rf '" + out + "' '" + out + ".tmp'").c_str());  // a previous run's
  const auto r = runCli(cmd + " " + input + " -o " + out + (cmd == "run" || cmd == "sweep" ? " -q" : ""));
  const std::string& err = r.err;
  EXPECT_EQ(r.rc, 2) << err;
  // Line 0: the file as a whole (missing, unreadable, empty): named without a line number.
  const std::string where = (c.faultInOther ? other : input) + (c.line > 0 ? ":" + std::to_string(c.line) : "") + ": ";
  EXPECT_EQ(err.rfind(where, 0), 0u) << "expected " << where << "...\ngot " << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(exists(out)) << "output left behind: " << out;
  EXPECT_FALSE(exists(out + ".tmp")) << "temporary output left behind";
}

#define ECU_HEADER                                                                              \
  "# ECU log\n"                                                                                 \
  "t_s,eec1,eec2,etc2,ccvs1,awd_button,mode,direction,motor_speed_left_rpm,motor_speed_right_rpm," \
  "pressure_high_bar,pressure_low_bar,swash_position\n"
#define FRAMES "FF93931E26FFFFFF,FF4BFFFFFFFFFFFF,80FFFF80FFFFFFFF,F35E06CFFFFFFFFF"
#define ECU_ROW(t) t "," FRAMES ",0,work,1,0,0,22,22,0\n"
#define HYDRO_HEADER "t_s,engine_speed_rpm,pump_cmd_pct,motor_cmd_pct\n"

// clang-format off
const Case kCases[] = {
  // ---- scenario (grader-sim run)
  {"scenario_unreadable", "run", nullptr, nullptr, false, 0},
  {"scenario_directory", "run", "@dir", nullptr, false, 0},
  {"scenario_empty", "run", "", nullptr, false, 1},
  {"scenario_malformed", "run", "<scenario name=\"s\" duration=\"1\">\n<terrain\n</scenario>\n", nullptr, false, 2},
  {"scenario_wrong_root", "run", "<sweep name=\"s\"/>\n", nullptr, false, 1},
  {"scenario_unknown_element", "run", "<scenario name=\"s\" duration=\"1\">\n<engine/>\n</scenario>\n", nullptr, false, 2},
  {"scenario_unknown_attribute", "run", "<scenario name=\"s\" duration=\"1\">\n<terrain colour=\"red\"/>\n</scenario>\n", nullptr, false, 2},
  {"scenario_duplicate_element", "run", "<scenario name=\"s\" duration=\"1\">\n<terrain/>\n<terrain/>\n</scenario>\n", nullptr, false, 3},
  {"scenario_duplicate_param", "run", "<scenario name=\"s\" duration=\"1\">\n<param name=\"vehicle.mass_kg\" value=\"17000\"/>\n<param name=\"vehicle.mass_kg\" value=\"18000\"/>\n</scenario>\n", nullptr, false, 3},
  {"scenario_duplicate_attribute", "run", "<scenario name=\"s\" duration=\"1\" duration=\"2\"/>\n", nullptr, false, 1},
  {"scenario_missing_required", "run", "<scenario name=\"s\">\n</scenario>\n", nullptr, false, 1},
  {"scenario_out_of_range", "run", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" throttle=\"150\"/></schedule></scenario>\n", nullptr, false, 2},
  {"scenario_out_of_range_gear", "run", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" gear=\"9\"/></schedule></scenario>\n", nullptr, false, 2},
  {"scenario_negative_duration", "run", "<scenario name=\"s\" duration=\"-1\"/>\n", nullptr, false, 1},
  {"scenario_out_of_range_time", "run", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\"/>\n<at t=\"5\"/></schedule></scenario>\n", nullptr, false, 3},
  {"scenario_nan", "run", "<scenario name=\"s\" duration=\"1\">\n<param name=\"vehicle.mass_kg\" value=\"NaN\"/></scenario>\n", nullptr, false, 2},
  {"scenario_inf", "run", "<scenario name=\"s\"\n duration=\"inf\"/>\n", nullptr, false, 1},
  {"scenario_wrong_type", "run", "<scenario name=\"s\" duration=\"1\"><schedule>\n<at t=\"0\" gear=\"2.5\"/></schedule></scenario>\n", nullptr, false, 2},
  {"scenario_wrong_type_text", "run", "<scenario name=\"s\" duration=\"1\">\n<terrain type=\"slope\" grade_percent=\"steep\"/></scenario>\n", nullptr, false, 2},
  {"scenario_unknown_param", "run", "<scenario name=\"s\" duration=\"1\">\n<param name=\"vehicle.colour\" value=\"1\"/></scenario>\n", nullptr, false, 2},
  {"scenario_referenced_missing", "run", "<scenario name=\"s\" duration=\"1\">\n<params file=\"no_such_params.xml\"/></scenario>\n", nullptr, false, 2},
  // issue 26: strict decimals, names that stay one folder and one CSV cell, whole timesteps
  {"scenario_hex_number", "run", "<scenario name=\"s\"\n duration=\"0x10\"/>\n", nullptr, false, 1},
  {"scenario_name_newline", "run", "<scenario name=\"a&#10;b\" duration=\"1\"/>\n", nullptr, false, 1},
  {"scenario_name_dotdot", "run", "<scenario name=\"..\" duration=\"1\"/>\n", nullptr, false, 1},
  {"scenario_output_dt_not_multiple", "run", "<scenario name=\"s\" duration=\"1\" timestep=\"0.003\" output_dt=\"0.009\"/>\n", nullptr, false, 1},
  {"scenario_control_bytes", "run", "<scenario name=\"s\" duration=\"1\">\n<terrain type=\"ramp\x01\nx\"/></scenario>\n", nullptr, false, 2},
  // ---- parameter file (a scenario's <params file="..."/>): the error names the parameter file
  {"params_empty", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "", true, 1},
  {"params_malformed", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"1\"\n</params>\n", true, 2},
  {"params_unknown_element", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<parameter name=\"vehicle.mass_kg\" value=\"17000\"/>\n</params>\n", true, 2},
  {"params_unknown_attribute", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"17000\" unit=\"kg\"/>\n</params>\n", true, 2},
  {"params_root_attribute", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params version=\"2\">\n</params>\n", true, 1},
  {"params_duplicate", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"17000\"/>\n<param name=\"vehicle.mass_kg\" value=\"18000\"/>\n</params>\n", true, 3},
  {"params_missing_required", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\"/>\n</params>\n", true, 2},
  {"params_out_of_range", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"1\"/>\n</params>\n", true, 2},
  {"params_nan", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"nan\"/>\n</params>\n", true, 2},
  {"params_inf", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"-inf\"/>\n</params>\n", true, 2},
  {"params_wrong_type", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"heavy\"/>\n</params>\n", true, 2},
  {"params_wrong_length", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.mass_kg\" value=\"17000 18000\"/>\n</params>\n", true, 2},
  {"params_unknown_name", "run", "<scenario name=\"s\" duration=\"1\"><params file=\"OTHER\"/></scenario>\n", "<params>\n<param name=\"vehicle.wings\" value=\"2\"/>\n</params>\n", true, 2},
  // ---- sweep (grader-sim sweep)
  {"sweep_unreadable", "sweep", nullptr, nullptr, false, 0},
  {"sweep_empty", "sweep", "", nullptr, false, 1},
  {"sweep_malformed", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"terrain.grade_percent\" values=\"1\">\n</sweep>\n", nullptr, false, 2},
  {"sweep_unknown_element", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vry name=\"terrain.grade_percent\" values=\"1\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_unknown_attribute", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"terrain.grade_percent\" values=\"1\" unit=\"%\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_unknown_field", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"terrain.colour\" values=\"1\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_duplicate", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"terrain.grade_percent\" values=\"1\"/>\n<vary name=\"terrain.grade_percent\" values=\"2\"/>\n</sweep>\n", nullptr, false, 3},
  {"sweep_missing_required", "sweep", "<sweep name=\"w\">\n</sweep>\n", nullptr, false, 1},
  {"sweep_out_of_range", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"schedule.throttle\" values=\"50 150\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_nan", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"param:vehicle.mass_kg\" values=\"nan\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_inf", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"terrain.grade_percent\" from=\"0\" to=\"inf\" step=\"1\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_name_newline", "sweep", "<sweep name=\"w&#10;x\" base=\"OKSCENARIO\">\n</sweep>\n", nullptr, false, 1},
  {"sweep_timestep_not_multiple", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"timestep\" values=\"0.002 0.003\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_wrong_type", "sweep", "<sweep name=\"w\" base=\"OKSCENARIO\">\n<vary name=\"schedule.gear\" values=\"first\"/>\n</sweep>\n", nullptr, false, 2},
  {"sweep_referenced_missing", "sweep", "<sweep name=\"w\" base=\"no_such_base.xml\">\n</sweep>\n", nullptr, false, 1},
  {"sweep_bad_base", "sweep", "<sweep name=\"w\" base=\"OTHER\">\n</sweep>\n", "<scenario name=\"b\">\n</scenario>\n", true, 1},
  // ---- sizing SPEC (grader-sim size); VEHICLE(...) is line 2 of an otherwise complete SPEC
#define SPEC_REST "<requirements max_speed_kmh=\"27\" grade_percent=\"20\" surface=\"dry_clay_loam\" acceleration_mps2=\"0.3\"/>\n" \
  "<drive power_regulation_kW=\"25\" pump_speed_rpm=\"2200\" max_dp_bar=\"400\" hub_ratio=\"30\"/>\n</sizing>\n"
#define SPEC_REST_CAT "<requirements max_speed_kmh=\"27\" grade_percent=\"20\" surface=\"dry_clay_loam\" acceleration_mps2=\"0.3\"/>\n" \
  "<drive power_regulation_kW=\"25\" pump_speed_rpm=\"2200\" max_dp_bar=\"400\" hub_ratio=\"30\"/>\n<catalogue\n pumps=\"no_such_pumps.xml\"/>\n</sizing>\n"
#define SPEC(vehicle) "<sizing name=\"z\">\n<vehicle " vehicle "/>\n" SPEC_REST
  {"sizing_unreadable", "size", nullptr, nullptr, false, 0},
  {"sizing_empty", "size", "", nullptr, false, 1},
  {"sizing_malformed", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\"\n</sizing>\n", nullptr, false, 2},
  {"sizing_unknown_element", "size", "<sizing name=\"z\">\n<engine/>\n</sizing>\n", nullptr, false, 2},
  {"sizing_unknown_attribute", "size", SPEC("mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\" colour=\"1\""), nullptr, false, 2},
  {"sizing_duplicate", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n</sizing>\n", nullptr, false, 3},
  {"sizing_missing_required", "size", SPEC("front_axle_share=\"0.3\" wheel_radius_m=\"0.66\""), nullptr, false, 2},
  {"sizing_out_of_range", "size", SPEC("mass_kg=\"16000\" front_axle_share=\"2\" wheel_radius_m=\"0.66\""), nullptr, false, 2},
  {"sizing_nan", "size", SPEC("mass_kg=\"nan\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\""), nullptr, false, 2},
  {"sizing_inf", "size", SPEC("mass_kg=\"inf\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\""), nullptr, false, 2},
  {"sizing_wrong_type", "size", SPEC("mass_kg=\"16 t\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\""), nullptr, false, 2},
  {"sizing_referenced_missing", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n" SPEC_REST_CAT, nullptr, false, 5},
  // any-vehicle and reverse-mode fields (issue 19)
#define REQ_DRIVE "<requirements max_speed_kmh=\"27\" grade_percent=\"20\" surface=\"dry_clay_loam\"/>\n" \
  "<drive power_regulation_kW=\"25\" pump_speed_rpm=\"2200\" max_dp_bar=\"400\" hub_ratio=\"30\"/>\n"
  {"sizing_grade_twice", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n<requirements max_speed_kmh=\"27\" grade_percent=\"20\" grade_deg=\"5\" surface=\"dry_clay_loam\"/>\n<drive power_regulation_kW=\"25\" pump_speed_rpm=\"2200\" max_dp_bar=\"400\" hub_ratio=\"30\"/>\n</sizing>\n", nullptr, false, 3},
  {"sizing_axle_shares", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" wheel_radius_m=\"0.66\"/>\n<axle name=\"f\" load_share=\"0.3\" motors=\"2\"/>\n<axle name=\"r\" load_share=\"0.6\"/>\n" REQ_DRIVE "</sizing>\n", nullptr, false, 4},
  {"sizing_axle_out_of_range", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" wheel_radius_m=\"0.66\"/>\n<axle name=\"f\" load_share=\"1\" motors=\"65\"/>\n" REQ_DRIVE "</sizing>\n", nullptr, false, 3},
  {"sizing_axle_nan", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" wheel_radius_m=\"0.66\"/>\n<axle name=\"f\" load_share=\"1\" motors=\"2\" mu=\"nan\"/>\n" REQ_DRIVE "</sizing>\n", nullptr, false, 3},
  {"sizing_cg_without_wheelbase", "size", SPEC("mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\" cg_height_m=\"1\""), nullptr, false, 2},
  {"sizing_pumps_uneven", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n<requirements max_speed_kmh=\"27\" surface=\"dry_clay_loam\" grade_percent=\"20\"/>\n<drive power_regulation_kW=\"25\" pump_speed_rpm=\"2200\" max_dp_bar=\"400\" hub_ratio=\"30\" pumps=\"3\"/>\n</sizing>\n", nullptr, false, 4},
  {"sizing_leakage_wrong_type", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n" REQ_DRIVE "<efficiencies leakage=\"yes\"/>\n</sizing>\n", nullptr, false, 5},
  {"sizing_components_without_check", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n" REQ_DRIVE "<components pump_cc=\"56\" motor_cc=\"55\"/>\n</sizing>\n", nullptr, false, 5},
  {"sizing_components_inf", "size", "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n" REQ_DRIVE "<components pump_cc=\"inf\" motor_cc=\"55\"/>\n</sizing>\n", nullptr, false, 5},
  // ---- catalogue (a SPEC's <catalogue pumps="..."/>): the error names the catalogue
#define SPEC_WITH_PUMPS "<sizing name=\"z\">\n<vehicle mass_kg=\"16000\" front_axle_share=\"0.3\" wheel_radius_m=\"0.66\"/>\n" \
  "<requirements max_speed_kmh=\"27\" grade_percent=\"20\" surface=\"dry_clay_loam\" acceleration_mps2=\"0.3\"/>\n" \
  "<drive power_regulation_kW=\"25\" pump_speed_rpm=\"2200\" max_dp_bar=\"400\" hub_ratio=\"30\"/>\n<catalogue pumps=\"OTHER\"/>\n</sizing>\n"
  {"catalogue_empty", "size", SPEC_WITH_PUMPS, "", true, 1},
  {"catalogue_malformed", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n</pumps>\n", true, 2},
  {"catalogue_no_units", "size", SPEC_WITH_PUMPS, "<pumps>\n</pumps>\n", true, 1},
  {"catalogue_unknown_attribute", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit size_cc=\"56\" max_speed_rpm=\"3600\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\" price=\"1\"/>\n</series>\n</pumps>\n", true, 3},
  {"catalogue_duplicate", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit size_cc=\"56\" max_speed_rpm=\"3600\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\"/>\n<unit size_cc=\"56\" max_speed_rpm=\"3000\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\"/>\n</series>\n</pumps>\n", true, 4},
  {"catalogue_missing_required", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit max_speed_rpm=\"3600\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\"/>\n</series>\n</pumps>\n", true, 3},
  {"catalogue_nan", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit size_cc=\"nan\" max_speed_rpm=\"3600\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\"/>\n</series>\n</pumps>\n", true, 3},
  {"catalogue_inf", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit size_cc=\"56\" max_speed_rpm=\"inf\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\"/>\n</series>\n</pumps>\n", true, 3},
  {"catalogue_wrong_type", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit size_cc=\"56cc\" max_speed_rpm=\"3600\" nominal_pressure_bar=\"400\" max_pressure_bar=\"450\" source=\"c\"/>\n</series>\n</pumps>\n", true, 3},
  {"catalogue_out_of_range", "size", SPEC_WITH_PUMPS, "<pumps>\n<series name=\"a\" source=\"b\">\n<unit size_cc=\"56\" max_speed_rpm=\"3600\" nominal_pressure_bar=\"400\" max_pressure_bar=\"300\" source=\"c\"/>\n</series>\n</pumps>\n", true, 3},
  // ---- ecu-replay log
  {"ecu_log_unreadable", "ecu-replay", nullptr, nullptr, false, 0},
  {"ecu_log_directory", "ecu-replay", "@dir", nullptr, false, 0},
  {"ecu_log_empty", "ecu-replay", "", nullptr, false, 0},
  {"ecu_log_header_only", "ecu-replay", ECU_HEADER, nullptr, false, 2},
  {"ecu_log_malformed", "ecu-replay", ECU_HEADER ECU_ROW("0") "0.01," FRAMES ",0,work\n", nullptr, false, 4},
  {"ecu_log_unknown_column", "ecu-replay", "# ECU log\nt_s,eec1,eec2,etc2,ccvs1,awd_button,mode,direction,motor_speed_left_rpm,motor_speed_right_rpm,pressure_high_bar,pressure_low_bar,swash_position,colour\n0," FRAMES ",0,work,1,0,0,22,22,0,red\n", nullptr, false, 2},
  {"ecu_log_duplicate_column", "ecu-replay", "t_s,t_s\n0,0\n", nullptr, false, 1},
  {"ecu_log_missing_column", "ecu-replay", "\nt_s,eec1\n0,FF93931E26FFFFFF\n", nullptr, false, 2},
  {"ecu_log_out_of_range", "ecu-replay", ECU_HEADER ECU_ROW("0") "0.01," FRAMES ",0,work,2,0,0,22,22,0\n", nullptr, false, 4},
  {"ecu_log_time_backwards", "ecu-replay", ECU_HEADER ECU_ROW("0.02") ECU_ROW("0.01"), nullptr, false, 4},
  {"ecu_log_nan", "ecu-replay", ECU_HEADER ECU_ROW("nan"), nullptr, false, 3},
  {"ecu_log_inf", "ecu-replay", ECU_HEADER "0," FRAMES ",0,work,1,inf,0,22,22,0\n", nullptr, false, 3},
  {"ecu_log_wrong_type", "ecu-replay", ECU_HEADER "0," FRAMES ",0,fast,1,0,0,22,22,0\n", nullptr, false, 3},
  {"ecu_log_bad_frame", "ecu-replay", ECU_HEADER "0,FF9393,FF4BFFFFFFFFFFFF,80FFFF80FFFFFFFF,F35E06CFFFFFFFFF,0,work,1,0,0,22,22,0\n", nullptr, false, 3},
  // ---- hydro-replay log
  {"hydro_log_unreadable", "hydro-replay", nullptr, nullptr, false, 0},
  {"hydro_log_empty", "hydro-replay", "", nullptr, false, 0},
  {"hydro_log_header_only", "hydro-replay", HYDRO_HEADER, nullptr, false, 1},
  {"hydro_log_malformed", "hydro-replay", HYDRO_HEADER "0,2000,0,100\n1,2000\n", nullptr, false, 3},
  {"hydro_log_unknown_column", "hydro-replay", "t_s,engine_speed_rpm,pump_cmd_pct,motor_cmd\n0,2000,0,50\n", nullptr, false, 1},
  {"hydro_log_duplicate_column", "hydro-replay", "t_s,engine_speed_rpm,pump_cmd_pct,pump_cmd_pct\n0,2000,0,0\n", nullptr, false, 1},
  {"hydro_log_missing_column", "hydro-replay", "t_s,engine_speed_rpm\n0,2000\n", nullptr, false, 1},
  {"hydro_log_out_of_range", "hydro-replay", HYDRO_HEADER "0,2000,0,100\n1,2000,150,100\n", nullptr, false, 3},
  {"hydro_log_nan", "hydro-replay", HYDRO_HEADER "0,nan,0,100\n", nullptr, false, 2},
  {"hydro_log_inf", "hydro-replay", HYDRO_HEADER "0,2000,0,100\n1e400,2000,0,100\n", nullptr, false, 3},
  {"hydro_log_wrong_type", "hydro-replay", HYDRO_HEADER "0,2000,full,100\n", nullptr, false, 2},
  {"hydro_log_too_long", "hydro-replay", HYDRO_HEADER "0,2000,0,100\n1e7,2000,0,100\n", nullptr, false, 3},
};
// clang-format on

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string caseName(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }

}  // namespace

INSTANTIATE_TEST_SUITE_P(Classes, BadInput, ::testing::ValuesIn(kCases), caseName);

// The MJCF and parameter files the simulator loads from the models directory ($GRADER_SIM_MODELS):
// missing or broken, they are bad input too, named by their path (with the line where the XML
// itself is malformed; MuJoCo's own message, quoted in the line, gives the line of what it rejects).
TEST(BadInput, ModelsDirectory) {
  const std::string models = dir() + "_models", out = dir() + "_outdir";
  const std::string sc = writeTemp("ok.xml", "<scenario name=\"ok\" duration=\"0.2\"/>\n");
  std::system(("rm -rf '" + models + "' && mkdir -p '" + models + "'").c_str());
  auto runWith = [&](const std::string& expectFile) {
    std::system(("rm -rf '" + out + "'").c_str());
    const auto r = runCli("run " + sc + " -q -o " + out, "GRADER_SIM_MODELS='" + models + "' ");
    const std::string& err = r.err;
    EXPECT_EQ(r.rc, 2) << err;
    EXPECT_EQ(err.rfind(expectFile + ":", 0), 0u) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(exists(out));
  };
  runWith(models + "/params");  // no parameter directory
  ASSERT_EQ(std::system(("ln -s '" GRADER_SIM_MODELS_DIR "/params' '" + models + "/params'").c_str()), 0);
  runWith(models + "/grader.xml");  // no MJCF
  std::ofstream(models + "/grader.xml") << "<mujoco><worldbody><geom type=\"sphere\" size=\"1\"\n";
  runWith(models + "/grader.xml");  // malformed MJCF
  std::ofstream(models + "/grader.xml") << "<mujoco><worldbody><geom type=\"sphere\" size=\"1\"/></worldbody></mujoco>\n";
  runWith(models + "/grader.xml");  // valid MJCF without the grader's bodies
}
