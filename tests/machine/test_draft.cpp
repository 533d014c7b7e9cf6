// Draft as a reaction and the load car (src/implement/draft.h, issue 14 item 1).
//   - A draft demand far above what the machine can pull (RWD, 250 kN on dry clay loam, whose
//     traction is about mu N_r = 0.55 x 110 kN): the draft is never more than the demand, never
//     does positive work on the machine (draft_power_kW >= 0), and the stalled machine is never
//     pushed backwards (x never falls below its start by more than the tyres' deflection, 1 cm).
//   - The load car holds its set speed (integral action: to 1 % over the steady window) and, at
//     steady speed on the level, the draft equals the sum of the tyre forces along the track
//     (Newton: m a = sum F_tyre - F_draft - F_air, air drag at 2 km/h is ~1 N): to 1 %.
//   - The same on the falling branch of the traction curve (0.5 km/h, slip well past the peak),
//     which a force-controlled draft could not hold.
// Cost in Release: about 3 s (three 15-20 s runs, RWD).
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../common/harness.h"
#include "sim/runner.h"

using namespace gs;
using namespace gs::test;

namespace {

using Rows = std::vector<std::map<std::string, double>>;

Rows readCsv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string x; std::getline(hs, x, ',');) head.push_back(x);
  Rows rows;
  while (std::getline(f, line)) {
    std::map<std::string, double> r;
    std::stringstream ss(line);
    std::size_t k = 0;
    for (std::string x; std::getline(ss, x, ',') && k < head.size(); ++k) r[head[k]] = std::stod(x);
    rows.push_back(std::move(r));
  }
  return rows;
}

Rows run(const std::string& name, const std::string& schedule, double duration, nlohmann::json* summary = nullptr) {
  const std::string xml = "<scenario name=\"" + name + "\" duration=\"" + std::to_string(duration) +
                          "\" output_dt=\"0.02\"><terrain type=\"flat\" surface=\"dry_clay_loam\"/>"
                          "<hydraulics config=\"none\"/><schedule>" + schedule + "</schedule></scenario>";
  RunOptions o;
  o.out_dir = ::testing::TempDir() + testTag() + "_" + name;
  const nlohmann::json j = runScenario(scenario(name, xml), GRADER_SIM_MODELS_DIR, o);
  if (summary) *summary = j;
  return readCsv(o.out_dir + "/timeseries.csv");
}

}  // namespace

TEST(Draft, IsAReactionThatNeverPushesAStalledMachine) {
  nlohmann::json j;
  const Rows rows = run("stall",
                        "<at t=\"0\" gear=\"1\" throttle=\"100\" blade_force_N=\"0\"/>"
                        "<at t=\"2\" blade_force_N=\"250000\"/>", 12, &j);
  const double x0 = rows.front().at("x_m");
  double minSpeed = 0;
  for (const auto& r : rows) {
    EXPECT_LE(r.at("draft_force_N"), r.at("blade_force_N") * (1 + 1e-9) + 1e-6) << "t=" << r.at("t_s");
    EXPECT_GE(r.at("draft_power_kW"), -1e-9) << "t=" << r.at("t_s");
    EXPECT_GT(r.at("x_m"), x0 - 0.01) << "pushed back at t=" << r.at("t_s");
    minSpeed = std::min(minSpeed, r.at("vehicle_speed_kmh"));
  }
  EXPECT_GT(minSpeed, -0.05);
  // Stalled: the draft acting is what the tyres can give, far below the 250 kN demanded.
  const auto& last = rows.back();
  EXPECT_LT(last.at("vehicle_speed_kmh"), 0.3);
  EXPECT_LT(last.at("draft_force_N"), 0.5 * 250000);
  EXPECT_GE(j["drawbar_work_kJ"].get<double>(), 0.0);
}

TEST(Draft, LoadCarHoldsItsSpeedAndTheDraftBalancesTheTyres) {
  for (double v : {2.0, 0.5}) {
    const Rows rows = run("lc" + std::to_string(int(v * 10)),
                          "<at t=\"0\" gear=\"1\" throttle=\"100\" load_speed_kmh=\"" + std::to_string(v) + "\"/>", 15);
    double n = 0, speed = 0, draft = 0, tyres = 0, slip = 0;
    for (const auto& r : rows) {
      if (r.at("t_s") < 10) continue;  // the last 5 s: loadcar.steady_window_s
      n += 1;
      speed += r.at("vehicle_speed_kmh");
      draft += r.at("draft_force_N");
      tyres += r.at("traction_front_N") + r.at("traction_rear_N");
      slip += r.at("slip_rear");
    }
    speed /= n, draft /= n, tyres /= n, slip /= n;
    std::printf("load car %.1f km/h: speed %.3f km/h, draft %.1f kN, tyre forces %.1f kN, rear slip %.3f\n", v,
                speed, draft / 1e3, tyres / 1e3, slip);
    EXPECT_NEAR(speed, v, 0.01 * v);
    EXPECT_NEAR(draft, tyres, 0.01 * draft);
    EXPECT_GT(draft, 20e3);  // it really pulls (RWD on clay loam: tens of kN)
    if (v < 1) EXPECT_GT(slip, 0.3) << "0.5 km/h in F1 lies past the traction peak (slip 0.15)";
  }
}
