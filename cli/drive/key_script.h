#pragma once
// A key script for `grader-sim drive --keys FILE`: timed key events replayed at simulated times,
// so a drive is deterministic (the tests' way to drive). One event a line:
//   # comment
//   0.5  w     down      (T_S KEY down|up|tap; tap = down and up at once; keys: drive_controls.h)
//   2.0  w     up
// Times in seconds of simulated time, non-decreasing; every key but pause (p). Bad lines:
// InputError FILE:LINE.
#include <string>
#include <vector>

#include "cli/drive/drive_controls.h"

namespace gs::drive {

struct KeyEvent {
  double t_s = 0;
  Key key = Key::Quit;
  bool down = true;
};

std::vector<KeyEvent> loadKeyScript(const std::string& path);

}  // namespace gs::drive
