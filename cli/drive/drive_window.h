#pragma once
// `grader-sim drive`: the full simulation (powertrain, tyres, hydrostatic drive, ECU) in a
// window, driven from the keyboard (drive_controls.h) in real time, or slower when the machine
// cannot keep up (the title says the factor). The scene, the tyre and blade cues and the HUD are
// the video's (render/); MuJoCo draws them into the window's own GL context (GLFW). On exit it
// writes timeseries.csv and summary.json as `run` does (sim/runner.h, RunLog).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cli/drive/key_script.h"
#include "render/video_settings.h"
#include "scenario/scenario.h"

namespace gs::drive {

struct DriveOptions {
  std::string out_dir;
  std::vector<KeyEvent> keys;    // replayed at their simulated times (--keys)
  std::string screenshot;        // PNG of the first frame at or after screenshot_at [s]
  double screenshot_at = 0;
  double exit_at = -1;           // close at this simulated time [s] (< 0: when the driver quits)
  int width = 1280, height = 720;
  render::Quality quality = render::Quality::Draft;
  std::string camera = "chase";
  double speed = 1;              // simulated seconds per wall second; 0: as fast as it can
  bool help = false;             // the key help shown from the start
};

// Throws FlagError("drive", ...) when no window can be opened (no display), InputError for bad
// input before anything is written, SimulationError (after writing what `run` would) when the
// simulation fails. Returns the summary.
nlohmann::json drive(const Scenario& sc, const std::string& modelsDir, const DriveOptions& opt);

}  // namespace gs::drive
