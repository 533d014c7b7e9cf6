// grader-sim drive SCENARIO.xml [-o DIR] [--keys FILE] [--screenshot PNG --at T] [--exit-at T]
// [--size WxH] [--quality draft|high] [--camera C] [--speed X]: drive the machine in a window
// (cli/drive/drive_window.h); on exit DIR/timeseries.csv and DIR/summary.json as `run` writes.
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/drive/drive_window.h"
#include "render/flag_error.h"

namespace gs::cli {

namespace {

struct DriveArgs {
  std::string file, out, keys, screenshot, size = "1280x720", quality = "draft", camera = "chase";
  double at = 0, exit_at = -1, speed = 1;
  bool help = false, quiet = false;
};

// The screenshot's directory must take the file, checked before the run rather than after it.
void checkWritableDir(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  if (access(dir.c_str(), W_OK) != 0)
    throw render::FlagError("--screenshot", "cannot write there (got \"" + path + "\", expected a file in a writable directory)");
}

int run(const DriveArgs& a) {
  drive::DriveOptions o;
  render::parseSize(a.size, o.width, o.height);
  o.quality = render::parseQuality(a.quality);
  if (!render::isBuiltinCamera(a.camera))
    throw render::FlagError("--camera", "unknown camera (got \"" + a.camera + "\", expected chase, front, side, top or wheel)");
  o.camera = a.camera;
  if (!(a.speed >= 0 && a.speed <= 100))
    throw render::FlagError("--speed", "out of range (got " + std::to_string(a.speed) + ", expected 0 .. 100; 0 = as fast as it can)");
  o.speed = a.speed;
  if (!a.screenshot.empty()) checkWritableDir(a.screenshot);
  o.screenshot = a.screenshot;
  o.screenshot_at = a.at;
  o.exit_at = a.exit_at;
  o.help = a.help;
  if (!a.keys.empty()) o.keys = drive::loadKeyScript(a.keys);
  const Scenario sc = loadScenario(a.file, modelsDir());
  o.out_dir = a.out.empty() ? "out/" + sc.name : a.out;
  const nlohmann::json s = drive::drive(sc, modelsDir(), o);
  if (!a.quiet) {
    std::printf("%s: drove %.1f s simulated in %.1f s wall (%.2fx real time), distance %.1f m, max speed %.2f km/h\n",
                sc.name.c_str(), s["duration_s"].get<double>(), s["wall_time_s"].get<double>(),
                s["real_time_factor"].get<double>(), s["distance_m"].get<double>(), s["max_speed_kmh"].get<double>());
    std::printf("  wrote %s/timeseries.csv and %s/summary.json\n", o.out_dir.c_str(), o.out_dir.c_str());
    if (!o.screenshot.empty()) std::printf("  wrote %s\n", o.screenshot.c_str());
  }
  return 0;
}

}  // namespace

Command addDriveCommand(CLI::App& app) {
  auto a = std::make_shared<DriveArgs>();
  CLI::App* sub = app.add_subcommand(
      "drive", "drive the machine in a window (GLFW): keyboard, HUD, real time; on exit DIR/timeseries.csv and summary.json");
  sub->footer("keys:\n" + drive::helpText());
  sub->add_option("scenario", a->file, "scenario XML file (terrain, machine, the schedule until you take over a control)")->required();
  sub->add_option("-o,--out", a->out, "output directory (default out/<scenario name>)");
  sub->add_option("--keys", a->keys, "replay timed key events from FILE (lines: T_S KEY down|up|tap)");
  CLI::Option* shot = sub->add_option("--screenshot", a->screenshot, "save the window as a PNG at --at T");
  sub->add_option("--at", a->at, "simulated time of the screenshot [s] (default 0)")->needs(shot);
  sub->add_option("--exit-at", a->exit_at, "close the window at this simulated time [s]");
  sub->add_option("--size", a->size, "window size WxH (default 1280x720)");
  sub->add_option("--quality", a->quality, "draft (default) or high (shadows, reflections)");
  sub->add_option("--camera", a->camera, "first camera: chase (default), front, side, top, wheel (C cycles)");
  sub->add_option("--speed", a->speed, "simulated seconds per wall second (default 1; 0 = as fast as it can)");
  sub->add_flag("--show-keys", a->help, "show the key help from the start (H toggles it)");
  sub->add_flag("-q,--quiet", a->quiet, "no summary line");
  return {sub, [a] { return run(*a); }};
}

}  // namespace gs::cli
