#include "cli/drive/key_script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/params.h"

namespace gs::drive {

std::vector<KeyEvent> loadKeyScript(const std::string& path) {
  requireRegularFile(path);
  std::ifstream f(path);
  if (!f) throw InputError(path, 0, "cannot read file");
  std::vector<KeyEvent> ev;
  std::string line;
  double last = 0;
  std::string lastText = "0";
  for (int n = 1; std::getline(f, line); ++n) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream in(line);
    std::string t, key, action, extra;
    if (!(in >> t)) continue;  // blank or comment
    if (!(in >> key >> action) || (in >> extra))
      throw InputError(path, n, "bad key event (got \"" + line + "\", expected T_S KEY down|up|tap)");
    const double ts = parseNumber(t, path, n, "time");
    if (ts < last) throw InputError(path, n, "time goes backwards (got " + t + ", expected >= " + lastText + ")");
    if (ts > 1e6) throw InputError(path, n, "time out of range (got " + t + ", expected 0 .. 1e6 s)");
    KeyEvent e;
    e.t_s = last = ts;
    lastText = t;
    if (!keyFromName(key, e.key)) {
      std::string names;
      for (const KeyName& k : keyNames()) names += (names.empty() ? "" : " ") + std::string(k.name);
      throw InputError(path, n, "unknown key (got \"" + key + "\", expected one of " + names + ")");
    }
    // Pause stops the simulated clock the script runs on: nothing in it could resume.
    if (e.key == Key::Pause)
      throw InputError(path, n, "pause cannot be scripted (got \"" + key + "\", expected any other key)");
    if (action == "down" || action == "tap") ev.push_back(e);
    if (action == "up" || action == "tap") {
      e.down = false;
      ev.push_back(e);
    }
    if (action != "down" && action != "up" && action != "tap")
      throw InputError(path, n, "unknown key action (got \"" + action + "\", expected down, up or tap)");
  }
  return ev;
}

}  // namespace gs::drive
