// Long soak of the whole machine (issue 8): hours of simulated time in segments, each a seeded
// random scenario (terrain type and grade, surface incl. split-mu, bumps, hydraulic
// configuration) driven by seeded random operator inputs (gear, throttle, brake, steering,
// blade load, mode, AWD button, diff lock, divider override), checked as it runs.
//
//   build/soak [--hours 1] [--segment 300] [--seed 1] [--out DIR]
//
// Every segment's scenario is written to DIR/soak_<seed>_<k>.xml first, so any failure is
// reproduced by `grader-sim run` on that file. Per segment it checks:
//   - no simulation failure (NaN, MuJoCo warning, runaway, leaving the terrain: exit 3 cases);
//   - every logged signal finite at every step;
//   - the hydraulic energy ledger: pump shaft energy = motor shaft energy + losses + stored
//     energy within 1 % (as tests/machine/test_hydro_rig.cpp, over a whole segment here);
//   - the volume balance per node: integral of net inflow = C dp within 1e-6 relative;
//   - memory after each segment: the heap in use (mallinfo2: a leak grows it) and the resident
//     set after malloc_trim (without the trim glibc keeps freed pages and the RSS creeps up by
//     ~2 MiB per segment with a flat heap: retention, not a leak); flat = the last segment within
//     0.5 MiB (heap) and 4 MiB (RSS) of the second (the first allocates the one-time caches).
// Prints one line per segment and a checksum of the final states (identical on reruns: the
// whole run is deterministic). Exit 0 when every check passed, 1 otherwise.
#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "core/input_error.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/binding/ecu_link.h"
#include "hydrostatic/circuit.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

using namespace gs;

// Heap in use (malloc'd and not freed, incl. mmap'd blocks): a leak shows here; the RSS may also
// grow by fragmentation and glibc keeping freed pages, which is not a leak.
double heapMiB() {
  const struct mallinfo2 mi = mallinfo2();
  return double(mi.uordblks + mi.hblkhd) / (1024.0 * 1024.0);
}

double rssMiB() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Segment {
  std::string xml, label;
};

// A random scenario of `seconds`; the machine starts at x = 0 heading +x on every terrain.
Segment makeSegment(std::mt19937_64& rng, double seconds, int k) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto I = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  const char* surfaces[] = {"dry_clay_loam", "wet_clay_loam", "rutted_clay", "dry_sand", "wet_sand",
                            "loose_gravel", "quarry", "packed_snow", "ice", "concrete"};
  const char* configs[] = {"single_pump_divider", "dual_pump_pto", "none"};
  std::ostringstream x, label;
  x.setf(std::ios::fixed);
  x.precision(3);
  x << "<scenario name=\"soak_" << k << "\" duration=\"" << seconds << "\">\n";
  const std::string surf = surfaces[I(0, 9)];
  const int type = I(0, 3);
  if (type == 0) {
    x << "  <terrain type=\"flat\" surface=\"" << surf << "\"/>\n";
    label << "flat";
  } else if (type == 1) {
    const double g = U(-12, 12);
    x << "  <terrain type=\"slope\" grade_percent=\"" << g << "\" surface=\"" << surf << "\"/>\n";
    label << "slope " << int(std::lround(g)) << "%";
  } else if (type == 2) {
    const double g = U(3, 18);
    x << "  <terrain type=\"ramp\" grade_percent=\"" << g << "\" flat_m=\"" << U(5, 30) << "\" slope_m=\"" << U(10, 40)
      << "\" top_m=\"" << U(10, 60) << "\" surface=\"" << surf << "\"/>\n";
    label << "ramp " << int(std::lround(g)) << "%";
  } else {
    x << "  <terrain type=\"flat\" surface=\"" << surf << "\" surface_right=\"" << surfaces[I(0, 9)] << "\"/>\n";
    label << "split-mu";
  }
  label << " " << surf;
  for (int n = I(0, 3); n > 0; --n)
    x << "  <obstacle x_m=\"" << U(5, 80) << "\" y_m=\"" << U(-3, 3) << "\" length_m=\"" << U(0.2, 2)
      << "\" width_m=\"" << U(0.3, 3) << "\" height_m=\"" << U(0.02, 0.15) << "\"/>\n";
  const char* config = configs[I(0, 2)];
  x << "  <hydraulics config=\"" << config << "\"/>\n";
  label << " " << config;
  x << "  <schedule>\n";
  const char* modes[] = {"work", "travel", "work", "creep"};
  for (double t = 0; t < seconds; t += U(2, 20)) {
    const std::string mode = modes[I(0, 3)];
    const int gear = mode == "creep" ? 0 : I(-2, 4);
    x << "    <at t=\"" << t << "\" gear=\"" << gear << "\" throttle=\"" << U(0, 100) << "\" brake=\""
      << (I(0, 5) == 0 ? U(0, 100) : 0.0) << "\" steer_deg=\"" << U(-25, 25) << "\" blade_force_N=\""
      << (I(0, 2) == 0 ? U(0, 60000) : 0.0) << "\" awd=\"" << I(0, 1) << "\" mode=\"" << mode
      << "\" diff_lock=\"" << (I(0, 4) == 0) << "\" divider_pos=\"" << (I(0, 5) == 0 ? I(1, 2) : 0)
      << "\" direction=\"" << (I(0, 3) == 0 ? -1 : 1) << "\"/>\n";
  }
  x << "  </schedule>\n</scenario>\n";
  return {x.str(), label.str()};
}

bool finiteSignals(const Signals& s) {
  const HydraulicSignals h = hydraulicSignals(s);
  const double v[] = {s.engine_speed_rpm, s.vehicle_speed_kmh, s.x_m, s.y_m, s.z_m, s.hyd.pressure_high_bar,
                      h.pressure_a_bar, h.pressure_b_bar, s.hyd.front_torque_actual_Nm,
                      s.hyd.pump_displacement_cc, s.wheel_speed_rpm[0], s.wheel_speed_rpm[1]};
  for (double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  double hours = 1, segment = 300;
  unsigned long seed = 1;
  std::string out = "out/soak";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--hours") hours = std::atof(argv[i + 1]);
    else if (a == "--segment") segment = std::atof(argv[i + 1]);
    else if (a == "--seed") seed = std::strtoul(argv[i + 1], nullptr, 10);
    else if (a == "--out") out = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: soak [--hours H] [--segment S] [--seed N] [--out DIR]\n");
      return 2;
    }
  }
  if (!(hours > 0) || !(segment >= 1)) {
    std::fprintf(stderr, "soak: --hours must be > 0 and --segment >= 1\n");
    return 2;
  }
  ::mkdir(out.c_str(), 0755);
  const std::string models = std::getenv("GRADER_SIM_MODELS") ? std::getenv("GRADER_SIM_MODELS") : GRADER_SIM_MODELS_DIR;
  const int nSeg = int(std::ceil(hours * 3600 / segment - 1e-9));
  std::printf("soak: %d segments of %.0f s (%.2f h), seed %lu, scenarios in %s/\n", nSeg, segment, hours, seed, out.c_str());
  std::printf("%4s %-44s %7s %6s %9s %8s %8s %7s %6s  %s\n", "seg", "terrain, surface, hydraulics", "wall_s", "RTF",
              "energy", "volume", "heap_MiB", "rss_MiB", "awd_on", "result");
  bool ok = true;
  double rss2 = 0, rssLast = 0, heap2 = 0, heapLast = 0, simTotal = 0, wallTotal = 0;
  std::uint64_t checksum = 1469598103934665603ull;
  for (int k = 0; k < nSeg; ++k) {
    std::mt19937_64 rng(seed * 1000003ull + k);
    const Segment sg = makeSegment(rng, std::min(segment, hours * 3600 - k * segment), k);
    const std::string path = out + "/soak_" + std::to_string(seed) + "_" + std::to_string(k) + ".xml";
    std::ofstream(path) << sg.xml;
    std::string result = "ok";
    double energyErr = 0, volErr = 0, awdOn = 0;
    const auto t0 = std::chrono::steady_clock::now();
    double simT = 0;
    try {
      const Scenario sc = loadScenario(path, models);
      Simulation sim(sc, models);
      sim.settle();
      const long n = std::lround(sc.duration_s / sim.model()->opt.timestep);
      for (long s = 0; s < n; ++s) {
        sim.step();
        if (!finiteSignals(sim.signals())) throw SimulationError(sim.time(), "a logged signal is not finite");
        awdOn += sim.signals().hyd.awd_active ? 1.0 / n : 0.0;
      }
      simT = sim.time();
      if (sc.hydraulics != HydraulicsConfig::None) {
        hyd::CircuitState st;
        readCircuitState(sim.model(), sim.data(), &st);
        const double* e = st.energy_J;
        const double losses = e[hyd::E_LEAKAGE] + e[hyd::E_RELIEF] + e[hyd::E_CHARGE_RELIEF] + e[hyd::E_MAKEUP] +
                              e[hyd::E_FLUSHING] + e[hyd::E_DIVIDER] + e[hyd::E_FRICTION];
        if (e[hyd::E_PUMP_SHAFT] > 1e3) {
          energyErr = (e[hyd::E_MOTOR_SHAFT] + losses + e[hyd::E_STORED] - e[hyd::E_CAVITATION]) /
                          e[hyd::E_PUMP_SHAFT] - 1;
          if (std::fabs(energyErr) > 0.01) result = "ENERGY BALANCE";
        }
        const hyd::Layout layout = sc.hydraulics == HydraulicsConfig::DualPumpPto ? hyd::Layout::DualPumpPto
                                                                                  : hyd::Layout::SinglePumpDivider;
        const hyd::Circuit c(layout, hyd::CircuitParams::from(sc.params));
        for (int j = 0; j < hyd::kMaxNodes; ++j) {
          const double stored = c.capacitance(j) * (st.p[j] - st.p_start[j]);
          const double scale = std::max(std::fabs(stored), c.capacitance(j) * 1e5);
          volErr = std::max(volErr, std::fabs(st.net_inflow_m3[j] - stored) / scale);
        }
        if (volErr > 1e-6) result = "VOLUME BALANCE";
      }
      const Signals& f = sim.signals();
      for (double v : {f.x_m, f.y_m, f.z_m, f.engine_speed_rpm, f.hyd.pressure_high_bar}) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        checksum = (checksum ^ b) * 1099511628211ull;
      }
    } catch (const InputError& e) {
      result = std::string("BAD SCENARIO: ") + e.what();
    } catch (const SimulationError& e) {
      result = std::string("FAILED: ") + e.what();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simTotal += simT;
    wallTotal += wall;
    malloc_trim(0);  // hand freed pages back, so the RSS shows what is really kept
    rssLast = rssMiB();
    heapLast = heapMiB();
    if (k == 1 || nSeg == 1) rss2 = rssLast, heap2 = heapLast;
    if (result != "ok") ok = false;
    std::printf("%4d %-44s %7.1f %6.1f %9.1e %8.1e %8.2f %7.1f %5.0f%%  %s\n", k, sg.label.c_str(), wall,
                wall > 0 ? simT / wall : 0.0, energyErr, volErr, heapLast, rssLast, 100 * awdOn, result.c_str());
    std::fflush(stdout);
  }
  // Flat: the heap in use (a leak) within 0.5 MiB and the trimmed RSS within 4 MiB of segment 1.
  const bool flat = heapLast - heap2 <= 0.5 && rssLast - rss2 <= 4.0;
  if (!flat) ok = false;
  std::printf("soak: %.0f s simulated in %.0f s wall (RTF %.1f); heap %.2f -> %.2f MiB, RSS %.1f -> %.1f MiB (%s); "
              "checksum %016" PRIx64 "; %s\n",
              simTotal, wallTotal, wallTotal > 0 ? simTotal / wallTotal : 0.0, heap2, heapLast, rss2, rssLast,
              flat ? "flat" : "GROWING", checksum, ok ? "PASSED" : "FAILED");
  return ok ? 0 : 1;
}
