#pragma once
// Shared helpers for the whole-machine physics checks: scenarios written inline, run in-process.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>

#include "temp_files.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace gs::test {

constexpr double kG = 9.81;  // MuJoCo's default gravity, as in the scene


// `grader-sim ARGS` as a user runs it; `env` is prepended (e.g. "GRADER_SIM_MODELS=/x ").
struct CliResult {
  int rc;
  std::string out, err;
};
inline CliResult runCli(const std::string& args, const std::string& env = "") {
  const std::string base = ::testing::TempDir() + testTag();
  const std::string cmd = env + GRADER_SIM_BIN + " " + args + " >" + base + "_stdout.txt 2>" + base + "_stderr.txt";
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), readAll(base + "_stdout.txt"), readAll(base + "_stderr.txt")};
}

inline std::string writeScenario(const std::string& name, const std::string& xml) {
  const std::string path = ::testing::TempDir() + testTag() + "_" + name + ".xml";
  std::ofstream(path) << xml;
  return path;
}

inline Scenario scenario(const std::string& name, const std::string& xml) {
  return loadScenario(writeScenario(name, xml), GRADER_SIM_MODELS_DIR);
}

// Total mass of the machine as simulated (after the parameter rescale).
inline double machineMass(const mjModel* m) {
  double s = 0;
  for (int b = 1; b < m->nbody; ++b) s += m->body_mass[b];
  return s;
}

inline double sum(const double* v, std::initializer_list<int> idx) {
  double s = 0;
  for (int i : idx) s += v[i];
  return s;
}

inline double normalFront(const Signals& s) { return sum(s.normal_N, {FL, FR}); }
inline double normalRear(const Signals& s) { return sum(s.normal_N, {RL_F, RL_B, RR_F, RR_B}); }

// Horizontal spring-damper on the rear frame (a drawbar test rig): holds the machine near its
// start position without touching vertical loads. Applied through xfrc_applied, which the
// vehicle binding leaves alone.
inline void anchor(Simulation& sim, const double x0[2], double k = 2e6, double c = 2e5) {
  mjData* d = sim.data();
  const int b = sim.vehicle().ids().rear_frame;
  const mjtNum* p = d->xpos + 3 * b;
  const mjtNum* v = d->qvel + sim.vehicle().ids().root_dof;
  d->xfrc_applied[6 * b + 0] = -k * (p[0] - x0[0]) - c * v[0];
  d->xfrc_applied[6 * b + 1] = -k * (p[1] - x0[1]) - c * v[1];
}

}  // namespace gs::test
